"""The consistency check before a change is stored: a change that would break the script or a script
that uses it is not stored; the robot says what would break and asks; "yes" stores it, "no" drops it;
a consistent change goes through without a question. Also the English of the problems."""

from __future__ import annotations

import pytest

from minidiarc.agent import codec
from minidiarc.agent.consistency import Problem
from minidiarc.agent.modification import parse_modification
from minidiarc.agent.operators import apply_modification
from minidiarc.agent.store import MemoryCatalog, ScriptStore, shipped_db_path
from minidiarc.agent.terms import parse_term as P
from minidiarc.components.nl.generation import keep_question, problem_sentence

from helpers import GOAL_TIMEOUT, ask, current, hear, history, robot, seed, submit
from zoo import EXERCISE

SQUAT_LOWER = "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
SAY_SQUAT_LOWER = "When you do a squat make sure you lower your arms after you stand up."
QUESTION = ("If I lower my arms at the end of squat, I will no longer have my arms raised while I do exercise. "
            "Keep the change?")


def test_the_modifier_does_not_store_a_flagged_change_unless_confirmed(bus, db_dir):
    seed(db_dir, EXERCISE)
    with robot(bus, db_dir):
        squat0, n0 = current(bus, "squat"), len(history(bus))
        out = ask(bus, "modifier", "modify", {"predicate": SQUAT_LOWER, "meta": {"speaker": "brad"}}, GOAL_TIMEOUT).body
        assert out["pending"] and out["version"] is None and out["checked"] == ["squat", "exercise"]
        assert out["problems"] == [{"kind": "operating", "script": "exercise", "step_index": None, "step": None,
                                    "condition": "raised(self,arms)", "broken_by": 1, "breaker": "squat(self)"}]
        assert current(bus, "squat") == squat0 and len(history(bus)) == n0
        dry = ask(bus, "modifier", "modify", {"predicate": SQUAT_LOWER, "dry_run": True}, GOAL_TIMEOUT).body
        assert dry["problems"] == out["problems"] and not dry["pending"] and current(bus, "squat") == squat0
        done = ask(bus, "modifier", "modify", {"predicate": SQUAT_LOWER, "confirmed": True,
                                               "meta": {"speaker": "brad"}}, GOAL_TIMEOUT).body
        assert not done["pending"] and done["version"] == 2 and done["affected"] == ["exercise"]
        assert current(bus, "squat").steps[-1] == P("lower(?act,arms)")
        rec = history(bus, "squat")[-1]
        assert rec["meta"]["confirmed"][0]["condition"] == "raised(self,arms)" and rec["meta"]["speaker"] == "brad"


def test_a_consistent_change_goes_through_without_a_question(bus, db_dir):
    seed(db_dir, EXERCISE)
    with robot(bus, db_dir):
        r = submit(bus, "modifyAction(squat(self),insert(crouch(self)),step(after(crouch(self))))")
        assert r.ok and r.justification == P("succeeded(modifyAction(squat(self),insert(crouch(self)),step(after(crouch(self)))))")
        assert not r.reply["pending"] and r.reply["problems"] == [] and len(current(bus, "squat").steps) == 4
        assert submit(bus, "answer(yes)").reason == P("nothingToConfirm")


def test_ask_then_no_drops_it_and_yes_stores_it(bus, db_dir):
    seed(db_dir, EXERCISE)
    with robot(bus, db_dir):
        squat0 = current(bus, "squat")
        asked = hear(bus, SAY_SQUAT_LOWER)
        assert asked["ok"] and asked["justification"] == "asked(keepChange(squat))" and asked["text"] == QUESTION
        assert hear(bus, "What did you change?")["text"] == "I have not changed anything yet."   # nothing stored
        no = hear(bus, "No.")
        assert no["goal"] == "answer(no)" and no["text"] == "Ok, I left squat as it was."
        assert current(bus, "squat") == squat0
        assert not hear(bus, "Yes.")["ok"] and current(bus, "squat") == squat0     # nothing pending any more
        assert hear(bus, SAY_SQUAT_LOWER)["text"] == QUESTION
        yes = hear(bus, "Yes.")
        assert yes["text"] == ("Ok. When I do a squat I will now also lower my arms after I stand up. "
                               "The script exercise now uses the new version.")
        assert current(bus, "squat").steps == squat0.steps + (P("lower(?act,arms)"),)
        rec = history(bus, "squat")[-1]
        assert rec["meta"]["utterance"] == SAY_SQUAT_LOWER and rec["meta"]["confirmed_by"] == "brad"


def test_a_question_belongs_to_who_was_asked_and_lapses_when_they_move_on(bus, db_dir):
    seed(db_dir, EXERCISE)
    with robot(bus, db_dir):
        squat0 = current(bus, "squat")
        assert submit(bus, SQUAT_LOWER).justification == P("asked(keepChange(squat))")
        assert submit(bus, "answer(yes)", speaker="carol").reason == P("nothingToConfirm")
        assert current(bus, "squat") == squat0
        assert submit(bus, "describeAction(self,squat)").ok                  # asking about it keeps the question
        assert submit(bus, "answer(yes)").ok and current(bus, "squat") != squat0
        assert submit(bus, "undo(self)").ok and current(bus, "squat") == squat0
        assert submit(bus, SQUAT_LOWER).justification == P("asked(keepChange(squat))")
        assert submit(bus, "squat(self)").ok                                 # moving on: the question lapses
        assert submit(bus, "answer(yes)").reason == P("nothingToConfirm") and current(bus, "squat") == squat0


def catalog(*extra):
    with ScriptStore.open(shipped_db_path(), writable=False) as s:
        return MemoryCatalog(s.types, [s.lookup(n) for n in s.names()] + [codec.loads(t) for t in extra])


@pytest.mark.parametrize("mod,problem,text", [
    (SQUAT_LOWER, Problem("operating", "exercise", None, None, P("raised(self,arms)"), 1, P("squat(self)")),
     "If I lower my arms at the end of squat, I will no longer have my arms raised while I do exercise."),
    ("modifyAction(pass(self,brad,knife),remove(releaseObj(self,knife)),step())",
     Problem("post", "pass", None, None, P("not(holding(self,knife))"), 1, P("graspObj(self,knife)")),
     "If I no longer release the knife in pass, I will still be holding it at the end of pass."),
    ("modifyAction(squat(self),insert(lower(self,arms)),step(before(crouch(self))))",
     Problem("pre", "routine", 2, P("crouch(self)"), P("raised(self,arms)"), 1, P("lower(self,arms)")),
     "If I lower my arms before I crouch down in squat, I will no longer have my arms raised when I crouch "
     "down in routine."),
    ("modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,down),moveObj(self,knife,up)),step())",
     Problem("post", "pass", None, None, P("holding(brad,knife)"), None, None),
     "If I move the knife down instead of moving it up in pass, I can no longer be sure that you are holding it "
     "at the end of pass."),
])
def test_problems_in_english(mod, problem, text):
    result = apply_modification(parse_modification(mod), catalog(EXERCISE))
    assert problem_sentence(result, problem, "brad") == text
    assert keep_question(result, [problem, problem], "brad") == text + " Keep the change?"   # said once
