"""The change said back: one sentence for every operator × location (and the "like" form), and "what did
you change?" repeating it, through the language component on the bus."""

from __future__ import annotations

from pathlib import Path

import pytest

from minidiarc.agent import codec
from minidiarc.agent.decision import decide
from minidiarc.agent.modification import parse_modification
from minidiarc.agent.operators import apply_modification
from minidiarc.agent.store import MemoryCatalog
from minidiarc.agent.types import load_types, shipped_types_path
from minidiarc.components.nl.generation import changed, confirm
from minidiarc.components.nl.lexicon import phrasing_entry, shipped_lexicon

from helpers import hear, robot

T = "pass(self,brad,knife)"
H = "handOver(self,brad,knife)"

CASES = [  # (operator × location, predicate, sentence)
    ("insert step()", f"modifyAction({T},insert(locate(self,brad)),step())",
     "Ok. When I pass you the knife I will now also locate you at the end."),
    ("insert before", f"modifyAction({T},insert(locate(self,brad)),step(before(graspObj(self,knife))))",
     "Ok. When I pass you the knife I will now also locate you before I grab it."),
    ("insert after", f"modifyAction({T},insert(locate(self,brad)),step(after(releaseObj(self,knife))))",
     "Ok. When I pass you the knife I will now also locate you after I release it."),
    ("remove step()", f"modifyAction({T},remove(moveObj(self,knife,up)),step())",
     "Ok. When I pass you the knife I will no longer move it up."),
    ("remove before", f"modifyAction({T},remove(moveObj(self,knife,up)),step(before(moveObj(self,knife,forward))))",
     "Ok. When I pass you the knife I will no longer move it up."),
    ("remove after", f"modifyAction({T},remove(moveObj(self,knife,forward)),step(after(moveObj(self,knife,up))))",
     "Ok. When I pass you the knife I will no longer move it forward."),
    ("replace step()", f"modifyAction({T},replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())",
     "Ok. When I pass you the knife I will now move it toward you instead of forward."),
    ("replace before", f"modifyAction({T},replace(moveObj(self,knife,down),moveObj(self,knife,up)),"
                       "step(before(moveObj(self,knife,forward))))",
     "Ok. When I pass you the knife I will now move it down instead of up."),
    ("replace after", f"modifyAction({T},replace(placeOn(self,knife,plate),releaseObj(self,knife)),"
                      "step(after(moveObj(self,knife,forward))))",
     "Ok. When I pass you the knife I will now place it on the plate instead of releasing it."),
    ("insert pre", f"modifyAction({T},insert(see(self,knife)),pre-condition())",
     "Ok. Now I know that before I pass you the knife, I must see it. I kept the old version too."),
    ("remove pre", f"modifyAction({H},remove(holding(self,knife)),pre-condition())",
     "Ok. Before I hand you the knife, I no longer need to be holding it. I kept the old version too."),
    ("replace pre", f"modifyAction({H},replace(see(self,knife),holding(self,knife)),pre-condition())",
     "Ok. Now I know that before I hand you the knife, I must see it instead of holding it. I kept the old version too."),
    ("insert operating", f"modifyAction({T},insert(see(self,knife)),operating-condition())",
     "Ok. Now I know that while I pass you the knife, I must see it."),
    ("remove operating", f"modifyAction({H},remove(holding(self,knife)),operating-condition())",
     "Ok. While I hand you the knife, I no longer need to be holding it."),
    ("replace operating", f"modifyAction({H},replace(see(self,knife),holding(self,knife)),operating-condition())",
     "Ok. Now I know that while I hand you the knife, I must see it instead of holding it."),
    ("insert post", f"modifyAction({T},insert(holding(brad,knife)),post-condition(success))",
     "Ok. Now I know that after I pass you the knife, you are holding it. I kept the old version too."),
    ("remove post", f"modifyAction({H},remove(holding(brad,knife)),post-condition(success))",
     "Ok. After I hand you the knife, I no longer assume that you are holding it. I kept the old version too."),
    ("replace post", f"modifyAction({H},replace(on(knife,table),holding(brad,knife)),post-condition(success))",
     "Ok. Now I know that after I hand you the knife, it is on the table instead of you holding it. "
     "I kept the old version too."),
    ("insert failure", f"modifyAction({T},insert(on(knife,table)),post-condition(failure))",
     "Ok. Now I know that if I fail to pass you the knife, it is on the table. I kept the old version too."),
    ("remove failure", "modifyAction(pickUp(self,knife),remove(on(knife,table)),post-condition(failure))",
     "Ok. If I fail to pick up the knife, I no longer assume that it is on the table. I kept the old version too."),
    ("replace failure", "modifyAction(pickUp(self,knife),replace(see(self,knife),on(knife,table)),post-condition(failure))",
     "Ok. Now I know that if I fail to pick up the knife, I see it instead of it being on the table. "
     "I kept the old version too."),
    ("like remove", "modifyAction(show(self,brad,knife),pass(self,brad,knife),remove(releaseObj(self,knife)),step())",
     "Ok. Now I know how to show you the knife: like passing it to you, but without releasing it."),
    ("like insert before", "modifyAction(show(self,brad,knife),pass(self,brad,knife),insert(locate(self,brad)),"
                           "step(before(findObj(self,knife))))",
     "Ok. Now I know how to show you the knife: like passing it to you, but I also locate you before I find it."),
    ("like insert", "modifyAction(show(self,brad,knife),pass(self,brad,knife),insert(locate(self,brad)),step())",
     "Ok. Now I know how to show you the knife: like passing it to you, but I also locate you at the end."),
    ("like replace", "modifyAction(show(self,brad,knife),pass(self,brad,knife),"
                     "replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())",
     "Ok. Now I know how to show you the knife: like passing it to you, but I move it toward you instead of "
     "moving it forward."),
]


