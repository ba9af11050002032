"""Generation: the paper's descriptions and explanations, confirmations from the kernel's Change records,
and what is said about a step or condition can be understood back."""

import pytest

from minidiarc.agent.decision import Decision, decide
from minidiarc.agent.modification import parse_modification
from minidiarc.agent.operators import apply_modification
from minidiarc.agent.codec import load
from minidiarc.agent.store import MemoryCatalog, shipped_db_path
from minidiarc.agent.terms import parse_term, substitute
from minidiarc.agent.types import load_types, shipped_types_path
from minidiarc.components.nl import (DialogueContext, Understander, acknowledge, answer_query, changed, confirm,
                                     describe, explain, list_actions)
from minidiarc.components.nl.lexicon import name_words, phrasing_entry, shipped_lexicon
from minidiarc.components.nl.voice import person_voice

P = parse_term

LEX = shipped_lexicon().extended(actions={"show": phrasing_entry(
    "show", [("act1", "agent"), ("act2", "agent"), ("obj", "object")], ["show {act2} {obj}", "show {obj} to {act2}"])})
"""The shipped lexicon and a skill that carries its own words (show is not in lexicon.yaml)."""


def test_the_paper_descriptions(shipped_scripts):
    assert describe(shipped_scripts["squat"], P("squat(self)"), "brad") == \
        "To do a squat I raise my arms, I crouch down, and I stand up."
    pas = shipped_scripts["pass"]
    show = pas.renamed("show").with_steps(pas.steps[:3] + (P("moveObj(?act1,?obj,toward(?act2))"),))
    assert describe(show, P("show(self,brad,knife)"), "brad", LEX) == \
        "To show you the knife, I find it, I grab it, I move it up, and I move it toward you."


def test_descriptions_follow_the_speaker_and_say_conditions(shipped_scripts):
    assert describe(shipped_scripts["pass"], P("pass(self,andy,cup)"), "andy").startswith(
        "To pass you the cup, I find it, I grab it, I move it up, I move it forward, and I release it.")
    text = describe(shipped_scripts["handOver"], P("handOver(self,brad,knife)"), "brad")
    assert text.startswith("To hand you the knife, I locate you, I move it toward you, you grab it, and I release it.")
    assert "Before I start, I must be holding the knife." in text
    assert "Afterwards, I am not holding the knife and you are holding it." in text
    assert describe(shipped_scripts["crouch"], P("crouch(self)"), "brad") == \
        "I crouch down directly; it is one of my basic actions."


def test_a_description_asked_of_an_open_goal_says_someone_and_something(shipped_scripts):
    """"Tell me how to pass the knife": who to is left open; "describe passing": what too. The open ones are
    said as a person would, never by their variable's name."""
    assert describe(shipped_scripts["pass"], P("pass(self,?recipient,knife)"), "brad") == \
        "To pass someone the knife, I find it, I grab it, I move it up, I move it forward, and I release it."
    assert describe(shipped_scripts["pass"], None, "brad").startswith("To pass someone something, I find it, ")
    text = describe(shipped_scripts["handOver"], P("handOver(?who,?to,knife)"), "brad")
    assert text.startswith("To hand someone the knife, I locate that person, I move it toward that person, "
                           "that person grabs it, and I release it.")
    assert text.endswith("Afterwards, I am not holding the knife and that person is holding it.")
    assert describe(shipped_scripts["placeOn"], None, "brad") == \
        "I place something on something else directly; it is one of my basic actions."


def test_no_description_says_a_variable(shipped_scripts):
    kinova = {p.stem: load(p) for p in (shipped_db_path() / "kinova").glob("*.yaml") if p.stem != "types"}
    for script in [*shipped_scripts.values(), *kinova.values()]:
        text = describe(script, None, "brad")
        named = [f"the {' '.join(name_words(p.name))} " for p in script.params]
        assert "?" not in text and not any(n in text + " " for n in named), (script.name, text)


@pytest.mark.parametrize("justification,text", [
    ("cannot(handOver(self,brad,knife),because(not(holding(self,knife))))",
     "Sorry, I cannot hand you the knife because I am not holding the knife."),
    ("cannot(show(self,brad,knife),because(not(knowHow(self,show))))",
     "Sorry, I do not know how to show you the knife."),
    ("cannot(show(self,brad,knife),because(failed(findObj(self,knife))))",
     "Sorry, I cannot show you the knife because I cannot find it."),
    ("cannot(show(self,brad,knife),because(failed(findObj(self,knife),not(see(self,knife)))))",
     "Sorry, I cannot show you the knife because I cannot find it: I cannot see it."),
    ("cannot(squat(self),because(failed(crouch(self),not(capable(self,crouch)))))",
     "Sorry, I cannot do a squat because I cannot crouch down: I am not able to crouch."),
    ("cannot(squat(self),because(not(capable(self,crouch))))", "Sorry, I cannot do a squat because I am not able to crouch."),
    ("cannot(handOver(self,brad,knife),because(violated(holding(self,knife))))",
     "Sorry, I cannot hand you the knife because I am no longer holding the knife."),
    ("cannot(pass(self,brad,knife),because(notResponding(body)))",
     "Sorry, I cannot pass you the knife because my body is not responding."),
    ("cannot(pass(self,brad,knife),because(weird(thing,3)))",
     "Sorry, I cannot pass you the knife because something went wrong."),
    ("cannot(pickUp(self,cup),because(on(cup,table)))", "Sorry, I cannot pick up the cup because the cup is on the table."),
    ("nonsense", "Sorry, I cannot do that."),
    ("cannot(x)", "Sorry, I cannot do that because something went wrong."),
])
def test_explanations(justification, text):
    assert explain(P(justification), "brad", LEX) == text


