"""Modification predicates as values.

The goal a person's instruction becomes (docs/scripts.md "Modification predicates")::

    modifyAction(TARGET, insert(X), LOCATION)
    modifyAction(TARGET, remove(X), LOCATION)
    modifyAction(TARGET, replace(NEW,OLD), LOCATION)
    modifyAction(NEWTARGET, BASE, OP, LOCATION)      # "show is like pass without release"

with LOCATION one of ``step()``, ``step(before(S))``, ``step(after(S))``, ``pre-condition()``,
``operating-condition()``, ``post-condition(success)``, ``post-condition(failure)``.
:func:`parse_modification` turns the term into a :class:`Modification` (or says precisely what is wrong),
and :meth:`Modification.to_term` gives the canonical predicate back.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, Union

from .errors import MalformedModificationError
from .terms import Compound, Const, Term, parse_term


@dataclass(frozen=True)
class Insert:
    item: Compound

    def to_term(self) -> Compound:
        return Compound("insert", (self.item,))


@dataclass(frozen=True)
class Remove:
    item: Compound

    def to_term(self) -> Compound:
        return Compound("remove", (self.item,))


@dataclass(frozen=True)
class Replace:
    new: Compound
    old: Compound

    def to_term(self) -> Compound:
        return Compound("replace", (self.new, self.old))


Operation = Union[Insert, Remove, Replace]
Side = Literal["before", "after"]


@dataclass(frozen=True)
class StepLocation:
    """Among the steps: appended / first match (no anchor), or before / after the first match of ``anchor``."""
    anchor: Compound | None = None
    side: Side | None = None

    def __post_init__(self):
        if (self.anchor is None) != (self.side is None):
            raise MalformedModificationError("a step location has both an anchor and a side, or neither")

    def to_term(self) -> Compound:
        if self.anchor is None:
            return Compound("step", ())
        return Compound("step", (Compound(self.side, (self.anchor,)),))


@dataclass(frozen=True)
class ConditionLocation:
    """One of the four condition sets, by its script-file key: pre, operating, post, failure."""
    kind: Literal["pre", "operating", "post", "failure"]

    def to_term(self) -> Compound:
        return _CONDITION_TERMS[self.kind]


Location = Union[StepLocation, ConditionLocation]

_CONDITION_TERMS = {
    "pre": Compound("pre-condition", ()),
    "operating": Compound("operating-condition", ()),
    "post": Compound("post-condition", (Const("success"),)),
    "failure": Compound("post-condition", (Const("failure"),)),
}
_CONDITION_KIND_OF = {v: k for k, v in _CONDITION_TERMS.items()}


@dataclass(frozen=True)
class Modification:
    """One modification; ``base`` is set for the "like" form (a new script made from ``base``)."""
    target: Compound
    op: Operation
    location: Location
    base: Compound | None = None

    @property
    def on_steps(self) -> bool:
        return isinstance(self.location, StepLocation)

    @property
    def is_like(self) -> bool:
        return self.base is not None

    def to_term(self) -> Compound:
        if self.base is not None:
            args = (self.target, self.base, self.op.to_term(), self.location.to_term())
        else:
            args = (self.target, self.op.to_term(), self.location.to_term())
        return Compound("modifyAction", args)

    def __str__(self) -> str:
        return str(self.to_term())


def _compound(t: Term, what: str) -> Compound:
    if type(t) is not Compound:
        raise MalformedModificationError(f"{what} must be a predicate such as moveObj(self,knife,up), found {t}")
    return t


def parse_operation(t: Term) -> Operation:
    if type(t) is Compound:
        if t.functor == "insert" and len(t.args) == 1:
            return Insert(_compound(t.args[0], "what insert(...) adds"))
        if t.functor == "remove" and len(t.args) == 1:
            return Remove(_compound(t.args[0], "what remove(...) takes away"))
        if t.functor == "replace" and len(t.args) == 2:
            return Replace(_compound(t.args[0], "the new part of replace(NEW,OLD)"),
                           _compound(t.args[1], "the old part of replace(NEW,OLD)"))
    raise MalformedModificationError(f"expected insert(X), remove(X) or replace(NEW,OLD), found {t}")


def parse_location(t: Term) -> Location:
    if type(t) is Compound:
        kind = _CONDITION_KIND_OF.get(t)
        if kind is not None:
            return ConditionLocation(kind)
        if t.functor == "step":
            if not t.args:
                return StepLocation()
            if len(t.args) == 1 and type(t.args[0]) is Compound and t.args[0].functor in ("before", "after") \
                    and len(t.args[0].args) == 1:
                side = t.args[0]
                return StepLocation(_compound(side.args[0], f"the step in {side.functor}(...)"), side.functor)
    raise MalformedModificationError(
        f"expected a location step(), step(before(S)), step(after(S)), pre-condition(), operating-condition(), "
        f"post-condition(success) or post-condition(failure); found {t}")


def parse_modification(term: Term | str) -> Modification:
    """A ``modifyAction(...)`` term (or its text) as a :class:`Modification`."""
    if isinstance(term, str):
        term = parse_term(term)
    if type(term) is not Compound or term.functor != "modifyAction" or len(term.args) not in (3, 4):
        raise MalformedModificationError(
            f"expected modifyAction(TARGET,OP,LOCATION) or modifyAction(NEWTARGET,BASE,OP,LOCATION), found {term}")
    if len(term.args) == 3:
        target, op, loc = term.args
        base = None
    else:
        target, base, op, loc = term.args
        base = _compound(base, "the base script of a 'like' modification")
    return Modification(_compound(target, "the script to modify"), parse_operation(op), parse_location(loc), base)
