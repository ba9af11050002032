import copy

import pytest
from hypothesis import assume, given, settings, strategies as st

from minidiarc.agent import codec
from minidiarc.agent.decision import Decision, decide
from minidiarc.agent.errors import (ArgumentTypeError, MalformedModificationError, NoMatchError, ScriptError,
                                    UnknownActionError)
from minidiarc.agent.modification import parse_modification
from minidiarc.agent.operators import (apply_modification, delete_condition, delete_step, insert_condition,
                                       insert_step, replace_condition, replace_step)
from minidiarc.agent.script import ActionScript, CondSet, Param
from minidiarc.agent.store import MemoryCatalog, ScriptStore, shipped_db_path
from minidiarc.agent.terms import parse_formula as F

from zoo import PAPER_MODS


@pytest.fixture(scope="module")
def shipped():
    with ScriptStore.open(shipped_db_path(), writable=False) as s:
        yield MemoryCatalog(s.types, [s.lookup(n) for n in s.names()])


def steps(script):
    return [str(s) for s in script.steps]


# --- the paper's four cases -------------------------------------------------------------------------

def test_case1_replace_generalises_to_toward_the_receiver(shipped):
    r = apply_modification(parse_modification(PAPER_MODS["pass"]), shipped)
    assert steps(r.script) == ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)",
                               "moveObj(?act1,?obj,toward(?act2))", "releaseObj(?act1,?obj)"]
    (c,) = r.changes
    assert (c.op, c.part, c.index, str(c.old)) == ("replace", "steps", 3, "moveObj(?act1,?obj,forward)")
    assert decide(r.original, r.script) is Decision.OVERWRITE


def test_case2_insert_after_stand_up(shipped):
    r = apply_modification(parse_modification(PAPER_MODS["squat"]), shipped)
    assert steps(r.script) == ["raise(?act,arms)", "crouch(?act)", "standUp(?act)", "lower(?act,arms)"]
    assert decide(r.original, r.script) is Decision.OVERWRITE


def test_case3_like_makes_a_new_script_and_leaves_the_base(shipped):
    before = shipped.lookup("pass")
    r = apply_modification(parse_modification(PAPER_MODS["show"]), shipped)
    assert r.script.name == "show" and r.created and r.based_on == before
    assert [p.name for p in r.script.params] == ["act1", "act2", "obj"]
    assert steps(r.script) == ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)",
                               "moveObj(?act1,?obj,forward)"]
    assert shipped.lookup("pass") is before
    assert decide(r.original, r.script) is Decision.CREATE


def test_case4_effect_added_retains_the_original(shipped):
    r = apply_modification(parse_modification(PAPER_MODS["pickUp"]), shipped)
    assert [str(f) for f in r.script.post] == ["holding(?act1,?obj)"]
    assert decide(r.original, r.script) is Decision.RETAIN


# --- matching rules -----------------------------------------------------------------------------------

def cat(types, *texts):
    return MemoryCatalog(types, [codec.loads(t) for t in texts])


PRIMS = [codec.dumps(s) for s in [ActionScript("grab", (Param("a", "agent"), Param("o", "object")), primitive=True),
                                  ActionScript("moveObj", (Param("a", "agent"), Param("o", "object"),
                                                           Param("d", "direction")), primitive=True)]]
TWICE = """name: wave
params: [{act: agent}, {obj: object}]
steps:
  - moveObj(?act,?obj,up)
  - moveObj(?act,?obj,down)
  - grab(?act,?obj)
  - moveObj(?act,?obj,up)
  - moveObj(?act,?obj,down)
"""


@pytest.fixture
def wave(shipped):
    return cat(shipped.types, *PRIMS, TWICE)


def mod(wave, text):
    return apply_modification(parse_modification(text), wave)


def test_remove_first_match_without_anchor(wave):
    r = mod(wave, "modifyAction(wave(self,ball),remove(moveObj(self,ball,up)),step())")
    assert r.changes[0].index == 0


def test_remove_before_and_after_take_the_nearest(wave):
    before = mod(wave, "modifyAction(wave(self,ball),remove(moveObj(self,ball,up)),step(before(grab(self,ball))))")
    assert before.changes[0].index == 0
    after = mod(wave, "modifyAction(wave(self,ball),remove(moveObj(self,ball,down)),step(after(grab(self,ball))))")
    assert after.changes[0].index == 4
    near = mod(wave, "modifyAction(wave(self,ball),replace(moveObj(self,ball,left),moveObj(self,ball,down)),"
                     "step(before(grab(self,ball))))")
    assert steps(near.script)[1] == "moveObj(?act,?obj,left)"


