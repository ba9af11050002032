"""The goal manager's planner: state goals and repair offers planned over the action database.

The domain is fetched from the action database at each plan (``catalog``: the types and the current
scripts; ``primitives``: which the body can perform), so a modification feeds the next plan at once; the
beliefs are the initial state. Scripts run as their steps say, primitives only if performable. The
kernel's :mod:`minidiarc.agent.planning` builds the unified-planning problem and asks the engine.

Configuration (the robot configuration's ``planner:``, overridable per agent)::

    planner: {engine: pyperplan, timeout: 2.0, actors: [self]}

``engine`` is any planning engine unified-planning has installed, ``timeout`` seconds before a plan is
given up, ``actors`` whom the robot may act as (itself, and the robots of its team).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Iterable, Mapping

from minidiarc.agent import codec, vocabulary as V
from minidiarc.agent.errors import MessageError
from minidiarc.agent.planning import DEFAULT_ENGINE, DEFAULT_TIMEOUT, Plan, plan
from minidiarc.agent.terms import NAME_RE, Compound
from minidiarc.agent.types import types_from_dict


@dataclass(frozen=True)
class PlannerConfig:
    engine: str = DEFAULT_ENGINE
    timeout: float = DEFAULT_TIMEOUT
    actors: tuple[str, ...] = ("self",)

    def __post_init__(self):
        if not isinstance(self.engine, str) or not self.engine:
            raise MessageError(f"planner: engine must be the name of a planning engine, found {self.engine!r}")
        if isinstance(self.timeout, bool) or not isinstance(self.timeout, (int, float)) or self.timeout <= 0:
            raise MessageError(f"planner: timeout must be a number of seconds above 0, found {self.timeout!r}")
        actors = tuple(self.actors)
        if not actors or not all(isinstance(a, str) and NAME_RE.match(a) for a in actors):
            raise MessageError(f"planner: actors must be a list of names, found {self.actors!r}")
        object.__setattr__(self, "actors", actors)

    @classmethod
    def from_config(cls, data: Mapping[str, Any] | None) -> "PlannerConfig":
        """From the configuration's ``planner:`` mapping (None: the defaults)."""
        if data is None:
            return cls()
        if not isinstance(data, Mapping):
            raise MessageError(f"planner: expected a mapping with engine, timeout, actors, found {data!r}")
        unknown = set(data) - {"engine", "timeout", "actors"}
        if unknown:
            raise MessageError(f"planner: unknown key {sorted(unknown)[0]!r} (keys: engine, timeout, actors)")
        return cls(data.get("engine", DEFAULT_ENGINE), data.get("timeout", DEFAULT_TIMEOUT),
                   tuple(data.get("actors", ("self",))))

    def to_config(self) -> dict:
        return {"engine": self.engine, "timeout": self.timeout, "actors": list(self.actors)}


class GoalPlanner:
    """Plans for formulas from the beliefs, with the action database's current scripts.

    ``call`` is the component's request function (``call(component, request, body)``)."""

    def __init__(self, config: PlannerConfig, call: Callable[..., Any]):
        self.config = config
        self._call = call
        self._types = None
        self._digest = None

    def domain(self):
        """The types and the scripts the robot can carry out: every non-primitive script and each
        primitive the body performs."""
        cat = self._call(V.ACTIONDB, "catalog", {"types_digest": self._digest}).body
        if "types" in cat or self._types is None:
            self._types = types_from_dict(cat["types"], "the action database's types")
            self._digest = cat.get("types_digest")
        performable = set(self._call(V.ACTIONDB, "primitives").body.get("performable", ()))
        scripts = [codec.from_dict(d, "a script of the catalog") for d in cat["scripts"]]
        return self._types, [s for s in scripts if not s.primitive or s.name in performable]

    def plan(self, goal: Iterable[Compound], facts: Iterable[Compound]) -> Plan:
        """A plan making every formula of ``goal`` true from ``facts`` (raises :class:`UnknownNameError`
        for a goal over unknown names, :class:`PlanningError` when the planner fails)."""
        types, scripts = self.domain()
        return plan(types, scripts, facts, goal, self.config.actors, self.config.engine, self.config.timeout)
