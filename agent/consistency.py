"""The consistency check: a script's steps validated against its steps' conditions.

The paper's open problem (Discussion and Future Work): a modified script used inside another can break
it, and the break shows only when a post-condition contradicts what a later step needs. Before a change
is stored the step sequence of the modified script, and of every script that uses it, goes through
unified-planning's sequential plan validator (:mod:`minidiarc.agent.planning.validate`), over the
script's own parameters, from its pre-conditions, and its reasons are reported as:

- ``pre``: a step whose pre-conditions are contradicted by what earlier steps established;
- ``operating``: an operating condition (of the script, or of a step) contradicted by a step's effects
  while it should hold (the script's own conditions whose negation it promises, like handOver's
  ``holding``, may end with its last step);
- ``post``: a success post-condition of the script contradicted at the end, or no longer established
  though the original version established it.

A step's effects are its declared success post-conditions, or, for a script without declared effects,
the net effect of its own dry run (so a change inside ``squat`` is seen from ``exercise``). Only what the
change introduces is reported: problems present before the change are left out. Pure functions; the
English is the language component's business.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from .script import ActionScript
from .terms import Compound, negate, substitute

Lookup = Callable[[str], "ActionScript | None"]


@dataclass(frozen=True)
class Problem:
    """One inconsistency found by the dry run, in the terms of ``script``'s own parameters."""
    kind: str                  # "pre" | "operating" | "post"
    script: str                # the script whose run shows the problem
    step_index: int | None     # the step that needs the condition (None: the script's end)
    step: Compound | None
    condition: Compound        # what is needed
    broken_by: int | None      # index of the step whose effect contradicts it (None: never established)
    breaker: Compound | None

    def key(self) -> tuple:
        return (self.kind, self.script, str(self.step), str(self.condition), str(self.breaker))


@dataclass(frozen=True)
class Run:
    """The outcome of one dry run: the final state (literal -> index of the step that set it) and problems."""
    state: dict
    problems: tuple[Problem, ...]

    def effects(self, initial: frozenset) -> tuple[Compound, ...]:
        """Literals the run set that were not simply assumed at the start."""
        return tuple(f for f, by in self.state.items() if by is not None or f not in initial)


def _assert(state: dict, literal: Compound, by: int | None) -> None:
    state.pop(negate(literal), None)
    state[literal] = by


def step_effects(step_script: ActionScript, lookup: Lookup, depth: int = 0) -> tuple[Compound, ...]:
    """What running ``step_script`` establishes, over its own parameters."""
    if step_script.post or step_script.primitive or depth > 8:
        return tuple(step_script.post)
    initial = frozenset(step_script.pre)
    return Run(_final_state(step_script, lookup, depth + 1), ()).effects(initial)


def _steps(script: ActionScript, lookup: Lookup, depth: int) -> list[tuple[ActionScript | None, dict, tuple]]:
    """Per step: the script it calls (None: unknown, the type checker's business), the binding, its effects."""
    out = []
    for step in script.steps:
        callee = lookup(step.functor)
        if callee is None or len(callee.params) != len(step.args):
            out.append((None, {}, ()))
            continue
        binding = {p.var: a for p, a in zip(callee.params, step.args)}
        out.append((callee, binding, tuple(substitute(f, binding) for f in step_effects(callee, lookup, depth))))
    return out


def _final_state(script: ActionScript, lookup: Lookup, depth: int, steps=None) -> dict:
    """The literals known after the steps (literal -> index of the step that set it; None: assumed)."""
    state: dict = {f: None for f in script.pre}
    for i, (_, _, effects) in enumerate(steps if steps is not None else _steps(script, lookup, depth)):
        for f in effects:
            _assert(state, f, i)
    return state


def dry_run(script: ActionScript, lookup: Lookup, depth: int = 0) -> Run:
    """Run ``script``'s steps from its pre-conditions through unified-planning's sequential plan validator
    (:mod:`minidiarc.agent.planning.validate`); report what contradicts what."""
    from .planning.validate import Need, violations
    steps = _steps(script, lookup, depth)
    needs = []
    for i, (callee, binding, _) in enumerate(steps):
        if callee is None:
            continue
        needs += [Need("pre", i, substitute(f, binding)) for f in callee.pre]
        needs += [Need("operating", i, substitute(f, binding)) for f in callee.operating]
    ended_by_self = {f for f in script.operating if negate(f) in script.post}
    for i in range(1, len(steps)):
        needs += [Need("operating", i, f, own=True) for f in script.operating]
    if steps:
        needs += [Need("operating", None, f, own=True) for f in script.operating if f not in ended_by_self]
    needs += [Need("post", None, f) for f in script.post]
    problems: dict = {}
    if needs:
        for v in violations(tuple(script.pre), [e for _, _, e in steps], needs):
            by = v.broken_by
            breaker = script.steps[by] if by is not None else None
            if v.need.own:
                p = Problem("operating", script.name, None, None, v.need.condition, by, breaker)
            elif v.need.step is None:
                p = Problem("post", script.name, None, None, v.need.condition, by, breaker)
            else:
                p = Problem(v.need.kind, script.name, v.need.step, script.steps[v.need.step], v.need.condition,
                            by, breaker)
            problems.setdefault(p.key(), p)
    return Run(_final_state(script, lookup, depth, steps), tuple(problems.values()))


@dataclass(frozen=True)
class Report:
    """What a change would break: problems in the changed script and in the scripts that use it."""
    problems: tuple[Problem, ...]
    checked: tuple[str, ...]

    @property
    def consistent(self) -> bool:
        return not self.problems


def check_change(before: ActionScript | None, after: ActionScript, lookup_before: Lookup, lookup_after: Lookup,
                 users: list[str]) -> Report:
    """Problems the change from ``before`` to ``after`` introduces, in itself and in ``users``.

    ``lookup_before``/``lookup_after`` resolve names as the store would before and after the change
    (after an overwrite, users see the new version; after a retain they keep the original).
    """
    found = []
    old = {p.key() for p in dry_run(before, lookup_before).problems} if before is not None else set()
    new_run = dry_run(after, lookup_after)
    found += [p for p in new_run.problems if p.key() not in old]
    if before is not None:   # post-conditions the original established and the new version no longer does
        old_state = dry_run(before, lookup_before).state
        for f in after.post:
            if f in old_state and f not in new_run.state and negate(f) not in new_run.state:
                found.append(Problem("post", after.name, None, None, f, None, None))
    checked = [after.name]
    for name in users:
        user_before, user_after = lookup_before(name), lookup_after(name)
        if user_after is None:
            continue
        old_keys = {p.key() for p in dry_run(user_before, lookup_before).problems} if user_before else set()
        found += [p for p in dry_run(user_after, lookup_after).problems if p.key() not in old_keys]
        checked.append(name)
    unique = {}
    for p in found:            # the same break at several steps (two squats) is one thing to tell
        unique.setdefault(p.key(), p)
    return Report(tuple(unique.values()), tuple(checked))


def ground_problem(problem: Problem, binding: dict) -> Problem:
    """The problem in the person's terms (``?act`` -> ``self``)."""
    g = lambda t: substitute(t, binding) if t is not None else None
    return Problem(problem.kind, problem.script, problem.step_index, g(problem.step), g(problem.condition),
                   problem.broken_by, g(problem.breaker))