@pytest.fixture(scope="module")
def catalog():
    db = Path(__file__).resolve().parents[2] / "scripts_db"
    cat = MemoryCatalog(load_types(shipped_types_path()), [codec.load(p) for p in db.glob("*.yaml") if p.stem != "types"])
    cat.put(codec.loads("name: pickUp\nparams: [{act1: agent}, {obj: object}]\nfailure: ['on(?obj,table)']\n"
                        "steps: ['findObj(?act1,?obj)', 'graspObj(?act1,?obj)', 'moveObj(?act1,?obj,up)']\n"))
    return cat


def test_the_table_covers_every_operator_and_location():
    kinds = {c[0].split()[0] + " " + c[0].split()[1].replace("()", "") for c in CASES if not c[0].startswith("like")}
    ops, locs = ("insert", "remove", "replace"), ("step", "before", "after", "pre", "operating", "post", "failure")
    assert kinds == {f"{o} {l}" for o in ops for l in locs}


@pytest.mark.parametrize("kind,mod,text", CASES, ids=[c[0] for c in CASES])
def test_one_sentence_for_each_kind_of_change(catalog, kind, mod, text):
    result = apply_modification(parse_modification(mod), catalog)
    decision = decide(result.original, result.script)
    lexicon = shipped_lexicon().extended(actions={"show": phrasing_entry(      # the words that came with show
        "show", [("act1", "agent"), ("act2", "agent"), ("obj", "object")], ["show {act2} {obj}"])})
    said = confirm(result, decision, "brad", lexicon)
    assert said == text
    assert changed(result, decision, "brad", lexicon) == text[len("Ok. "):]      # "what did you change?" repeats it
    assert "?" not in said and "(" not in said


def test_impact_is_part_of_the_sentence_said_back(catalog):
    result = apply_modification(parse_modification(CASES[0][1]), catalog)
    decision = decide(result.original, result.script)
    assert confirm(result, decision, "brad", users=["serve"]) == CASES[0][2] + " The script serve now uses the new version."
    assert changed(result, decision, "brad", kept=["serve", "fetch"]) == (
        CASES[0][2][4:] + " The scripts serve and fetch still use the old one.")


def test_what_did_you_change_repeats_the_last_change_on_the_bus(bus, db_dir):
    with robot(bus, db_dir):
        assert hear(bus, "What did you change?")["text"] == "I have not changed anything yet."
        said = hear(bus, "When you do a squat make sure you lower your arms after you stand up.")["text"]
        assert said == "Ok. When I do a squat I will now also lower my arms after I stand up."
        assert hear(bus, "Describe how to do a squat.")["ok"]                      # something in between
        again = hear(bus, "What did you change?")
        assert again["goal"] == "whatChanged(self)" and again["text"] == said[len("Ok. "):]
        assert hear(bus, "When you do a squat make sure you lower your arms after you stand up.")["text"] == \
            "Ok. When I do a squat I will now also lower my arms after I stand up."   # now at the end of the new one
        assert hear(bus, "Undo that.")["ok"]
        assert hear(bus, "What did you change?")["text"].startswith("I undid the last change to squat")
