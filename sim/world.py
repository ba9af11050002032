"""The simulated world: one robot body in a kitchen scene, on one pybullet simulation.

:class:`World` is the pure-Python face of the simulator (no bus): it performs ground primitive steps
and answers ground-truth queries. Which body and primitives a robot has comes from its configuration
file; a step the body cannot perform — unknown to it, wrong arity, or another agent's — is an ordinary
failed :class:`Outcome` with a reason formula, never an exception, because robots may hold and describe
scripts they cannot carry out. People in the scene can take (``graspObj(brad,knife)``) and let go of
objects within their reach. A World is not thread-safe; :class:`~minidiarc.sim.simthread.SimThread`
gives it a thread of its own.
"""

from __future__ import annotations

import math
from typing import Any, Mapping

from minidiarc.agent.errors import SimulationError
from minidiarc.agent.terms import Compound, Const, is_ground, pred
from minidiarc.agent.vocabulary import SELF
from minidiarc.sim.arm import ArmBody
from minidiarc.sim.config import RobotConfig, load_robot
from minidiarc.sim.grip import attach, detach, settle
from minidiarc.sim.humanoid import HumanoidBody
from minidiarc.sim.kinova import KinovaBody
from minidiarc.sim.kitchen import Kitchen
from minidiarc.sim.outcome import Outcome
from minidiarc.sim.physics import Physics
from minidiarc.sim.picture import CAMERAS, encode_png, labels, render
from minidiarc.sim.scene import SceneSpec, scene_spec
from minidiarc.sim.truth import GroundTruth

#: body models by the name a robot configuration's ``body`` key gives
BODY_MODELS = {ArmBody.KIND: ArmBody, HumanoidBody.KIND: HumanoidBody, KinovaBody.KIND: KinovaBody}

#: what a person in the scene can do, whatever the robot's body (handOver's ``graspObj(?a2,?o1)``)
PERSON_PRIMITIVES = {"graspObj": 2, "releaseObj": 2}

SETTLE_STEPS = 30


