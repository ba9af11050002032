import pickle

import pytest
from hypothesis import given, settings, strategies as st

from minidiarc.agent.errors import FormulaSyntaxError
from minidiarc.agent.terms import (Compound, Const, Var, _fast_parse, _flat_parse, lark_parser, negate,
                                   parse_formula, parse_term, pred, substitute, unify)

names = st.from_regex(r"[A-Za-z0-9_]{1,6}(-[A-Za-z0-9_]{1,4})?", fullmatch=True)
terms = st.recursive(
    st.one_of(names.map(Const), names.map(Var)),
    lambda inner: st.builds(Compound, names, st.lists(inner, max_size=4).map(tuple)),
    max_leaves=25)


@given(terms)
@settings(max_examples=400)
def test_parse_print_round_trip(t):
    assert parse_term(str(t)) == t
    assert " " not in str(t)


@given(terms)
@settings(max_examples=200)
def test_fast_scanner_agrees_with_the_lark_grammar(t):
    text = str(t)
    spaced = text.replace(",", " , ").replace("(", "( ")
    for s in (text, spaced):
        assert _fast_parse(s) == lark_parser().parse(s)


flat_formulas = st.builds(Compound, names, st.lists(st.one_of(names.map(Const), names.map(Var)), max_size=4).map(tuple))


@given(flat_formulas)
@settings(max_examples=200)
def test_a_flat_formula_parsed_keeps_its_text_and_equals_the_one_built(t):
    text = str(t)
    fast, slow = _flat_parse(text), lark_parser().parse(text)
    assert fast == slow == t and hash(fast) == hash(slow) == hash(t)
    assert str(fast) == text and fast.args == slow.args


@given(terms, terms)
@settings(max_examples=200)
def test_terms_are_equal_exactly_when_their_texts_are(a, b):
    rebuilt = pickle.loads(pickle.dumps(a))
    assert rebuilt == a and hash(rebuilt) == hash(a) and rebuilt is not a
    assert (a == b) == (str(a) == str(b)) == (repr(a) == repr(b))


@given(st.text(alphabet="ab?(), -", max_size=12))
@settings(max_examples=400)
def test_fast_scanners_never_accept_what_lark_rejects(text):
    try:
        slow = lark_parser().parse(text)
    except Exception:
        slow = None
    for fast in (_fast_parse(text), _flat_parse(text)):
        assert fast is None or (fast == slow and str(fast) == str(slow))


@pytest.mark.parametrize("text, column, found", [
    ("holding(", 9, "the end"),
    ("holding(a,,b)", 11, "','"),
    ("(x)", 1, "'('"),
    ("foo)", 4, "')'"),
    ("on(a b)", 6, "'b'"),
])
def test_syntax_errors_say_where_and_what(text, column, found):
    with pytest.raises(FormulaSyntaxError) as e:
        parse_term(text)
    assert e.value.column == column
    assert e.value.found == found
    assert text in str(e.value) and "^" in str(e.value)


def test_formula_must_be_a_predicate():
    with pytest.raises(FormulaSyntaxError, match="a predicate"):
        parse_formula("?x")
    assert parse_formula("not(holding(?a,?o))").functor == "not"


def test_terms_are_immutable_and_hash_by_value():
    t = pred("holding", "?a", "knife")
    with pytest.raises(AttributeError):
        t.functor = "x"
    assert {t: 1}[parse_term("holding(?a,knife)")] == 1
    assert Const("a") != Var("a")


def test_invalid_names_are_refused():
    for bad in ("", "a b", "-a", "a-", "?x"):
        with pytest.raises(ValueError):
            Const(bad)


def test_substitute_unify_and_negate():
    t = parse_term("moveObj(?a,?o,toward(?b))")
    g = substitute(t, {Var("a"): Const("self"), Var("o"): Const("knife"), Var("b"): Const("brad")})
    assert str(g) == "moveObj(self,knife,toward(brad))"
    theta = unify(parse_term("holding(?x,?y)"), parse_term("holding(self,knife)"))
    assert theta == {Var("x"): Const("self"), Var("y"): Const("knife")}
    assert unify(parse_term("holding(?x,?x)"), parse_term("holding(self,knife)")) is None
    assert unify(parse_term("f(?x)"), parse_term("f(g(a))")) == {Var("x"): parse_term("g(a)")}
    f = parse_formula("holding(self,knife)")
    assert negate(negate(f)) == f and str(negate(f)) == "not(holding(self,knife))"
