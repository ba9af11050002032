"""Terms and formulas, and their canonical text form.

A term is a constant (``knife``), a variable (``?obj``) or a compound (``toward(?act2)``). Formulas are
compounds too: a predicate over terms, or ``not(formula)``; goal predicates and modification predicates
are the same values. Terms are immutable and hashable (their hash is computed once), so condition sets
are plain sets and terms can be dictionary keys. ``parse_term(str(t)) == t`` for every term.

Parsing remembers recent texts, because stores and bus messages repeat the same formulas many times.
The lark grammar ``grammars/terms.lark`` defines the language; two hand scanners read the well-formed
texts, and the LALR parser built from the grammar (on first use, with the tree-to-term transformation done
inside it) reads the rest and says where an ill-formed text goes wrong. A process that only ever reads
well-formed texts -- most of the components -- neither imports lark nor builds the parser.
"""

from __future__ import annotations

import re
from functools import cache, lru_cache
from typing import Iterator, Mapping, Union

from .errors import FormulaSyntaxError

NAME_RE = re.compile(r"[A-Za-z0-9_]+(-[A-Za-z0-9_]+)*\Z")


def _check_name(name: str, what: str) -> None:
    if not isinstance(name, str) or not NAME_RE.match(name):
        raise ValueError(f"invalid {what} name {name!r}: letters, digits, '_' and inner '-' only")


class _Term:
    """What every term shares: immutability, and its canonical text with that text's hash, made once
    (printing a term is free, and hashing never walks its arguments)."""

    __slots__ = ("_hash", "_text")

    def __setattr__(self, key, value):
        raise AttributeError("terms are immutable")

    def __hash__(self):
        return self._hash

    def __str__(self):
        return self._text


class _Atom(_Term):
    """What constants and variables share: a checked name."""

    __slots__ = ("name",)
    _PREFIX = ""
    _WHAT = ""

    def __init__(self, name: str):
        _check_name(name, self._WHAT)
        _init_atom(self, name)

    def __eq__(self, other):
        return self is other or (type(other) is type(self) and other.name == self.name)

    __hash__ = _Term.__hash__        # defining __eq__ would drop the inherited one

    def __repr__(self):
        return f"{type(self).__name__}({self.name!r})"

    def __reduce__(self):
        return (type(self), (self.name,))


class Const(_Atom):
    """A constant: an individual (``knife``, ``self``), a direction (``up``) or a keyword (``success``)."""

    __slots__ = ()
    _WHAT = "constant"


class Var(_Atom):
    """A variable, written ``?name``; in a script, a parameter."""

    __slots__ = ()
    _PREFIX, _WHAT = "?", "variable"


def _init_atom(atom: _Atom, name: str, _set=object.__setattr__) -> None:
    text = atom._PREFIX + name
    _set(atom, "name", name)
    _set(atom, "_text", text)
    _set(atom, "_hash", hash(text))


class Compound(_Term):
    """A functor applied to arguments: a predicate, a goal, ``toward(?x)``, ``step()``.

    A compound carries its canonical text, made when it is built (or the very text it was parsed
    from), and is equal to another exactly when the texts are (the text is one-to-one: ``parse_term``
    reads it back), so comparing and hashing never walk the arguments, and printing is free."""

    __slots__ = ("functor", "args")

    def __new__(cls, functor: str, args: tuple = ()):
        _check_name(functor, "functor")
        args = tuple(args)
        for a in args:
            if type(a) not in _TERM_TYPES:
                raise TypeError(f"argument {a!r} of {functor} is not a term")
        return _compound(functor, args)

    def __eq__(self, other):
        return self is other or (type(other) is Compound and other._text == self._text)

    __hash__ = _Term.__hash__

    def __repr__(self):
        return f"Compound({self.functor!r}, {self.args!r})"

    def __reduce__(self):
        return (Compound, (self.functor, self.args))

    @property
    def arity(self) -> int:
        return len(self.args)


class _ThawedCompound(_Term):
    """A compound being built: a compound's slots without its guard against assignment. Setting four
    slots through ``object.__setattr__`` costs more than building the rest of a parsed formula, so
    :func:`_compound` fills one of these with plain assignments and then gives it its class."""

    __slots__ = Compound.__slots__
    __setattr__ = object.__setattr__


def _compound(functor: str, args: tuple, text: str | None = None) -> Compound:
    """A compound of a checked functor and terms; ``text``: its canonical text, when the caller has it
    (the text a flat formula was parsed from)."""
    c = _ThawedCompound()
    c.functor = functor
    c.args = args
    c._text = text = f"{functor}({','.join([a._text for a in args])})" if text is None else text
    c._hash = hash(text)
    c.__class__ = Compound
    return c


def _const(name: str) -> Const:
    """A constant whose name the scanner has already matched: no second regex check."""
    c = object.__new__(Const)
    _init_atom(c, name)
    return c


def _var(name: str) -> Var:
    v = object.__new__(Var)
    _init_atom(v, name)
    return v


