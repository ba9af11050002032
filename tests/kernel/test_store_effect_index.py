"""The effect index and its unifier, held to plain definitions: :func:`unify_ground` to the kernel's
``unify``, the shapes a ground goal looks up to "the flat post-conditions that unify with it", and the
index's candidates to a scan that parses and unifies every post-condition of every name."""

import random

from hypothesis import given, settings, strategies as st

from minidiarc.agent.store.effects import (EffectIndex, first_unifier, formula_key, ground_shapes, read_text,
                                           unify_ground)
from minidiarc.agent.terms import Compound, Const, Var, is_ground, parse_formula, unify

names = st.sampled_from(["a", "b", "c", "p", "not"])
consts = names.map(Const)
variables = st.sampled_from(["x", "y", "z"]).map(Var)
ground_terms = st.recursive(consts, lambda inner: st.builds(Compound, st.sampled_from(["p", "f", "not"]),
                                                            st.lists(inner, max_size=3).map(tuple)), max_leaves=6)
terms = st.recursive(st.one_of(consts, variables),
                     lambda inner: st.builds(Compound, st.sampled_from(["p", "f", "not"]),
                                             st.lists(inner, max_size=3).map(tuple)), max_leaves=6)


@given(terms, ground_terms)
@settings(max_examples=400)
def test_unify_ground_is_unify_for_a_goal_without_variables(pattern, ground):
    assert unify_ground(pattern, ground) == unify(pattern, ground)


@given(st.lists(terms.filter(lambda t: type(t) is Compound), max_size=4), terms.filter(lambda t: type(t) is Compound))
@settings(max_examples=200)
def test_first_unifier_is_the_first_post_that_unifies(posts, goal):
    want = next((th for f in posts if (th := unify(f, goal)) is not None), None)
    assert first_unifier(posts, goal) == want


flat_args = st.lists(st.sampled_from(["a", "b", "?x", "?y", "?z"]), max_size=4)


@given(flat_args, st.lists(st.sampled_from(["a", "b", "c"]), max_size=4))
@settings(max_examples=400)
def test_a_ground_goal_looks_up_exactly_the_shapes_of_the_flat_posts_that_unify_with_it(args, goal_args):
    post = parse_formula(f"p({','.join(args)})")
    goal = parse_formula(f"p({','.join(goal_args)})")
    (key, shape, ok) = read_text(str(post))
    assert ok and key == ("p", False)
    assert (shape in ground_shapes(tuple(goal_args))) == (unify(post, goal) is not None)


def test_shapes_say_where_a_variable_first_appears():
    assert read_text("holding(?a,knife)") == (("holding", False), (0, "knife"), True)
    assert read_text("not(touching(?x,b,?x))") == (("touching", True), (0, "b", 0), True)
    assert read_text("not(a)") == (("not", False), ("a",), True)
    assert read_text("p( a,?x )") == (("p", False), None, True)          # valid, not flat: parsed for its key
    assert read_text("p(a,") == (("p", False), None, False)
    assert sorted(ground_shapes(("a", "a")), key=str) == sorted([("a", "a"), ("a", 1), (0, "a"), (0, 1), (0, 0)], key=str)


TEXTS = ["p(a,b)", "p(?x,b)", "p(?x,?x)", "p(?x,?y)", "p(a)", "p()", "q(a,?x)", "not(p(a,?x))", "not(p(?x,?y))",
         "not(?x)", "not(a)", "p(f(a),?x)", "p( a,b )", "p(a,", "not(q(?x))", "q(?x,?y,?x)"]
GOALS = ["p(a,b)", "p(a,a)", "p(b,a)", "p(a)", "p()", "q(a,c)", "not(p(a,b))", "not(p(b,b))", "not(a)", "not(q(a))",
         "p(f(a),b)", "p(?x,b)", "p(?x,?x)", "not(?y)", "q(a,b,a)", "q(?y,b,?z)", "not(p(?x,a))"]


def reference(posts_by_name: dict, order: list, goal: Compound) -> list[str]:
    """Every name with a well-formed post-condition of the goal's key that unifies with it, newest first."""
    out = []
    for name in reversed(order):
        posts = []
        for t in posts_by_name[name]:
            try:
                posts.append(parse_formula(t))
            except Exception:
                pass
        if any(formula_key(f) == formula_key(goal) for f in posts) and first_unifier(posts, goal) is not None:
            out.append(name)
    return out


def test_candidates_hold_every_answer_in_order_and_sure_ones_are_answers():
    rng = random.Random(7)
    for _ in range(300):
        index, posts_by_name, order = EffectIndex(), {}, []
        for stamp in range(1, rng.randint(2, 14)):
            name = f"s{rng.randint(0, 6)}"
            if name in posts_by_name:
                index.remove(name, posts_by_name[name])
                order.remove(name)
            posts_by_name[name] = rng.sample(TEXTS, rng.randint(0, 3))
            index.add(name, posts_by_name[name], stamp)
            order.append(name)
        for text in GOALS:
            goal = parse_formula(text)
            found, seen = [], set()
            for name, sure in index.candidates(goal):
                posts = [f for f in map(_parsed, posts_by_name[name]) if f is not None]
                if sure:
                    assert is_ground(goal) and first_unifier(posts, goal) is not None, (text, posts_by_name[name])
                if name not in seen:
                    seen.add(name)
                    found.append(name)
            want = reference(posts_by_name, order, goal)
            assert [n for n in found if n in want] == want, (text, posts_by_name)


def test_a_name_taken_out_leaves_nothing_behind():
    index = EffectIndex()
    index.add("s", ["p(a,?x)", "not(?x)", "not(p(a))", "p(f(a))", "p(a,"], 1)
    index.remove("s", ["p(a,?x)", "not(?x)", "not(p(a))", "p(f(a))", "p(a,"])
    assert index._flat == {} and index._other == {}


def _parsed(text):
    try:
        return parse_formula(text)
    except Exception:
        return None
