"""Action scripts and primitives: immutable values.

An :class:`ActionScript` is the paper's α(p1:t1, ..., pm:tm) with pre-conditions Π, operating conditions
Ω, success post-conditions Σ, failure post-conditions Φ and a sequence of steps; a primitive has the same
signature and conditions and no steps (a body performs it). Condition sets are :class:`CondSet`: sets
for equality, but they remember insertion order, so files, descriptions and diffs read the way the person
wrote them. Every change returns a new value (``dataclasses.replace``).

Type-checking a script against a types file and the signatures its steps call is
:mod:`minidiarc.agent.typecheck`'s job.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from operator import attrgetter
from typing import Iterable, Iterator

from .errors import ArityError, ScriptError
from .terms import NAME_RE, Compound, Term, Var

CONDITION_KINDS = ("pre", "operating", "post", "failure")
"""The four condition sets Π, Ω, Σ, Φ, by their file keys."""


class CondSet:
    """An immutable set of formulas that keeps the order in which they were added."""

    __slots__ = ("_items", "_set")

    def __init__(self, items: Iterable[Compound] = ()):
        try:
            ordered = tuple(dict.fromkeys(items))
        except TypeError:
            raise ScriptError(f"conditions must be formulas such as holding(?a,?o), not {items!r}") from None
        for f in ordered:
            if type(f) is not Compound:
                raise ScriptError(f"a condition must be a formula such as holding(?a,?o), not {f!r}")
        object.__setattr__(self, "_items", ordered)
        object.__setattr__(self, "_set", frozenset(ordered))

    @classmethod
    def of_formulas(cls, formulas: tuple) -> "CondSet":
        """A set of values already known to be formulas (the parser's compounds): the per-item type
        check is skipped, nothing else."""
        if not formulas:
            return _EMPTY
        c = _ThawedCondSet()
        c._set = members = frozenset(formulas)
        c._items = formulas if len(members) == len(formulas) else tuple(dict.fromkeys(formulas))
        c.__class__ = cls
        return c

    def __setattr__(self, key, value):
        raise AttributeError("condition sets are immutable")

    def __iter__(self) -> Iterator[Compound]:
        return iter(self._items)

    def __len__(self):
        return len(self._items)

    def __contains__(self, f):
        return f in self._set

    def __eq__(self, other):
        if isinstance(other, CondSet):
            return self._set == other._set
        if isinstance(other, (set, frozenset)):
            return self._set == other
        return NotImplemented

    def __hash__(self):
        return hash(self._set)

    def __repr__(self):
        return "CondSet([" + ", ".join(map(str, self._items)) + "])"

    def __reduce__(self):
        return (CondSet, (self._items,))

    @property
    def items(self) -> tuple[Compound, ...]:
        return self._items

    def add(self, f: Compound) -> "CondSet":
        return self if f in self._set else CondSet(self._items + (f,))

    def remove(self, f: Compound) -> "CondSet":
        return CondSet(x for x in self._items if x != f)

    def swap(self, old: Compound, new: Compound) -> "CondSet":
        """``old`` replaced by ``new`` in its place (``new`` already present: ``old`` just goes)."""
        if new in self._set:
            return self.remove(old)
        return CondSet(new if x == old else x for x in self._items)


class _ThawedCondSet:
    """A condition set being built: its slots without the guard against assignment (plain assignments
    cost less than ``object.__setattr__``; the set then takes its class)."""

    __slots__ = CondSet.__slots__
    __setattr__ = object.__setattr__


_EMPTY = CondSet()


@dataclass(frozen=True)
class Param:
    name: str
    type: str

    def __post_init__(self):
        if not isinstance(self.name, str) or not NAME_RE.match(self.name):
            raise ScriptError(f"invalid parameter name {self.name!r}")
        if not isinstance(self.type, str) or not NAME_RE.match(self.type):
            raise ScriptError(f"invalid type name {self.type!r} for parameter {self.name}")
        object.__setattr__(self, "_var", Var(self.name))

    @property
    def var(self) -> Var:
        """The parameter as a variable: made once (the operators and the dry run ask for it per step)."""
        return self._var


_param_name = attrgetter("name")

Signature = tuple  # (name, (type, ...))


_FRAME_WORD = re.compile(r"[a-z][a-z']*\Z|\{([A-Za-z][A-Za-z0-9_]*)\}\Z")


def check_phrasing(name: str, params, say) -> tuple[str, ...]:
    """``say`` as a tuple of frames, each words and ``{param}`` slots naming parameters of ``name``."""
    if isinstance(say, str) or not isinstance(say, (tuple, list)):
        raise ScriptError(f"action {name}: say must be a list of phrases such as 'offer {{act2}} {{obj}}', "
                          f"found {say!r}")
    frames = []
    for frame in say:
        if not isinstance(frame, str) or not frame.split():
            raise ScriptError(f"action {name}: a phrase in say must be words, found {frame!r}")
        for word in frame.split():
            m = _FRAME_WORD.match(word)
            if m is None:
                raise ScriptError(f"action {name}: say {frame!r}: {word!r} is neither a lower-case word nor "
                                  f"a {{parameter}}")
            if m.group(1) is not None and m.group(1) not in params:
                raise ScriptError(f"action {name}: say {frame!r} names {{{m.group(1)}}}, which is not a "
                                  f"parameter ({', '.join(params) or 'none'})")
        if _FRAME_WORD.match(frame.split()[0]).group(1) is not None:
            raise ScriptError(f"action {name}: say {frame!r} must start with a word, not a parameter")
        frames.append(" ".join(frame.split()))
    return tuple(frames)


@dataclass(frozen=True)
class ActionScript:
    """An action script (``primitive=False``) or a primitive's declaration (``primitive=True``)."""
    name: str
    params: tuple[Param, ...] = ()
    pre: CondSet = field(default_factory=CondSet)
    operating: CondSet = field(default_factory=CondSet)
    post: CondSet = field(default_factory=CondSet)
    failure: CondSet = field(default_factory=CondSet)
    steps: tuple[Compound, ...] = ()
    primitive: bool = False
    description: str | None = None
    say: tuple[str, ...] = ()
    """How the action is said: frames of words and ``{param}`` slots (``offer {act2} {obj}``), the first the
    one the robot says; none: the language's own lexicon, or the name split into words."""

    def __post_init__(self):
        if not isinstance(self.name, str) or not NAME_RE.match(self.name) or "-" in self.name:
            raise ScriptError(f"invalid action name {self.name!r}: letters, digits and '_' only")
        params = tuple(self.params)
        names = [p.name for p in params]
        if len(set(names)) != len(names):
            dup = next(n for n in names if names.count(n) > 1)
            raise ScriptError(f"action {self.name}: parameter {dup} is declared twice")
        object.__setattr__(self, "params", params)
        for kind in CONDITION_KINDS:
            value = getattr(self, kind)
            if not isinstance(value, CondSet):
                object.__setattr__(self, kind, CondSet(value))
        steps = tuple(self.steps)
        for s in steps:
            if type(s) is not Compound:
                raise ScriptError(f"action {self.name}: a step must be an action goal such as graspObj(?a,?o), not {s!r}")
        if self.primitive and steps:
            raise ScriptError(f"primitive {self.name} cannot have steps")
        object.__setattr__(self, "steps", steps)
        object.__setattr__(self, "say", check_phrasing(self.name, names, self.say))

    @classmethod
    def from_parts(cls, name, params: tuple, pre: CondSet, operating: CondSet, post: CondSet, failure: CondSet,
                   steps: tuple, primitive: bool, description, say: tuple = ()) -> "ActionScript":
        """The constructor for the codec, whose parts are already of the right kinds (a tuple of Params,
        CondSets, a tuple of the parser's compounds): the same checks as ``__post_init__`` on the rest.
        The fields are set at once, as a frozen dataclass keeps them (in the instance's ``__dict__``)."""
        if type(name) is not str or not NAME_RE.match(name) or "-" in name:
            raise ScriptError(f"invalid action name {name!r}: letters, digits and '_' only")
        if len(params) > 1 and len(set(map(_param_name, params))) != len(params):
            names = [p.name for p in params]
            dup = next(n for n in names if names.count(n) > 1)
            raise ScriptError(f"action {name}: parameter {dup} is declared twice")
        if primitive and steps:
            raise ScriptError(f"primitive {name} cannot have steps")
        self = object.__new__(cls)
        vars(self).update(name=name, params=params, pre=pre, operating=operating, post=post, failure=failure,
                          steps=steps, primitive=primitive, description=description,
                          say=check_phrasing(name, [p.name for p in params], say) if say else ())
        return self

    # --- derived views ----------------------------------------------------------------------------

    @property
    def signature(self) -> Signature:
        return (self.name, tuple(p.type for p in self.params))

    @property
    def param_types(self) -> dict[str, str]:
        return {p.name: p.type for p in self.params}

    @property
    def variables(self) -> tuple[Var, ...]:
        return tuple(p.var for p in self.params)

    @property
    def head(self) -> Compound:
        """The script applied to its own parameters: ``pass(?act1,?act2,?obj)``."""
        return Compound(self.name, self.variables)

    def conditions(self, kind: str) -> CondSet:
        if kind not in CONDITION_KINDS:
            raise ScriptError(f"unknown condition set {kind!r}; expected one of {', '.join(CONDITION_KINDS)}")
        return getattr(self, kind)

    def with_conditions(self, kind: str, value: CondSet) -> "ActionScript":
        self.conditions(kind)
        return replace(self, **{kind: value})

    def with_steps(self, steps: Iterable[Compound]) -> "ActionScript":
        return replace(self, steps=tuple(steps))

    def renamed(self, name: str) -> "ActionScript":
        return replace(self, name=name)

    def binding(self, goal: Compound) -> dict[Var, Term]:
        """Bind the parameters to the goal's arguments by position (``pass(self,brad,knife)``)."""
        if goal.functor != self.name:
            raise ScriptError(f"goal {goal} does not call {self.name}")
        if len(goal.args) != len(self.params):
            raise ArityError("action", self.name, len(self.params), len(goal.args))
        return {p.var: a for p, a in zip(self.params, goal.args)}


def same_interface(a: ActionScript, b: ActionScript) -> bool:
    """Signature, pre-conditions and effects unchanged: the paper's overwrite condition."""
    return a.signature == b.signature and a.pre == b.pre and a.post == b.post and a.failure == b.failure