Term = Union[Const, Var, Compound]
_TERM_TYPES = (Const, Var, Compound)


def is_term(x) -> bool:
    return type(x) in _TERM_TYPES


# --- constructors that read well --------------------------------------------------------------------

def pred(functor: str, *args: Term | str) -> Compound:
    """``pred("holding", "?a", "knife")``: strings starting with ``?`` become variables, others constants."""
    return Compound(functor, tuple(_coerce(a) for a in args))


def _coerce(a) -> Term:
    if type(a) in _TERM_TYPES:
        return a
    if isinstance(a, str):
        return Var(a[1:]) if a.startswith("?") else Const(a)
    raise TypeError(f"cannot make a term of {a!r}")


def negate(formula: Compound) -> Compound:
    """``not(f)``, and ``f`` again for ``not(f)``: double negation is removed."""
    if formula.functor == "not" and len(formula.args) == 1 and type(formula.args[0]) is Compound:
        return formula.args[0]
    return Compound("not", (formula,))


def is_negation(formula: Term) -> bool:
    return type(formula) is Compound and formula.functor == "not" and len(formula.args) == 1


# --- structure --------------------------------------------------------------------------------------

def walk(term: Term) -> Iterator[Term]:
    """Every sub-term, the term itself first (pre-order)."""
    yield term
    if type(term) is Compound:
        for a in term.args:
            yield from walk(a)


def variables(term: Term) -> set[Var]:
    return {t for t in walk(term) if type(t) is Var}


def constants(term: Term) -> set[Const]:
    return {t for t in walk(term) if type(t) is Const}


def is_ground(term: Term) -> bool:
    return not any(type(t) is Var for t in walk(term))


def substitute(term: Term, binding: Mapping[Term, Term]) -> Term:
    """Replace every sub-term found as a key of ``binding`` (variables to ground, constants to lift)."""
    if not binding:
        return term
    hit = binding.get(term)
    if hit is not None:
        return hit
    if type(term) is Compound and term.args:
        new_args = tuple(substitute(a, binding) for a in term.args)
        if new_args != term.args:
            for a in new_args:       # the functor is a checked one already; a binding's value may not be a term
                if type(a) not in _TERM_TYPES:
                    return Compound(term.functor, new_args)      # raises the error that names it
            return _compound(term.functor, new_args)
    return term


def unify(a: Term, b: Term, binding: dict[Var, Term] | None = None) -> dict[Var, Term] | None:
    """Most general unifier of ``a`` and ``b`` extending ``binding`` (a new dict), or None."""
    theta = dict(binding or {})
    stack = [(a, b)]
    while stack:
        x, y = stack.pop()
        x, y = _walk_var(x, theta), _walk_var(y, theta)
        if x == y:
            continue
        if type(x) is Var:
            if _occurs(x, y, theta):
                return None
            theta[x] = y
        elif type(y) is Var:
            if _occurs(y, x, theta):
                return None
            theta[y] = x
        elif type(x) is Compound and type(y) is Compound and x.functor == y.functor and len(x.args) == len(y.args):
            stack.extend(zip(x.args, y.args))
        else:
            return None
    return theta


def _walk_var(t: Term, theta):
    while type(t) is Var and t in theta:
        t = theta[t]
    return t


def _occurs(v: Var, t: Term, theta) -> bool:
    t = _walk_var(t, theta)
    if t == v:
        return True
    return type(t) is Compound and any(_occurs(v, a, theta) for a in t.args)


# --- parsing ----------------------------------------------------------------------------------------

def load_grammar(name: str) -> str:
    """The text of a grammar shipped in ``grammars/``."""
    from importlib import resources
    return resources.files("minidiarc.grammars").joinpath(name).read_text(encoding="utf-8")


@cache
def lark_parser():
    """The LALR parser of ``grammars/terms.lark``, which makes terms as it parses; built once, when first
    needed."""
    import lark

    class ToTerm(lark.Transformer):
        def compound(self, items):
            name, *args = items
            if args == [None]:
                args = []
            return Compound(str(name), tuple(args))

        def var(self, items):
            return Var(str(items[0]))

        def const(self, items):
            return Const(str(items[0]))

    return lark.Lark(load_grammar("terms.lark"), parser="lalr", transformer=ToTerm(), maybe_placeholders=True)


_TOKEN = re.compile(r"\s*(?:(\?)?([A-Za-z0-9_]+(?:-[A-Za-z0-9_]+)*)(\()?|(\))|(,))")


MAX_DEPTH = 100
"""The deepest nesting of compounds a text may have. Goals and justifications nest a dozen deep; a text
nested thousands deep (from a malformed or hostile message) would overflow the recursion of printing,
comparing and substituting, so it is refused where it is parsed."""


def _too_deep(text: str, column: int) -> FormulaSyntaxError:
    return FormulaSyntaxError(text, column, f"a term nested at most {MAX_DEPTH} deep", "deeper nesting")


def _depth(term: Term) -> int:
    deepest, stack = 0, [(term, 1)]
    while stack:
        t, d = stack.pop()
        if type(t) is Compound:
            deepest = max(deepest, d)
            stack.extend((a, d + 1) for a in t.args)
    return deepest