def test_insert_before_and_after_the_first_anchor(wave):
    r = mod(wave, "modifyAction(wave(self,ball),insert(moveObj(self,ball,left)),step(before(moveObj(self,ball,down))))")
    assert steps(r.script)[1] == "moveObj(?act,?obj,left)" and len(r.script.steps) == 6
    r = mod(wave, "modifyAction(wave(self,ball),insert(moveObj(self,ball,left)),step(after(moveObj(self,ball,down))))")
    assert steps(r.script)[2] == "moveObj(?act,?obj,left)"
    r = mod(wave, "modifyAction(wave(self,ball),insert(moveObj(self,ball,left)),step())")
    assert steps(r.script)[-1] == "moveObj(?act,?obj,left)"


def test_lifting_keeps_a_constant_bound_to_two_parameters(shipped):
    c = cat(shipped.types, *PRIMS, "name: two\nparams: [{a: agent}, {b: agent}, {o: object}]\nsteps:\n  - grab(?a,?o)\n")
    r = apply_modification(parse_modification("modifyAction(two(self,self,cup),insert(grab(self,cup)),step())"), c)
    assert steps(r.script)[-1] == "grab(self,?o)"
    r = apply_modification(parse_modification("modifyAction(two(self,brad,cup),insert(grab(brad,mug)),step())"), c)
    assert steps(r.script)[-1] == "grab(?b,mug)"


def test_recursive_match_goes_into_sub_scripts_depth_first(shipped):
    c = cat(shipped.types, *PRIMS,
            "name: inner\nparams: [{x: agent}, {y: object}]\nsteps:\n  - grab(?x,?y)\n  - moveObj(?x,?y,up)\n",
            "name: outer\nparams: [{a: agent}, {o: object}]\nsteps:\n  - moveObj(?a,?o,down)\n  - inner(?a,?o)\n")
    r = apply_modification(parse_modification(
        "modifyAction(outer(self,cup),replace(moveObj(self,cup,left),moveObj(self,cup,up)),step())"), c)
    assert r.script.name == "inner" and r.path == ("outer", "inner")
    assert steps(r.script) == ["grab(?x,?y)", "moveObj(?x,?y,left)"]
    # own steps first: 'down' is outer's own step, so inner is not touched
    r = apply_modification(parse_modification(
        "modifyAction(outer(self,cup),remove(moveObj(self,cup,down)),step())"), c)
    assert r.script.name == "outer"
    with pytest.raises(NoMatchError):
        apply_modification(parse_modification(
            "modifyAction(outer(self,cup),replace(moveObj(self,cup,left),moveObj(self,cup,up)),step())"), c,
            recursive=False)


def test_conditions_are_sets(shipped):
    r = apply_modification(parse_modification(
        "modifyAction(handOver(self,brad,knife),insert(holding(self,knife)),pre-condition())"), shipped)
    assert not r.changed and r.changes == ()
    assert decide(r.original, r.script) is Decision.UNCHANGED
    r = apply_modification(parse_modification(
        "modifyAction(handOver(self,brad,knife),replace(see(self,knife),holding(self,knife)),operating-condition())"),
        shipped)
    assert [str(f) for f in r.script.operating] == ["see(?a1,?o1)"]
    assert decide(r.original, r.script) is Decision.OVERWRITE   # operating conditions are not the interface
    r = apply_modification(parse_modification(
        "modifyAction(handOver(self,brad,knife),remove(holding(brad,knife)),post-condition(success))"), shipped)
    assert [str(f) for f in r.script.post] == ["not(holding(?a1,?o1))"]
    assert decide(r.original, r.script) is Decision.RETAIN
    r = apply_modification(parse_modification(
        "modifyAction(handOver(self,brad,knife),insert(holding(self,knife)),post-condition(failure))"), shipped)
    assert decide(r.original, r.script) is Decision.RETAIN


@pytest.mark.parametrize("text, error, message", [
    ("modifyAction(pass(self,brad,knife),remove(moveObj(self,knife,left)),step())", NoMatchError,
     "no step of pass matches moveObj\\(self,knife,left\\); it has: findObj\\(self,knife\\)"),
    ("modifyAction(pass(self,brad,knife),insert(releaseObj(self,knife)),step(after(locate(self,brad))))",
     NoMatchError, "matches locate\\(self,brad\\)"),
    ("modifyAction(pass(self,brad,knife),remove(holding(self,knife)),pre-condition())", NoMatchError,
     "no pre-condition of pass"),
    ("modifyAction(pass(self,brad,knife),insert(moveObj(self,brad,up)),step())", ArgumentTypeError,
     "must be of type object, but it is of type agent"),
    ("modifyAction(fly(self),insert(moveObj(self,knife,up)),step())", UnknownActionError, "unknown action 'fly'"),
    ("modifyAction(moveObj(self,knife,up),insert(moveObj(self,knife,up)),step())", ScriptError, "primitive"),
    ("modifyAction(pass(self,brad,knife),insert(pass(self,brad,knife)),step())", ScriptError, "call itself"),
    ("modifyAction(pass(self,brad,knife),insert(moveObj(self,knife,up)),middle())", MalformedModificationError,
     "expected a location"),
    ("modifyAction(pass(self,brad,knife),shuffle(x),step())", MalformedModificationError, "expected insert"),
    ("modifyAction(pass(self,brad,knife),pass(self,brad,knife),remove(releaseObj(self,knife)),step())",
     MalformedModificationError, "like itself"),
])
def test_failures_are_precise_and_change_nothing(shipped, text, error, message):
    snapshot = {n: shipped.lookup(n) for n in shipped.names()}
    with pytest.raises(error, match=message):
        apply_modification(parse_modification(text), shipped)
    assert {n: shipped.lookup(n) for n in shipped.names()} == snapshot


