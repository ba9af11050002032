"""Lookup by effect: which current scripts have a success post-condition that unifies with a goal.

A store of 100,000 scripts has thousands of post-conditions of each predicate, and a lookup may decode
only the scripts it returns. So the index files each post-condition *text* (as the journal has it, so
nothing is parsed to build it) under its key — predicate and sign, ``holding(..)`` or
``not(holding(..))`` — and, when the text is flat (``holding(?a,knife)``: each argument a name or a
variable), under its *shape*: the constants by position, each variable as the position where it first
appears (``holding(?a,knife)`` → ``(0, "knife")``, ``touching(?x,?x)`` → ``(0, 0)``). A flat goal of
constants unifies with exactly the flat post-conditions of the shapes :func:`ground_shapes` lists, a
handful of dictionary look-ups; every other candidate (a nested or malformed text, a goal with
variables) is only *possible* and is checked by unifying its parsed post-conditions.

The unifier of a post-condition with a goal is the kernel's :func:`~minidiarc.agent.terms.unify`; for a
goal without variables, the common case, :func:`unify_ground` gives the same unifier in one pass.
Candidates are indexed by (predicate, negated): a post-condition negating a bare variable, ``not(?x)``,
is found only by ``not(?y)``-style goals filed under the same key, and a goal ``not(?y)`` does not
search every negated predicate (neither says what the robot achieves).
"""

from __future__ import annotations

import re
from itertools import product
from typing import Iterable, Iterator

from ..errors import FormulaSyntaxError
from ..terms import Compound, Const, Term, Var, is_ground, is_negation, parse_formula, unify

Key = tuple[str, bool]
Shape = tuple          # per argument: a constant's name (str), or a variable's first position (int)

_NAME = r"[A-Za-z0-9_]+(?:-[A-Za-z0-9_]+)*"
_FLAT = re.compile(rf"(?:(not)\()?({_NAME})\(((?:\??{_NAME})(?:,\??{_NAME})*)?\)(?(1)\))\Z")
"""A flat canonical post-condition, bare or under one ``not``: the negation, the predicate, the
arguments. ``not(a)`` is the flat compound ``not`` of ``a``, as the parser reads it too."""

MAX_ENUMERATED = 6
"""The largest arity whose shapes a ground goal lists (2**arity look-ups); longer ones scan the shapes."""

READ_KEPT = 1 << 14
"""How many texts an index remembers having read (a store repeats a vocabulary of a few hundred)."""


def formula_key(f: Compound) -> Key:
    """(predicate, negated) of a formula."""
    if is_negation(f) and type(f.args[0]) is Compound:
        return (f.args[0].functor, True)
    return (f.functor, False)


def read_text(text: str) -> tuple[Key, Shape | None, bool]:
    """The key of a post-condition text, its shape (None: not flat) and whether it parses, read off
    the text when it is flat. A malformed text gets a key from its head (decoding the script reports
    it)."""
    m = _FLAT.match(text)
    if m is not None:
        negated, functor, args = m.groups()
        first: dict[str, int] = {}       # variable -> where it first appears
        shape = tuple(first.setdefault(a, i) if a[0] == "?" else a
                      for i, a in enumerate(args.split(",") if args else ()))
        return (functor, negated is not None), shape, True
    try:
        return formula_key(parse_formula(text)), None, True
    except FormulaSyntaxError:
        head, _, rest = text.partition("(")
        head = head.strip()
        return ((head, False) if head != "not" else (rest.partition("(")[0].strip(), True)), None, False


def ground_shapes(names: tuple[str, ...]) -> Iterable[Shape]:
    """Every shape of a flat post-condition that unifies with a flat goal of the constants ``names``:
    at each position the goal's constant, a variable first seen there, or a variable seen before at a
    position holding the same constant."""
    if len(set(names)) == len(names):         # no constant twice: no variable can stand twice
        return product(*zip(names, range(len(names))))
    shapes: list[Shape] = [()]
    for i, c in enumerate(names):
        shapes = [s + (x,) for s in shapes
                  for x in (c, i, *{j for j in s if type(j) is int and names[j] == c})]
    return shapes


def may_fit(shape: Shape, args: tuple[Term, ...]) -> bool:
    """Whether a post-condition of ``shape`` may unify with a goal of ``args`` (position by position;
    the unifier decides)."""
    if len(shape) != len(args):
        return False
    for s, a in zip(shape, args):
        t = type(a)
        if type(s) is str and (t is Compound or (t is Const and a.name != s)):
            return False
    return True


def unify_ground(pattern: Term, ground: Term) -> dict | None:
    """:func:`~minidiarc.agent.terms.unify` of ``pattern`` with a term without variables: each variable
    of the pattern is bound to the sub-term at its place, a repeated one to equal sub-terms."""
    theta: dict = {}
    stack = [(pattern, ground)]
    while stack:
        p, g = stack.pop()
        t = type(p)
        if t is Var:
            bound = theta.get(p)
            if bound is None:
                theta[p] = g
            elif bound != g:
                return None
        elif t is Const:
            if p != g:
                return None
        elif type(g) is not Compound or p.functor != g.functor or len(p.args) != len(g.args):
            return None
        else:
            stack.extend(zip(p.args, g.args))
    return theta


