"""The reference operators reproduce the paper's examples and those of docs/scripts.md "The operators"."""

import copy

import pytest

from minidiarc.agent.evaluation import reference
from minidiarc.agent.evaluation.reference import BadModification, NoMatch, apply


def script(name, params, steps=(), **conditions):
    d = {
        "name": name,
        "params": [{p: t} for p, t in params],
        "pre": [],
        "operating": [],
        "post": [],
        "failure": [],
        "steps": list(steps),
    }
    d.update({k: list(v) for k, v in conditions.items()})
    return d


PASS = script(
    "pass",
    [("act1", "agent"), ("act2", "agent"), ("obj", "object")],
    [
        "findObj(?act1,?obj)",
        "graspObj(?act1,?obj)",
        "moveObj(?act1,?obj,up)",
        "moveObj(?act1,?obj,forward)",
        "releaseObj(?act1,?obj)",
    ],
)

SQUAT = script("squat", [("act", "agent")], ["raise(?act,arms)", "crouch(?act)", "standUp(?act)"])

PICKUP = script(
    "pickUp",
    [("act1", "agent"), ("obj", "object")],
    ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)"],
)

# a script whose steps repeat, to tell first / nearest matches apart
ABC = script("abc", [("a", "agent")], ["x(?a)", "y(?a)", "x(?a)", "z(?a)", "x(?a)", "y(?a)", "x(?a)"])


# --- terms ----------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text",
    ["knife", "?obj", "toward(?act2)", "moveObj(?act1,?obj,toward(?act2))", "step()", "not(holding(a,b))"],
)
def test_terms_read_and_print_back(text):
    assert reference.format_term(reference.parse_term(text)) == text


def test_term_reader_structure_and_spaces():
    assert reference.parse_term("moveObj(self, knife, toward(brad))") == (
        "moveObj",
        ("self", "knife", ("toward", ("brad",))),
    )
    assert reference.parse_term("step()") == ("step", ())


@pytest.mark.parametrize("bad", ["f(a", "f(a,)", "f(a))", "(a)", ""])
def test_term_reader_rejects_malformed(bad):
    with pytest.raises(BadModification):
        reference.parse_term(bad)


# --- the paper's cases ----------------------------------------------------------------------