def _fast_parse(text: str) -> Term | None:
    """A scanner for well-formed input, beside the LALR parser; None on anything doubtful.

    The lark grammar stays the definition of the language: whatever this scanner does not accept
    goes to lark, which either parses it or reports the error with its place; a property test keeps
    the two in agreement.
    """
    stack: list[list] = []     # open compounds: [functor, args]
    result = None
    expect_term = True         # after '(' or ',' or at the start
    pos, end = 0, len(text)
    match = _TOKEN.match
    while pos < end:
        m = match(text, pos)
        if m is None:
            return None if text[pos:].strip() else (result if not stack and not expect_term else None)
        pos = m.end()
        q, name, lpar, rpar, comma = m.groups()
        if name is not None:
            if not expect_term or result is not None:
                return None
            if lpar:
                if q:
                    return None
                stack.append([name, []])
                if len(stack) > MAX_DEPTH:
                    raise _too_deep(text, m.start(2) + 1)
                continue              # expect a term or ')'
            term = _var(name) if q else _const(name)
            if stack:
                stack[-1][1].append(term)
                expect_term = False
            else:
                result = term
                expect_term = False
        elif rpar is not None:
            if not stack:
                return None
            functor, args = stack[-1]
            if expect_term and args:        # "f(a,)"
                return None
            stack.pop()
            term = _compound(functor, tuple(args))
            if stack:
                stack[-1][1].append(term)
            else:
                result = term
            expect_term = False
        else:  # comma
            if expect_term or not stack:
                return None
            expect_term = True
    if stack or result is None:
        return None
    return result


@lru_cache(maxsize=1 << 16)
def atom(text: str) -> Term:
    """The constant or variable (``?name``) a text names, its name checked once: one shared value per
    name for every flat compound parsed (terms are immutable). ValueError for a text that is not a
    name (not remembered)."""
    if text[:1] == "?":
        _check_name(text[1:], "variable")
        return _var(text[1:])
    _check_name(text, "constant")
    return _const(text)


def _flat_parse(text: str) -> Compound | None:
    """The commonest formulas, a functor of constants and variables in canonical form
    (``holding(?a1,knife)``, ``step()``), cut at its parentheses and commas, each argument checked by
    the table that interns it; None for anything else. Such a text is canonical: it is the compound's
    own. (Functors are not interned: a store has as many as it has scripts.)"""
    head, paren, rest = text.partition("(")
    inner = rest[:-1]
    if not paren or rest[-1:] != ")" or "(" in inner or ")" in inner or not NAME_RE.match(head):
        return None
    try:
        return _compound(head, tuple(map(atom, inner.split(","))) if inner else (), text)
    except ValueError:
        return None


@lru_cache(maxsize=1 << 16)
def parse_term(text: str) -> Term:
    """Parse the canonical text of a term; raise :class:`FormulaSyntaxError` saying where and why."""
    if type(text) is not str:
        if not isinstance(text, str):
            raise FormulaSyntaxError(repr(text), 1, "a term as text", type(text).__name__)
        text = str(text)         # a str subclass: the text a compound keeps is a plain one
    fast = _flat_parse(text) or _fast_parse(text)
    if fast is not None:
        return fast
    return _lark_parse(text)


def _lark_parse(text: str) -> Term:
    """What the scanners did not read, read by the grammar: a term, or the error saying where and why."""
    import lark
    try:
        term = lark_parser().parse(text)
    except lark.exceptions.UnexpectedCharacters as e:
        raise FormulaSyntaxError(text, e.column, _describe(e.allowed), repr(text[e.pos_in_stream])) from None
    except lark.exceptions.UnexpectedToken as e:
        found = "the end" if e.token.type == "$END" else repr(str(e.token))
        at_end = e.token.type == "$END"
        column = len(text) + 1 if at_end or not isinstance(e.column, int) or e.column < 1 else e.column
        raise FormulaSyntaxError(text, column, _describe(e.expected), found) from None
    except lark.exceptions.UnexpectedEOF as e:
        raise FormulaSyntaxError(text, len(text) + 1, _describe(e.expected), "the end") from None
    if _depth(term) > MAX_DEPTH:
        raise _too_deep(text, 1)
    return term


def parse_formula(text: str) -> Compound:
    """Parse a formula: a predicate or ``not(...)`` — a compound, never a bare constant or variable."""
    term = parse_term(text)
    if type(term) is not Compound:
        raise FormulaSyntaxError(text, 1, "a predicate such as holding(?a,?o)", repr(text))
    return term


_TOKEN_WORDS = {"NAME": "a name", "LPAR": "'('", "RPAR": "')'", "COMMA": "','", "QMARK": "'?'",
                "__ANON_0": "a name", "$END": "the end"}


def _describe(expected) -> str:
    words = sorted({_TOKEN_WORDS.get(t, t) for t in (expected or ())})
    return " or ".join(words) if words else "a term"
