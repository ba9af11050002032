"""Asking a planning engine: a plan of ground script calls, none, or a clear error.

The engine is named (``pyperplan`` by default; any engine unified-planning has installed); a problem
with negative conditions or goals is first compiled by unified-planning's negative-conditions remover
when the engine cannot read them, and the plan mapped back. Only the actions that can matter are handed
over (:func:`relevant`): an action whose effects touch no predicate the goal needs, directly or through
another relevant action's pre-conditions, can neither help nor hinder, and leaving it out keeps the
grounding small in a store of a thousand scripts.

pyperplan is asked first with a fast, incomplete search (:data:`FAST_FIRST`). The engine runs on a thread
of its own and is given ``timeout`` seconds: pyperplan ignores unified-
planning's timeout, so the wait is ours. A late answer is dropped; nothing a planner does touches the
beliefs or the store.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass
from typing import Iterable

from ..errors import PlannerFailedError, PlannerTimeoutError, PlannerUnavailableError
from ..script import ActionScript
from ..terms import Compound, is_negation
from ..types import TypeSystem
from .model import Model, build, check_formulas, up

DEFAULT_ENGINE = "pyperplan"
FAST_FIRST = {"pyperplan": {"search": "ehs", "heuristic": "hff"}}
"""Engines tried first with a fast, incomplete setting: enforced hill climbing on FF's heuristic finds the
short plans of a large store in a fraction of the time of pyperplan's default (weighted A* on h_add,
which evaluates the heuristic for every one of the thousands of actions applicable at the start); when it
finds nothing, the engine's complete default decides, in the time that is left."""
DEFAULT_TIMEOUT = 2.0
"""Seconds a planner may take before the goal is given up (the robot configuration may say otherwise)."""


@dataclass(frozen=True)
class Plan:
    """What the planner answered: ``steps`` (ground script calls, in order), or None when the goal is
    unsolvable from the facts with these actions."""
    steps: tuple[Compound, ...] | None
    engine: str
    status: str

    @property
    def found(self) -> bool:
        return self.steps is not None


def _atom(f: Compound) -> Compound:
    return f.args[0] if is_negation(f) else f


def relevant(scripts: Iterable[ActionScript], goal: Iterable[Compound]) -> list[ActionScript]:
    """The scripts whose effects reach the goal's predicates, backwards through pre-conditions."""
    scripts = [s for s in scripts if s.post]
    needed = {_atom(g).functor for g in goal}
    chosen: dict[str, ActionScript] = {}
    grew = True
    while grew:
        grew = False
        for s in scripts:
            if s.name not in chosen and any(_atom(f).functor in needed for f in s.post):
                chosen[s.name] = s
                needed |= {_atom(f).functor for f in s.pre}
                grew = True
    return [s for s in scripts if s.name in chosen]


def plan(types: TypeSystem, scripts: Iterable[ActionScript], facts: Iterable[Compound], goal: Iterable[Compound],
         actors: Iterable[str] = ("self",), engine: str = DEFAULT_ENGINE,
         timeout: float = DEFAULT_TIMEOUT) -> Plan:
    """A plan from ``facts`` to ``goal`` with the relevant ``scripts`` (raises the planner's errors)."""
    goal = tuple(goal)
    scripts = tuple(scripts)
    check_formulas(types, goal, scripts, "the goal")        # against every script, not just the relevant
    model = build(types, relevant(scripts, goal), facts, goal, actors, actors_typed=True, check=False,
                  typed_by=scripts)
    return solve(model, engine, timeout)


def solve(model: Model, engine: str = DEFAULT_ENGINE, timeout: float = DEFAULT_TIMEOUT) -> Plan:
    """Solve a built model with the named engine within ``timeout`` seconds."""
    u = up()
    installed = planners()
    if engine not in installed:
        raise PlannerUnavailableError(engine, installed)
    problem, back = model.problem, None
    if not model.problem.goals:
        return Plan((), engine, "trivial")
    try:
        with u.OneshotPlanner(name=engine) as probe:
            supported = probe.supports(problem.kind)
    except Exception as e:   # an engine that cannot even be built: its own error, said plainly
        raise PlannerFailedError(engine, f"{type(e).__name__}: {e}") from e
    if not supported:
        from unified_planning.engines import CompilationKind
        try:
            with u.Compiler(problem_kind=problem.kind,
                            compilation_kind=CompilationKind.NEGATIVE_CONDITIONS_REMOVING) as compiler:
                compiled = compiler.compile(problem, CompilationKind.NEGATIVE_CONDITIONS_REMOVING)
        except Exception as e:
            raise PlannerFailedError(engine, f"the problem could not be made readable for it ({e})") from e
        problem, back = compiled.problem, compiled.map_back_action_instance
    deadline = time.monotonic() + timeout
    result = None
    if engine in FAST_FIRST:
        result = _run(engine, problem, timeout, FAST_FIRST[engine])
        if result.plan is None:
            result = None
    if result is None:
        try:
            result = _run(engine, problem, max(deadline - time.monotonic(), 0.001))
        except PlannerTimeoutError as e:
            raise PlannerTimeoutError(engine, timeout) from e     # the configured limit, not what was left
    status = result.status.name.lower()
    if result.plan is None:
        return Plan(None, engine, status)
    actions = [back(a) if back is not None else a for a in result.plan.actions]
    return Plan(tuple(model.action(a) for a in actions), engine, status)


def planners() -> tuple[str, ...]:
    """The names of the installed engines that plan (not validators, compilers or simulators)."""
    factory = up().get_environment().factory
    return tuple(n for n in factory.engines if factory.engine(n).is_oneshot_planner())


def _run(engine: str, problem, timeout: float, params: dict | None = None):
    """The engine's ``solve`` (with ``params``) on a thread, waited for at most ``timeout`` seconds."""
    u = up()
    box: dict = {}

    def work():
        try:
            with u.OneshotPlanner(name=engine, params=params) as planner:
                box["result"] = planner.solve(problem)
        except BaseException as e:   # handed to the waiting thread, which raises it as the planner's error
            box["error"] = e

    t = threading.Thread(target=work, name=f"planner-{engine}", daemon=True)
    t.start()
    t.join(timeout)
    if t.is_alive():
        raise PlannerTimeoutError(engine, timeout)
    if "error" in box:
        e = box["error"]
        raise PlannerFailedError(engine, f"{type(e).__name__}: {e}") from e
    result = box["result"]
    if result.status.name in ("INTERNAL_ERROR", "UNSUPPORTED_PROBLEM"):
        raise PlannerFailedError(engine, result.status.name.lower().replace("_", " "))
    if result.status.name == "TIMEOUT":
        raise PlannerTimeoutError(engine, timeout)
    return result