def test_pass_replace_with_constants_stores_lifted_generalisation():
    mod = (
        "modifyAction(pass(self,brad,knife),"
        "replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    )
    out = apply(PASS, mod)
    assert out["steps"] == [
        "findObj(?act1,?obj)",
        "graspObj(?act1,?obj)",
        "moveObj(?act1,?obj,up)",
        "moveObj(?act1,?obj,toward(?act2))",
        "releaseObj(?act1,?obj)",
    ]
    assert out["params"] == PASS["params"] and out["name"] == "pass"


def test_squat_insert_lower_after_stand_up():
    out = apply(SQUAT, "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))")
    assert out["steps"] == ["raise(?act,arms)", "crouch(?act)", "standUp(?act)", "lower(?act,arms)"]


def test_insert_before_goes_right_before_the_anchor():
    out = apply(SQUAT, "modifyAction(squat(?act),insert(stretch(?act)),step(before(crouch(?act))))")
    assert out["steps"] == ["raise(?act,arms)", "stretch(?act)", "crouch(?act)", "standUp(?act)"]


def test_insert_step_appends():
    out = apply(SQUAT, "modifyAction(squat(?act),insert(rest(?act)),step())")
    assert out["steps"] == SQUAT["steps"] + ["rest(?act)"]


def test_pickup_post_condition_insert_is_lifted():
    out = apply(PICKUP, "modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))")
    assert out["post"] == ["holding(?act1,?obj)"]
    assert out["pre"] == [] and out["failure"] == [] and out["steps"] == PICKUP["steps"]


@pytest.mark.parametrize(
    "location,key",
    [
        ("pre-condition()", "pre"),
        ("operating-condition()", "operating"),
        ("post-condition(success)", "post"),
        ("post-condition(failure)", "failure"),
    ],
)
def test_each_location_names_its_own_set(location, key):
    out = apply(PICKUP, f"modifyAction(pickUp(?act1,?obj),insert(see(?act1,?obj)),{location})")
    for other in ("pre", "operating", "post", "failure"):
        assert out[other] == (["see(?act1,?obj)"] if other == key else [])


def test_show_is_pass_without_release_via_remove():
    out = apply(PASS, "modifyAction(pass(self,brad,knife),remove(releaseObj(self,knife)),step())")
    assert out["steps"] == PASS["steps"][:-1]


# --- first and nearest matches --------------------------------------------------------------


def test_remove_step_removes_the_first_match():
    out = apply(ABC, "modifyAction(abc(?a),remove(x(?a)),step())")
    assert out["steps"] == ["y(?a)", "x(?a)", "z(?a)", "x(?a)", "y(?a)", "x(?a)"]


def test_remove_before_picks_the_nearest_before_the_first_anchor():
    # anchor: the first z (index 3); nearest x before it: index 2 (not 0)
    out = apply(ABC, "modifyAction(abc(?a),remove(x(?a)),step(before(z(?a))))")
    assert out["steps"] == ["x(?a)", "y(?a)", "z(?a)", "x(?a)", "y(?a)", "x(?a)"]


def test_remove_after_picks_the_nearest_after_the_first_anchor():
    # anchor: the first y (index 1); nearest x after it: index 2 (not 4 or 6)
    out = apply(ABC, "modifyAction(abc(?a),remove(x(?a)),step(after(y(?a))))")
    assert out["steps"] == ["x(?a)", "y(?a)", "z(?a)", "x(?a)", "y(?a)", "x(?a)"]


def test_remove_before_scans_past_non_matching_steps():
    # anchor: first z (3); nearest y before it is index 1, skipping x at 2
    out = apply(ABC, "modifyAction(abc(?a),remove(y(?a)),step(before(z(?a))))")
    assert out["steps"] == ["x(?a)", "x(?a)", "z(?a)", "x(?a)", "y(?a)", "x(?a)"]


def test_replace_after_anchor_with_constant_target():
    out = apply(ABC, "modifyAction(abc(andy),replace(w(andy),x(andy)),step(after(z(andy))))")
    assert out["steps"] == ["x(?a)", "y(?a)", "x(?a)", "z(?a)", "w(?a)", "y(?a)", "x(?a)"]


def test_replace_first_match_with_step():
    out = apply(ABC, "modifyAction(abc(?a),replace(w(?a),y(?a)),step())")
    assert out["steps"] == ["x(?a)", "w(?a)", "x(?a)", "z(?a)", "x(?a)", "y(?a)", "x(?a)"]


# --- NoMatch --------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "mod",
    [
        "modifyAction(abc(?a),remove(q(?a)),step())",  # X absent
        "modifyAction(abc(?a),remove(x(?a)),step(before(q(?a))))",  # anchor absent
        "modifyAction(abc(?a),insert(w(?a)),step(after(q(?a))))",  # anchor absent for insert
        "modifyAction(abc(?a),remove(z(?a)),step(after(z(?a))))",  # no z after the first z
        "modifyAction(abc(?a),remove(y(?a)),step(before(y(?a))))",  # no y before the first y
        "modifyAction(abc(?a),replace(w(?a),q(?a)),step())",  # OLD absent
        "modifyAction(abc(andy),remove(x(tyler)),step())",  # grounds differently
        "modifyAction(abc(?a),remove(holding(?a,ball)),pre-condition())",  # condition absent
        "modifyAction(abc(?a),replace(see(?a,ball),holding(?a,ball)),post-condition(failure))",
    ],
)
def test_no_match_raises(mod):
    before = copy.deepcopy(ABC)
    with pytest.raises(NoMatch):
        apply(ABC, mod)
    assert ABC == before


