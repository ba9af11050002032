"""The belief state: the ground facts the robot believes, under the closed-world reading.

A fact is believed when it is in the set; ``not(F)`` is believed when ``F`` is not. Asserting ``not(F)``
retracts ``F`` -- the way a success post-condition such as handOver's ``not(holding(?a1,?o1))`` takes
effect. Beliefs change only through effects and initial facts, never by looking at the world: that is
what makes the paper's fourth case (the robot holds the knife but does not know it) possible.
A :class:`Beliefs` is thread-safe; every reader gets a snapshot.
"""

from __future__ import annotations

import threading
from typing import Iterable

from minidiarc.agent.errors import MessageError
from minidiarc.agent.terms import Compound, is_ground, is_negation, unify


class Beliefs:
    def __init__(self, facts: Iterable[Compound] = ()):
        self._facts: set[Compound] = set()
        self._lock = threading.Lock()
        self.assert_all(facts)

    @staticmethod
    def _check(f: Compound) -> Compound:
        if type(f) is not Compound or not is_ground(f):
            raise MessageError(f"a belief must be a ground formula such as holding(self,knife), found {f}")
        if is_negation(f) and type(f.args[0]) is not Compound:
            raise MessageError(f"not(...) must hold a formula, found {f}")
        return f

    def holds(self, f: Compound) -> bool:
        """Believed: ``F`` is in the set, or ``not(F)`` with ``F`` not in it."""
        self._check(f)
        with self._lock:
            return f.args[0] not in self._facts if is_negation(f) else f in self._facts

    def missing(self, formulas: Iterable[Compound]) -> list[Compound]:
        """Those of ``formulas`` that are not believed, in order."""
        return [f for f in formulas if not self.holds(f)]

    def assert_all(self, formulas: Iterable[Compound]) -> tuple[list[Compound], list[Compound]]:
        """Assert each formula (``not(F)`` retracts ``F``); return what was added and what was retracted."""
        fs = [self._check(f) for f in formulas]
        added, removed = [], []
        with self._lock:
            for f in fs:
                if is_negation(f):
                    if f.args[0] in self._facts:
                        self._facts.discard(f.args[0])
                        removed.append(f.args[0])
                elif f not in self._facts:
                    self._facts.add(f)
                    added.append(f)
        return added, removed

    def query(self, pattern: Compound) -> list[Compound]:
        """The believed facts that unify with ``pattern`` (variables allowed), sorted by text."""
        with self._lock:
            facts = list(self._facts)
        return sorted((f for f in facts if unify(pattern, f) is not None), key=str)

    def facts(self) -> list[Compound]:
        with self._lock:
            return sorted(self._facts, key=str)

    def __len__(self) -> int:
        with self._lock:
            return len(self._facts)