class World:
    """A robot (``sim/robots/<robot>.yaml``) in a kitchen scene (its defaults overlaid with ``scene``)."""

    def __init__(self, robot: str = "pr2", scene: Mapping[str, Any] | None = None, gui: bool = False):
        self.config: RobotConfig = load_robot(robot)
        model = BODY_MODELS.get(self.config.body)
        if model is None:
            raise SimulationError(f"robots/{robot}.yaml: unknown body {self.config.body!r}; "
                                  f"known bodies: {', '.join(BODY_MODELS)}")
        missing = sorted(self.config.primitives - model.PRIMITIVES.keys())
        if missing:
            raise SimulationError(f"robots/{robot}.yaml lists primitives the {model.KIND} body cannot perform: "
                                  f"{', '.join(missing)}; it can perform {', '.join(model.PRIMITIVES)}")
        self._model = model
        self._spec = scene_spec(self.config.scene, scene)
        self.physics = Physics(gui)
        self._build()

    # --- life cycle ---------------------------------------------------------------------------------

    def _build(self) -> None:
        with self.physics.building():
            self.kitchen = Kitchen(self.physics, self._spec)
            self.body = self._model(self.physics, self.kitchen, self.config.base)
            self.truth = GroundTruth(self)
        self.physics.step(SETTLE_STEPS)
        self.kitchen.rest(self.physics)

    def reset(self, scene: Mapping[str, Any] | None = None) -> None:
        """Rebuild the scene from scratch (not ``restoreState``); with ``scene``, use those overrides now."""
        if scene is not None:
            self._spec = scene_spec(self.config.scene, scene)
        self._build()

    def close(self) -> None:
        self.physics.close()

    def __enter__(self) -> "World":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # --- what the body can do -------------------------------------------------------------------------

    @property
    def robot(self) -> str:
        return self.config.name

    @property
    def scene(self) -> SceneSpec:
        return self._spec

    @property
    def primitives(self) -> frozenset[str]:
        """The primitive names this body can perform."""
        return self.config.primitives

    def perform(self, step: Compound) -> Outcome:
        """Perform one ground primitive step, e.g. ``moveObj(self,knife,toward(brad))``."""
        if type(step) is not Compound or not is_ground(step):
            raise SimulationError(f"a primitive step must be a ground compound such as findObj(self,knife), "
                                  f"got {step!r}")
        name, args = step.functor, step.args
        agent = args[0] if args else None
        if type(agent) is Const and agent != SELF:
            if agent.name in self.kitchen.people and name in PERSON_PRIMITIVES:
                return self._person_step(step)
            if agent.name not in self.kitchen.people:
                return Outcome.failure(pred("not", pred("see", SELF, agent.name)), f"I cannot see {agent.name}")
            return Outcome.failure(pred("not", Compound("capable", (agent, Const(name)))),
                                   f"{agent.name} cannot {name} here; people can {', '.join(PERSON_PRIMITIVES)}")
        cannot = pred("not", pred("capable", "self", name))
        if name not in self.primitives:
            return Outcome.failure(cannot, f"I cannot {name}: the {self.robot} can "
                                           f"{', '.join(sorted(self.primitives))}")
        arity = self._model.PRIMITIVES[name]
        if len(args) != arity or agent != SELF:
            return Outcome.failure(cannot, f"{name} takes {arity} argument(s) with self first, got {step}")
        direction_at = 2 if name == "moveObj" else None
        for i, a in enumerate(args):
            if i != direction_at and type(a) is not Const:
                return Outcome.failure(cannot, f"argument {i + 1} of {step} must be a name, not {a}")
        return self.body.perform(name, args)

    def _person_step(self, step: Compound) -> Outcome:
        who, what = step.args[0].name, step.args[1] if len(step.args) == 2 else None
        if type(what) is not Const:
            return Outcome.failure(pred("not", Compound("capable", (step.args[0], Const(step.functor)))),
                                   f"{step.functor} takes a person and an object, got {step}")
        obj, person, c = what.name, self.kitchen.people[who], self.physics.client
        if obj not in self.kitchen.objects:
            return Outcome.failure(pred("not", pred("see", who, obj)), f"there is no {obj} here")
        holder = self.kitchen.person_holding(obj)
        if step.functor == "graspObj":
            if holder == who:
                return Outcome.success(f"{who} already holds the {obj}")
            if holder is not None:
                return Outcome.failure(pred("holding", holder, obj), f"{holder} is holding the {obj}")
            if math.dist(person.hand, self.kitchen.position(obj)) > person.reach:
                return Outcome.failure(pred("not", pred("within_reach", obj, who)), f"{who} cannot reach the {obj}")
            self.kitchen.person_grips[obj] = (who, attach(c, person.body, person.hand_link, self.kitchen.objects[obj]))
            self.physics.step(10)
            return Outcome.success(f"{who} took the {obj}")
        if holder != who:
            return Outcome.failure(pred("not", pred("holding", who, obj)), f"{who} is not holding the {obj}")
        _, constraint = self.kitchen.person_grips.pop(obj)
        detach(c, constraint)
        settle(self.physics, self.kitchen.objects[obj])
        return Outcome.success(f"{who} let go of the {obj}")

    def secure(self) -> dict:
        """Leave the body safe after a failed task (what the hand holds set down, not hanging in the air);
        what was put down on what, and what is still held (:meth:`ArmBody.secure`)."""
        return self.body.secure()

    # --- what is true ---------------------------------------------------------------------------------

    def holds(self, formula: Compound) -> bool:
        """Ground truth of a ground formula or its negation; an unknown predicate is a SimulationError."""
        return self.truth.holds(formula)

    def facts(self) -> list[Compound]:
        """Every true ground fact of the world predicates, sorted by text."""
        return self.truth.facts()

    @property
    def predicates(self) -> tuple[str, ...]:
        return self.truth.known

    def poses(self) -> dict[str, tuple]:
        """Positions and orientations of every object, person and robot link (for determinism checks)."""
        c = self.physics.client
        out = {name: c.getBasePositionAndOrientation(body) for name, body in self.kitchen.objects.items()}
        out.update(self.body.link_poses())
        return out

    @property
    def steps_simulated(self) -> int:
        return self.physics.steps

    @property
    def sim_time(self) -> float:
        """Simulated seconds since the scene was (re)built."""
        return self.physics.time

    def snapshot_png(self, width: int = 320, height: int = 240) -> bytes:
        """A PNG picture of the table, the robot and the people."""
        return self.snapshot(width, height)[0]

    def snapshot(self, width: int = 320, height: int = 240) -> tuple[bytes, list[dict]]:
        """A PNG picture and where the scene's objects and people show in it (:func:`picture.labels`)."""
        if not (isinstance(width, int) and isinstance(height, int) and 8 <= width <= 2048 and 8 <= height <= 2048):
            raise SimulationError(f"snapshot size must be whole pixels from 8 to 2048, got {width}x{height}")
        camera = self.config.extra.get("camera", "scene")
        if camera not in CAMERAS:
            raise SimulationError(f"robots/{self.robot}.yaml: unknown camera {camera!r}; known: {', '.join(CAMERAS)}")
        rgb, mask = render(self.physics.client, width, height, camera)
        named = dict(self.kitchen.objects)
        named.update({name: person.body for name, person in self.kitchen.people.items()})
        return encode_png(width, height, rgb), labels(mask, named)