@pytest.fixture(scope="module")
def catalog():
    from pathlib import Path
    from minidiarc.agent.codec import load
    db = Path(__file__).resolve().parents[2] / "scripts_db"
    return MemoryCatalog(load_types(shipped_types_path()), [load(p) for p in db.glob("*.yaml") if p.stem != "types"])


@pytest.mark.parametrize("mod,text", [
    ("modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())",
     "Ok. When I pass you the knife I will now move it toward you instead of forward."),
    ("modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))",
     "Ok. When I do a squat I will now also lower my arms after I stand up."),
    ("modifyAction(show(self,brad,knife),pass(self,brad,knife),remove(releaseObj(self,knife)),step())",
     "Ok. Now I know how to show you the knife: like passing it to you, but without releasing it."),
    ("modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))",
     "Ok. Now I know that after I pick up the knife, I am holding it. I kept the old version too."),
    ("modifyAction(handOver(self,brad,knife),remove(holding(self,knife)),pre-condition())",
     "Ok. Before I hand you the knife, I no longer need to be holding it. I kept the old version too."),
    ("modifyAction(handOver(self,brad,knife),replace(see(self,knife),holding(self,knife)),operating-condition())",
     "Ok. Now I know that while I hand you the knife, I must see it instead of holding it."),
    ("modifyAction(pass(self,brad,knife),insert(locate(self,brad)),step(before(findObj(self,knife))))",
     "Ok. When I pass you the knife I will now also locate you before I find it."),
    ("modifyAction(pass(self,brad,knife),remove(moveObj(self,knife,up)),step())",
     "Ok. When I pass you the knife I will no longer move it up."),
    ("modifyAction(pass(self,brad,knife),replace(pickUp(self,knife),graspObj(self,knife)),step())",
     "Ok. When I pass you the knife I will now pick it up instead of grabbing it."),
    ("modifyAction(pickUp(self,knife),insert(not(on(knife,table))),post-condition(failure))",
     "Ok. Now I know that if I fail to pick up the knife, it is not on the table. I kept the old version too."),
    ("modifyAction(handOver(self,brad,knife),insert(holding(self,knife)),pre-condition())", "I already know that."),
    ("modifyAction(pass(self,brad,knife),insert(releaseObj(self,knife)),step(after(releaseObj(self,knife))))",
     "Ok. When I pass you the knife I will now also release it after I release it."),
])
def test_confirmations(catalog, mod, text):
    result = apply_modification(parse_modification(mod), catalog)
    assert confirm(result, decide(result.original, result.script), "brad", LEX) == text


def test_a_no_op_step_change_says_so(catalog):
    mod = parse_modification("modifyAction(squat(self),replace(crouch(self),crouch(self)),step())")
    result = apply_modification(mod, catalog)
    assert not result.changes
    assert confirm(result, Decision.UNCHANGED, "brad") == "I already do that."
    assert changed(result, Decision.UNCHANGED, "brad") == "I changed nothing: I already did that."


def test_what_is_said_about_a_step_is_understood_back(shipped_scripts):
    """Every step of every shipped script, said as an order and as a clause, parses back to the step."""
    u = Understander()
    n = 0
    for script in shipped_scripts.values():
        if script.primitive:
            continue
        binding = {p.var: P({"agent": ["self", "brad"][i > 0], "object": "knife"}[p.type])
                   for i, p in enumerate(script.params)}
        for step in script.steps:
            s = substitute(step, binding)
            v = person_voice("brad")
            assert u.understand(v.order(s), "brad", DialogueContext()) == s, v.order(s)
            v = person_voice("brad")
            said = f"when {v.clause(s)}, locate me at the end"
            assert str(u.understand(said, "brad", DialogueContext())).startswith(f"modifyAction({s},"), said
            n += 1
    assert n >= 10


def test_short_replies():
    assert acknowledge(P("pass(self,brad,knife)")) == "Ok."
    assert list_actions(["pass", "pickUp", "squat", "action_0"]) == "I know how to pass, pick up, squat, and action 0."
    assert list_actions([]) == "I do not know how to do anything yet."
    q = P("queryState(self,holding(self,?x))")
    assert answer_query(q, [P("holding(self,knife)")], "brad") == "I am holding the knife."
    assert answer_query(q, [], "brad") == "I am not holding anything."
    assert answer_query(P("queryState(self,on(cup,table))"), [P("on(cup,table)")], "brad") == "Yes, the cup is on the table."
    assert answer_query(P("queryState(self,holding(self,knife))"), [], "brad") == "No, I am not holding the knife."
    # asked who or what is: nothing, nobody (not "anything is not on the table")
    assert answer_query(P("queryState(self,on(?x,table))"), [], "brad") == "Nothing is on the table."
    assert answer_query(P("queryState(self,holding(?x,knife))"), [], "brad") == "Nobody is holding the knife."
    assert answer_query(P("queryState(self,on(?x,table))"), [P("on(cup,table)")], "brad") == "The cup is on the table."


def test_a_grasp_that_closed_on_nothing_is_said_as_a_grip_not_taken():
    why = parse_term("cannot(pickUp(self,trash_bin),because(failed(graspObj(self,trash_bin),"
                     "not(holding(self,trash_bin)))))")
    assert explain(why, "brad") == "Sorry, I cannot pick up the trash bin because I could not get a grip on it."
    other = parse_term("cannot(pickUp(self,knife),because(failed(graspObj(self,knife),not(see(self,knife)))))")
    assert explain(other, "brad") == "Sorry, I cannot pick up the knife because I cannot grab it: I cannot see it."
