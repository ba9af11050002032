"""A script's steps checked by unified-planning's sequential plan validator.

The consistency check asks whether a step contradicts what a later step, the script's operating
conditions or its success post-conditions need. Nothing is known of the world beyond the script's own
pre-conditions, so a literal is *unknown* until a step sets it: each predicate becomes two fluents, "known
true" and "known false", and a condition is violated only when its opposite is known. Every step is a
ground action whose effects are the step's (as the caller computes them); its preconditions are the
called script's pre- and operating conditions, and the script's own operating conditions from the second
step on; the goal is the script's success post-conditions and, unless the last step ends them itself, its
operating conditions.

The validator replays the steps and stops at the first step it cannot apply (or at the goal): its
reason, the step, is mapped back to the conditions that fail in the state it reports; those are recorded,
dropped, and the validation runs again, until the sequence validates. So every problem is found, each
named by step and condition, as the kernel's check reports them.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from ..terms import Compound, is_negation, negate
from .model import up


@dataclass(frozen=True)
class Need:
    """A condition the sequence needs: before step ``step`` (None: at the end), of kind pre/operating/post."""
    kind: str
    step: int | None
    condition: Compound
    own: bool = False        # one of the script's own operating conditions (not a step's)


@dataclass(frozen=True)
class Violation:
    need: Need
    broken_by: int | None    # the step whose effect contradicts it (None: assumed at the start)


def _atom(f: Compound) -> Compound:
    return f.args[0] if is_negation(f) else f


class _Replay:
    """The two-fluent problem of one step sequence."""

    def __init__(self, start: Sequence[Compound], effects: Sequence[Sequence[Compound]]):
        self.u = up()
        self.term = self.u.UserType("term")
        self.objects: dict[str, object] = {}
        self.fluents: dict[tuple[str, int, bool], object] = {}
        self.start, self.effects = tuple(start), [tuple(e) for e in effects]

    def obj(self, t) -> object:
        name = str(t)
        if name not in self.objects:
            self.objects[name] = self.u.Object(f"o{len(self.objects)}", self.term)
        return self.objects[name]

    def known(self, f: Compound, value: bool):
        """The fluent "``f`` is known to be ``value``" of a positive ground atom ``f``."""
        key = (f.functor, len(f.args), value)
        if key not in self.fluents:
            params = {f"x{i}": self.term for i in range(len(f.args))}
            self.fluents[key] = self.u.Fluent(f"{'t' if value else 'f'}{len(self.fluents)}", self.u.BoolType(), **params)
        return self.fluents[key](*[self.obj(a) for a in f.args])

    def contradicted(self, f: Compound):
        """The expression "the opposite of ``f`` is known"."""
        return self.known(_atom(f), is_negation(f))

    def validate(self, needs: Sequence[Need]):
        u = self.u
        problem = u.Problem("steps")
        actions = []
        for i, eff in enumerate(self.effects):
            a = u.InstantaneousAction(f"step{i}")
            for n in needs:
                if n.step == i:
                    a.add_precondition(u.Not(self.contradicted(n.condition)))
            for f in eff:
                atom, positive = _atom(f), not is_negation(f)
                a.add_effect(self.known(atom, positive), True)
                a.add_effect(self.known(atom, not positive), False)
            actions.append(a)
        for n in needs:
            if n.step is None:
                problem.add_goal(u.Not(self.contradicted(n.condition)))
        for f in self.start:                         # fluents and objects exist once every expression is made
            self.known(_atom(f), not is_negation(f))
        for fl in self.fluents.values():
            problem.add_fluent(fl, default_initial_value=False)
        problem.add_objects(self.objects.values())
        problem.add_actions(actions)
        for f in self.start:
            problem.set_initial_value(self.known(_atom(f), not is_negation(f)), True)
        from unified_planning.plans import ActionInstance, SequentialPlan
        plan = SequentialPlan([ActionInstance(a) for a in actions])
        with u.PlanValidator(name="sequential_plan_validator") as validator:
            return validator.validate(problem, plan)


def violations(start: Sequence[Compound], effects: Sequence[Sequence[Compound]], needs: Sequence[Need],
               screen: bool = True) -> list[Violation]:
    """Every need the step sequence breaks (steps' ``effects`` applied in order from ``start``).

    ``screen``: skip the validator when no need's opposite is ever assumed or set (most scripts: steps
    without effects), as it could then break nothing; a test holds this to the validator's answer."""
    known = set(start).union(*effects)
    if screen and not any(negate(n.condition) in known for n in needs):
        return []          # nothing ever makes a needed condition's opposite known: the validator would agree
    replay = _Replay(start, effects)
    needs = list(needs)
    found: list[Violation] = []
    while True:
        result = replay.validate(needs)
        if result.status.name == "VALID":
            return found
        state = result.trace[-1]
        if result.reason.name == "INAPPLICABLE_ACTION":
            at = int(result.inapplicable_action.action.name[len("step"):])
            failing = [n for n in needs if n.step == at]
        else:
            at, failing = len(effects), [n for n in needs if n.step is None]
        broken = [n for n in failing if state.get_value(replay.contradicted(n.condition)).bool_constant_value()]
        if not broken:
            raise RuntimeError(f"the validator refused step {at} but none of its conditions fails")
        for n in broken:
            found.append(Violation(n, _breaker(effects[:at], n.condition)))
            needs.remove(n)


def _breaker(effects: Sequence[Sequence[Compound]], condition: Compound) -> int | None:
    """The last step whose effects contradict ``condition`` (None: it was so from the start)."""
    opposite = Compound("not", (condition,)) if not is_negation(condition) else condition.args[0]
    for i in range(len(effects) - 1, -1, -1):
        if opposite in effects[i]:
            return i
    return None
