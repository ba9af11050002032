"""Several robot bodies in one kitchen scene, on one pybullet simulation.

A team's robots share one world: one physics client, one kitchen, one body model per robot at its own
place. :class:`TeamScene` builds it; :meth:`TeamScene.view` gives each robot a :class:`RobotView`, a
:class:`~minidiarc.sim.world.World` whose ``self`` is that robot, so the body component, the primitives
and the ground truth work for it exactly as for a robot alone. A view's ground truth also answers for the
teammates by name (``standing(shafer)`` seen from dempster), read from their bodies in the same physics.
Every call runs on the one thread of a :class:`SceneThread` (pybullet is not thread-safe).
"""

from __future__ import annotations

from typing import Any, Callable, Mapping

from minidiarc.agent.errors import SimulationError
from minidiarc.agent.terms import Compound, Const
from minidiarc.sim.config import RobotConfig, load_robot
from minidiarc.sim.kitchen import Kitchen
from minidiarc.sim.physics import Physics
from minidiarc.sim.scene import scene_spec
from minidiarc.sim.simthread import SimThread
from minidiarc.sim.truth import ME, GroundTruth
from minidiarc.sim.world import BODY_MODELS, SETTLE_STEPS, World

SPACING = 0.6
"""Metres between two robots of one kind placed by default (along y, from the kind's own base)."""


def default_places(kinds: Mapping[str, str]) -> dict[str, tuple[float, float, float]]:
    """Each robot at its kind's base; the k-th robot of a kind shifted ``k * SPACING`` along y."""
    seen: dict[str, int] = {}
    out = {}
    for name, kind in kinds.items():
        k = seen.get(kind, 0)
        seen[kind] = k + 1
        x, y, yaw = load_robot(kind).base
        out[name] = (x, y + k * SPACING, yaw)
    return out


class TeamTruth(GroundTruth):
    """A robot's ground truth in a shared scene: ``self`` is its own body, a teammate's name its body."""

    def facts(self) -> list[Compound]:
        """This robot's facts, and each teammate's own (``self`` in its view) by the teammate's name."""
        out = set(super().facts())
        me = self.world.name
        for name, view in self.world.scene_.views.items():
            if name == me:
                continue
            for f in GroundTruth.facts(view.truth):
                if f.args and f.args[0] == Const(ME):
                    out.add(Compound(f.functor, (Const(name),) + f.args[1:]))
        return sorted(out, key=str)

    def _mate(self, agent: str):
        return self.world.scene_.views.get(agent) if agent != self.world.name else self.world

    def _as(self, agent: str, test: str, *args) -> bool | None:
        view = self._mate(agent) if agent != ME else None
        if view is None:
            return None
        return getattr(GroundTruth, test)(view.truth, ME, *args)

    def holding(self, agent, obj):
        got = self._as(agent, "holding", obj)
        return super().holding(agent, obj) if got is None else got

    def raised(self, agent, part):
        got = self._as(agent, "raised", part)
        return super().raised(agent, part) if got is None else got

    def crouching(self, agent):
        got = self._as(agent, "crouching")
        return super().crouching(agent) if got is None else got

    def standing(self, agent):
        got = self._as(agent, "standing")
        return super().standing(agent) if got is None else got

    def within_reach(self, obj, agent):
        view = self._mate(agent) if agent != ME else None
        return super().within_reach(obj, agent) if view is None else GroundTruth.within_reach(view.truth, obj, ME)

    def see(self, agent, thing):
        if thing in self.world.scene_.views and thing != self.world.name:   # robots see each other, people see them
            return agent == ME or agent in self.world.scene_.views or agent in self.world.kitchen.people
        view = self._mate(agent) if agent != ME else None
        return super().see(agent, thing) if view is None else GroundTruth.see(view.truth, ME, thing)


class RobotView(World):
    """One robot of a :class:`TeamScene`, seen as a World of its own (``self`` is this robot)."""

    def __init__(self, scene: "TeamScene", name: str, config: RobotConfig, place: tuple[float, float, float]):
        self.scene_, self.name, self.config, self.place = scene, name, config, place
        self._model = BODY_MODELS[config.body]
        self.physics = scene.physics
        self._spec = scene.spec

    def _build(self) -> None:
        self.kitchen = self.scene_.kitchen
        self.body = self._model(self.physics, self.kitchen, self.place)
        self.truth = TeamTruth(self)

    def reset(self, scene: Mapping[str, Any] | None = None) -> None:
        """Rebuilds the whole shared scene: one robot cannot reset the others' world differently."""
        self.scene_.reset(scene)

    def close(self) -> None:
        """The scene owns the physics; closing a view closes nothing."""


class TeamScene:
    """The robots ``{name: kind}`` at ``places`` (default :func:`default_places`) in one kitchen whose
    defaults are the first robot's, overlaid with ``scene``."""

    def __init__(self, robots: Mapping[str, str], places: Mapping[str, tuple] | None = None,
                 scene: Mapping[str, Any] | None = None, gui: bool = False):
        if not robots:
            raise SimulationError("a team scene needs at least one robot")
        self.configs = {name: load_robot(kind) for name, kind in robots.items()}
        for name, config in self.configs.items():
            if config.body not in BODY_MODELS:
                raise SimulationError(f"robot {name}: unknown body {config.body!r}")
        self.places = {**default_places(robots), **{k: tuple(v) for k, v in (places or {}).items()}}
        first = next(iter(self.configs.values()))
        self.spec = scene_spec(first.scene, scene)
        self.physics = Physics(gui)
        self.views: dict[str, RobotView] = {}
        self._build()

    def _build(self) -> None:
        with self.physics.building():
            self.kitchen = Kitchen(self.physics, self.spec)
            self.views = {}
            for name, config in self.configs.items():
                view = RobotView(self, name, config, self.places[name])
                view._build()
                self.views[name] = view
        self.physics.step(SETTLE_STEPS)
        self.kitchen.rest(self.physics)

    def reset(self, scene: Mapping[str, Any] | None = None) -> None:
        if scene is not None:
            self.spec = scene_spec(next(iter(self.configs.values())).scene, scene)
        self._build()

    def view(self, name: str) -> RobotView:
        try:
            return self.views[name]
        except KeyError:
            raise SimulationError(f"there is no robot called {name} in this scene; robots: "
                                  f"{', '.join(self.views)}") from None

    def close(self) -> None:
        self.physics.close()


class SceneThread(SimThread):
    """A :class:`TeamScene` on a thread of its own; :meth:`for_robot` is what one robot's body uses."""

    def _make(self, *args, **kwargs):
        return TeamScene(*args, **kwargs)

    def for_robot(self, name: str) -> "RobotThread":
        return RobotThread(self, name)


class RobotThread:
    """The face of a :class:`SceneThread` one body sees: ``submit(fn)`` runs ``fn(its view)``; closing
    it leaves the shared scene running (its owner closes it)."""

    def __init__(self, scene: SceneThread, name: str):
        self.scene, self.name = scene, name

    def submit(self, fn: Callable[..., Any], *args: Any):
        return self.scene.submit(lambda team, *a: fn(team.view(self.name), *a), *args)

    def is_alive(self) -> bool:
        return self.scene.is_alive()

    @property
    def ident(self):
        return self.scene.ident

    def close(self, timeout: float = 10.0) -> None:
        pass
