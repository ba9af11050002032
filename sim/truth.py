"""Ground truth: which world predicates hold in the simulation, read from the physics.

Each predicate is an entry of one explicit registry (name → arity, test); :meth:`GroundTruth.holds`
accepts ground formulas and ``not(...)``, and refuses unknown predicates with the list of known ones.
``on`` is decided by contacts whose normal points up from the lower body, ``left_of``, ``right_of`` and
``in`` by where the bodies' boxes are (:mod:`minidiarc.sim.relations`), ``within_reach`` by where the
object *is*: near a person's hand point, or where the robot's body says its hand gets to, so every
answer follows from where things came to rest, not from a flag set by a primitive.
"""

from __future__ import annotations

import math
from typing import Callable

from minidiarc.agent.errors import SimulationError
from minidiarc.agent.terms import Compound, Const, is_ground, is_negation, pred
from minidiarc.agent.vocabulary import SELF
from minidiarc.sim.contact import resting_on
from minidiarc.sim.relations import beside, inside

ME = SELF.name


class GroundTruth:
    """The world predicates of one :class:`~minidiarc.sim.world.World`."""

    def __init__(self, world):
        """``world``: a :class:`~minidiarc.sim.world.World` (its kitchen and body, read when asked)."""
        self.world = world
        self.tests: dict[str, tuple[int, Callable[..., bool]]] = {
            "holding": (2, self.holding),
            "on": (2, self.on),
            "within_reach": (2, self.within_reach),
            "raised": (2, self.raised),
            "crouching": (1, self.crouching),
            "standing": (1, self.standing),
            "see": (2, self.see),
            "left_of": (2, self.left_of),
            "right_of": (2, self.right_of),
            "in": (2, self.inside),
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
        w = self.world
        agents = (SELF,) + tuple(w.kitchen.people)
        objects = tuple(w.kitchen.objects)
        candidates = []
        candidates += [pred("holding", a, o) for a in agents for o in objects]
        candidates += [pred("on", o, t) for o in objects for t in objects + ("table",) if t != o]
        candidates += [pred(r, o, t) for r in ("left_of", "right_of", "in") for o in objects for t in objects if t != o]
        candidates += [pred("within_reach", o, a) for o in objects for a in agents]
        candidates += [pred("raised", SELF, p) for p in w.body.BODYPARTS]
        candidates += [pred(p, a) for p in ("crouching", "standing") for a in agents]
        candidates += [pred("see", a, x) for a in agents for x in objects + tuple(w.kitchen.people) if x != a]
        return sorted((f for f in candidates if self.holds(f)), key=str)

    # --- the predicates -------------------------------------------------------------------------------

    def holding(self, agent: str, obj: str) -> bool:
        w = self.world
        if obj not in w.kitchen.objects:
            return False
        if agent == ME:
            return w.body.holding(obj)
        return w.kitchen.person_holding(obj) == agent

    def on(self, upper: str, lower: str) -> bool:
        k = self.world.kitchen
        a, b = k.objects.get(upper), k.body_of(lower)
        if a is None or b is None or upper == lower:
            return False
        return resting_on(k.client, a, b)

    def _pair(self, a: str, b: str) -> tuple[int, int] | None:
        k = self.world.kitchen
        if a == b or a not in k.objects or b not in k.objects:
            return None
        return k.objects[a], k.objects[b]

    def left_of(self, thing: str, ref: str) -> bool:
        pair = self._pair(thing, ref)
        return pair is not None and beside(self.world.kitchen.client, *pair, "left", self.world.body.yaw)

    def right_of(self, thing: str, ref: str) -> bool:
        pair = self._pair(thing, ref)
        return pair is not None and beside(self.world.kitchen.client, *pair, "right", self.world.body.yaw)

    def inside(self, thing: str, container: str) -> bool:
        pair = self._pair(thing, container)
        return pair is not None and inside(self.world.kitchen.client, *pair)

    def within_reach(self, obj: str, agent: str) -> bool:
        w = self.world
        if obj not in w.kitchen.objects:
            return False
        if agent == ME:
            return w.body.within_reach(obj)
        where = w.kitchen.position(obj)
        person = w.kitchen.people.get(agent)
        return person is not None and math.dist(person.hand, where) <= person.reach

    def raised(self, agent: str, part: str) -> bool:
        return agent == ME and self.world.body.raised(part)

    def crouching(self, agent: str) -> bool:
        return agent == ME and self.world.body.crouching()

    def standing(self, agent: str) -> bool:
        if agent == ME:
            return self.world.body.standing()
        return agent in self.world.kitchen.people   # people in the scene stand

    def see(self, agent: str, thing: str) -> bool:
        k = self.world.kitchen
        present = thing in k.objects or thing in k.people
        if agent == ME:
            return present and thing not in k.undetectable
        return agent in k.people and present and thing != agent