@pytest.mark.parametrize(
    "mod",
    [
        "modifyAction(other(?a),insert(x(?a)),step())",  # names another script
        "modifyAction(abc(?a,?b),insert(x(?a)),step())",  # wrong arity
        "modifyAction(abc(?a),append(x(?a)),step())",  # unknown operation
        "modifyAction(abc(?a),insert(x(?a)),somewhere())",  # unknown location
        "modifyAction(abc(?a),replace(x(?a)),step())",  # replace needs two
    ],
)
def test_bad_modifications_are_rejected(mod):
    with pytest.raises(BadModification):
        apply(ABC, mod)


# --- condition sets -------------------------------------------------------------------------


COND = script(
    "c",
    [("actor", "agent"), ("obj_0", "object")],
    ["graspObj(?actor,?obj_0)"],
    pre=["holding(?actor,mug)", "on(?obj_0,table)"],
    post=["see(?actor,?obj_0)"],
)


def test_insert_of_an_existing_condition_is_unchanged():
    out = apply(COND, "modifyAction(c(andy,ball),insert(on(ball,table)),pre-condition())")
    assert sorted(out["pre"]) == sorted(COND["pre"])
    assert len(out["pre"]) == 2


def test_remove_condition_by_grounded_match():
    out = apply(COND, "modifyAction(c(andy,ball),remove(holding(andy,mug)),pre-condition())")
    assert out["pre"] == ["on(?obj_0,table)"]


def test_replace_condition_swaps_old_for_lifted_new():
    out = apply(COND, "modifyAction(c(andy,ball),replace(touching(andy,cup),see(andy,ball)),post-condition(success))")
    assert set(out["post"]) == {"touching(?actor,cup)"}


def test_replace_condition_with_one_already_present_just_removes():
    out = apply(COND, "modifyAction(c(?actor,?obj_0),replace(on(?obj_0,table),holding(?actor,mug)),pre-condition())")
    assert out["pre"] == ["on(?obj_0,table)"]


# --- lifting --------------------------------------------------------------------------------


TWO = script("two", [("a1", "agent"), ("a2", "agent"), ("o", "object")], ["graspObj(?a1,?o)"])


def test_constant_bound_to_two_parameters_stays_constant():
    out = apply(TWO, "modifyAction(two(andy,andy,ball),insert(holding(andy,ball)),pre-condition())")
    assert out["pre"] == ["holding(andy,?o)"]


def test_constant_bound_to_no_parameter_stays_and_variables_stay():
    out = apply(TWO, "modifyAction(two(andy,tyler,ball),insert(placeOn(laura,ball,?o)),step())")
    assert out["steps"][-1] == "placeOn(laura,?o,?o)"


def test_own_variables_target_stores_as_written():
    out = apply(TWO, "modifyAction(two(?a1,?a2,?o),insert(placeOn(andy,?o,mug)),step(before(graspObj(?a1,?o))))")
    assert out["steps"] == ["placeOn(andy,?o,mug)", "graspObj(?a1,?o)"]


def test_lifting_reaches_nested_compounds_but_not_names():
    s = script("ball", [("x", "object")], ["graspObj(self,?x)"])
    out = apply(s, "modifyAction(ball(ball),insert(ball(self,ball,toward(ball))),step())")
    assert out["steps"][-1] == "ball(self,?x,toward(?x))"


def test_grounding_helpers():
    b = reference.binding_of(PASS, "pass(self,brad,knife)")
    assert b == {"?act1": "self", "?act2": "brad", "?obj": "knife"}
    assert reference.ground("moveObj(?act1,?obj,toward(?act2))", b) == "moveObj(self,knife,toward(brad))"
    assert reference.lift("moveObj(self,knife,toward(brad))", b) == "moveObj(?act1,?obj,toward(?act2))"


# --- purity ---------------------------------------------------------------------------------


def test_input_dict_is_not_mutated():
    for s, mod in [
        (PASS, "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"),
        (COND, "modifyAction(c(andy,ball),insert(see(andy,cup)),pre-condition())"),
        (COND, "modifyAction(c(andy,ball),remove(holding(andy,mug)),pre-condition())"),
    ]:
        before = copy.deepcopy(s)
        out = apply(s, mod)
        assert s == before
        assert out is not s and out != s
        out["steps"].append("extra()")
        out["pre"].append("extra()")
        assert s == before
