"""Ground truth: which world predicates hold in the simulation, read from the physics.

Each predicate is an entry of one explicit registry (name → arity, test); :meth:`GroundTruth.holds`
accepts ground formulas and ``not(...)``, and refuses unknown predicates with the list of known ones.
``on`` is decided by contacts whose normal points up from the lower body, ``within_reach`` by distance
from the agent's hand (a person's hand point, the robot's shoulder) to where the object *is*, so every
answer follows from where things came to rest, not from a flag set by a primitive.
"""

from __future__ import annotations

import math
from typing import Callable

from minidiarc.agent.errors import SimulationError
from minidiarc.agent.terms import Compound, Const, is_ground, is_negation, pred
from minidiarc.agent.vocabulary import SELF
from minidiarc.sim.contact import resting_on

ME = SELF.name


class GroundTruth:
    """The world predicates of one kitchen and the robot body in it (a :class:`~minidiarc.sim.world.World`'s)."""

    def __init__(self, kitchen, body):
        self.kitchen, self.body = kitchen, body
        self.tests: dict[str, tuple[int, Callable[..., bool]]] = {
            "holding": (2, self.holding),
            "on": (2, self.on),
            "within_reach": (2, self.within_reach),
            "raised": (2, self.raised),
            "crouching": (1, self.crouching),
            "standing": (1, self.standing),
            "see": (2, self.see),
        }

    @property
    def known(self) -> tuple[str, ...]:
        return tuple(self.tests)

    def holds(self, formula: Compound) -> bool:
        if type(formula) is not Compound:
            raise SimulationError(f"a world query must be a formula such as holding(self,knife), got {formula!r}")
        if is_negation(formula):
            return not self.holds(formula.args[0])
        if not is_ground(formula):
            raise SimulationError(f"a world query must be ground, {formula} has variables")
        entry = self.tests.get(formula.functor)
        if entry is None:
            raise SimulationError(f"unknown world predicate {formula.functor!r} in {formula}; "
                                  f"known predicates: {', '.join(self.known)}, and not(...)")
        arity, test = entry
        if len(formula.args) != arity:
            raise SimulationError(f"world predicate {formula.functor} takes {arity} argument(s), "
                                  f"{formula} has {len(formula.args)}")
        if not all(type(a) is Const for a in formula.args):
            return False  # a compound where a name belongs names nothing in the world
        return test(*(a.name for a in formula.args))

    def facts(self) -> list[Compound]:
        agents = (SELF,) + tuple(self.kitchen.people)
        objects = tuple(self.kitchen.objects)
        candidates = []
        candidates += [pred("holding", a, o) for a in agents for o in objects]
        candidates += [pred("on", o, t) for o in objects for t in objects + ("table",) if t != o]
        candidates += [pred("within_reach", o, a) for o in objects for a in agents]
        candidates += [pred("raised", SELF, p) for p in self.body.BODYPARTS]
        candidates += [pred(p, a) for p in ("crouching", "standing") for a in agents]
        candidates += [pred("see", a, x) for a in agents for x in objects + tuple(self.kitchen.people) if x != a]
        return sorted((f for f in candidates if self.holds(f)), key=str)

    # --- the predicates -------------------------------------------------------------------------------

    def holding(self, agent: str, obj: str) -> bool:
        if obj not in self.kitchen.objects:
            return False
        if agent == ME:
            return self.body.holding(obj)
        return self.kitchen.person_holding(obj) == agent

    def on(self, upper: str, lower: str) -> bool:
        k = self.kitchen
        a, b = k.objects.get(upper), k.body_of(lower)
        if a is None or b is None or upper == lower:
            return False
        return resting_on(k.client, a, b)

    def within_reach(self, obj: str, agent: str) -> bool:
        if obj not in self.kitchen.objects:
            return False
        where = self.kitchen.position(obj)
        if agent == ME:
            return math.dist(self.body.reach_point, where) <= self.body.reach
        person = self.kitchen.people.get(agent)
        return person is not None and math.dist(person.hand, where) <= person.reach

    def raised(self, agent: str, part: str) -> bool:
        return agent == ME and self.body.raised(part)

    def crouching(self, agent: str) -> bool:
        return agent == ME and self.body.crouching()

    def standing(self, agent: str) -> bool:
        if agent == ME:
            return self.body.standing()
        return agent in self.kitchen.people   # people in the scene stand

    def see(self, agent: str, thing: str) -> bool:
        k = self.kitchen
        present = thing in k.objects or thing in k.people
        if agent == ME:
            return present and thing not in k.undetectable
        return agent in k.people and present and thing != agent