# --- properties: the paper's corollary, identity, no mutation -------------------------------------------

ATOMS = ["grab(?a,?o)", "moveObj(?a,?o,up)", "moveObj(?a,?o,down)", "moveObj(?a,cup,left)", "grab(?a,cup)"]
CONDS = ["holding(?a,?o)", "on(?o,table)", "see(?a,cup)", "not(holding(?a,cup))", "touching(?a,?o)"]
step_lists = st.lists(st.sampled_from(ATOMS), min_size=1, max_size=7)
cond_lists = st.lists(st.sampled_from(CONDS), max_size=4)


def make(steps_, conds=()):
    return ActionScript("s", (Param("a", "agent"), Param("o", "object")),
                        pre=CondSet(map(F, conds)), steps=tuple(map(F, steps_)))


@given(step_lists, st.data(), st.sampled_from(ATOMS))
def test_corollary_for_steps(ss, data, gamma):
    k = data.draw(st.integers(0, len(ss) - 1))
    s, g = make(ss), F(gamma)
    # O_rep(α,γ,β,k) = O_del(O_ins(α,γ,k,↑),β,k,↓): insert γ before α_k, then delete α_k, now after γ
    assert replace_step(s, g, k) == delete_step(insert_step(s, g, k, "before"), k + 1)


@given(cond_lists, st.sampled_from(CONDS), st.data())
def test_corollary_for_conditions(cs, gamma, data):
    s = make(["grab(?a,?o)"], cs)
    assume(cs)
    beta = F(data.draw(st.sampled_from(cs)))
    g = F(gamma)
    assume(g != beta)
    assert replace_condition(s, g, beta, "pre") == delete_condition(insert_condition(s, g, "pre"), beta, "pre")


@given(step_lists, st.data(), st.sampled_from(ATOMS), st.sampled_from(["before", "after"]))
def test_insert_then_delete_is_identity_for_steps(ss, data, gamma, side):
    k = data.draw(st.integers(0, len(ss) - 1))
    s = make(ss)
    at = k if side == "before" else k + 1
    assert delete_step(insert_step(s, F(gamma), k, side), at) == s


@given(cond_lists, st.sampled_from(CONDS))
def test_insert_then_delete_is_identity_for_new_conditions(cs, gamma):
    s = make(["grab(?a,?o)"], cs)
    assume(F(gamma) not in s.pre)
    assert delete_condition(insert_condition(s, F(gamma), "pre"), F(gamma), "pre") == s


MOD_TEMPLATES = [
    "modifyAction(s(self,mug),insert({x}),step())",
    "modifyAction(s(self,mug),insert({x}),step(before({y})))",
    "modifyAction(s(self,mug),insert({x}),step(after({y})))",
    "modifyAction(s(self,mug),remove({y}),step())",
    "modifyAction(s(self,mug),replace({x},{y}),step(after({y})))",
    "modifyAction(s(self,mug),insert({c}),pre-condition())",
    "modifyAction(s(self,mug),remove({c}),pre-condition())",
]
GROUND = {"?a": "self", "?o": "mug"}


def ground(text):
    for k, v in GROUND.items():
        text = text.replace(k, v)
    return text


@given(step_lists, cond_lists, st.sampled_from(MOD_TEMPLATES), st.sampled_from(ATOMS), st.sampled_from(ATOMS),
       st.sampled_from(CONDS))
@settings(max_examples=300)
def test_operators_never_mutate_and_failures_leave_input_equal(shipped, ss, cs, template, x, y, c):
    s = make(ss, cs)
    prims = [codec.loads(p) for p in PRIMS]
    catalog = MemoryCatalog(shipped.types, prims + [s])
    frozen_copy = copy.deepcopy(s)
    text = template.format(x=ground(x), y=ground(y), c=ground(c))
    try:
        r = apply_modification(parse_modification(text), catalog)
    except (NoMatchError, ArgumentTypeError, ScriptError):
        r = None
    assert s == frozen_copy and catalog.lookup("s") is s
    if r is not None and r.changed:
        assert r.script != s and r.changes