def first_unifier(posts: Iterable[Compound], goal: Compound, ground: bool | None = None) -> dict | None:
    """The unifier of ``goal`` with the first of ``posts`` that unifies with it (``ground``: whether the
    goal is without variables, if the caller knows)."""
    match = unify_ground if (is_ground(goal) if ground is None else ground) else unify
    functor = goal.functor
    for f in posts:
        if f.functor == functor:        # two formulas of different predicates never unify
            theta = match(f, goal)
            if theta is not None:
                return theta
    return None


class EffectIndex:
    """Names by the post-condition texts of their current versions (see the module docstring).

    Each name is filed with a *stamp*, the seq of the change that made its version current: candidates
    come newest change first."""

    def __init__(self):
        self._flat: dict[Key, dict[Shape, dict[str, int]]] = {}   # key -> shape -> name -> stamp
        self._other: dict[Key, dict[str, int]] = {}               # key -> name -> stamp (not flat)
        self._read: dict[str, tuple[Key, Shape | None, bool]] = {}   # read_text of the texts seen

    def add(self, name: str, texts: tuple, stamp: int) -> None:
        for key, shape in self._entries(texts):
            if shape is None:
                self._other.setdefault(key, {})[name] = stamp
            else:
                self._flat.setdefault(key, {}).setdefault(shape, {})[name] = stamp

    def remove(self, name: str, texts: tuple) -> None:
        for key, shape in self._entries(texts):
            if shape is None:
                _discard(self._other, key, name)
            elif key in self._flat:
                _discard(self._flat[key], shape, name)
                if not self._flat[key]:
                    del self._flat[key]

    def _entries(self, texts: tuple) -> Iterator[tuple[Key, Shape | None]]:
        """Where a version with these post-condition texts is filed: under each text's key, by its
        shape when it is flat, except where the shape does not tell. A list holding something that is
        not a well-formed text is filed by keys alone (a lookup that meets it must say it cannot be
        decoded); and beside ``not(?x)``, which unifies with every negation, the negated texts are
        filed by key alone, so that a negated goal of their key finds them and is unified with
        ``not(?x)`` too. A store repeats its texts, so each is read once."""
        if not texts:
            return
        seen = self._read
        read = []
        for t in texts:
            if type(t) is str:
                r = seen.get(t)
                if r is None:
                    if len(seen) >= READ_KEPT:
                        seen.clear()
                    r = seen[t] = read_text(t)
                read.append(r)
        odd = len(read) < len(texts) or not all(ok for _, _, ok in read)
        negates_a_variable = any(key == ("not", False) and shape == (0,) for key, shape, _ in read)
        for key, shape, _ in read:
            yield key, None if odd or (negates_a_variable and key[1]) else shape

    def candidates(self, goal: Compound) -> Iterator[tuple[str, bool]]:
        """``(name, sure)`` for every name that may have a post-condition unifying with ``goal``, newest
        change first (a name may come more than once); ``sure``: one does."""
        key = formula_key(goal)
        inner = goal.args[0] if key[1] else goal
        names = constant_names(inner)
        shapes = self._flat.get(key)
        buckets = []
        if shapes and names is not None and len(names) <= MAX_ENUMERATED:
            buckets = [(found, True) for found in map(shapes.get, ground_shapes(names)) if found]
        elif shapes:
            buckets = [(found, False) for shape, found in shapes.items() if may_fit(shape, inner.args)]
        other = self._other.get(key)
        if other:
            buckets.append((other, False))
        return _newest_first(buckets)


def constant_names(f: Compound) -> tuple[str, ...] | None:
    """The names of the arguments of ``f`` when they are all constants (None otherwise)."""
    names = []
    for a in f.args:
        if type(a) is not Const:
            return None
        names.append(a.name)
    return tuple(names)


def _discard(buckets: dict, key, name: str) -> None:
    names = buckets.get(key)
    if names is not None:
        names.pop(name, None)
        if not names:
            del buckets[key]


def _newest_first(buckets: list[tuple[dict[str, int], bool]]) -> Iterator[tuple[str, bool]]:
    """Merge buckets (each ``name -> stamp`` in stamp order) newest first, with each bucket's flag."""
    if len(buckets) == 1:
        names, sure = buckets[0]
        return ((name, sure) for name in reversed(names))
    return _merged(buckets)


def _merged(buckets: list[tuple[dict[str, int], bool]]) -> Iterator[tuple[str, bool]]:
    heads = []                      # [stamp, bucket number, name, sure, the rest of the bucket]
    for i, (names, sure) in enumerate(buckets):
        rest = reversed(names.items())
        name, stamp = next(rest)
        heads.append([stamp, i, name, sure, rest])
    while heads:
        head = max(heads)
        yield head[2], head[3]
        nxt = next(head[4], None)
        if nxt is None:
            heads.remove(head)
        else:
            head[2], head[0] = nxt
