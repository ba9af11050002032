"""History and undo: who asked for each version and what they said; "undo that" restores the exact
previous version (by value and on disk); undo goes further back each time; "undo the last change to X";
"use the old way of ..."; undoing the teaching of a script forgets it; the store's forgetting."""

from __future__ import annotations

import subprocess
import sys
import time

import pytest

from minidiarc.agent import codec
from minidiarc.app.dialogue import Dialogue
from minidiarc.agent.errors import NotFoundError
from minidiarc.agent.store import ScriptStore
from minidiarc.agent.terms import parse_term as P

from helpers import ask, current, hear, history, robot, submit

PASS_TOWARD = "When you pass me the knife replace move the knife forward with move the knife toward me."
PASS_PRED = ("modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),"
             "moveObj(self,knife,forward)),step())")


class BusAgent:
    """What :class:`Dialogue` needs of an agent (``call``), over the components on a test bus."""

    def __init__(self, bus):
        self.bus = bus

    def call(self, component, kind, body=None, timeout=10.0):
        return ask(self.bus, component, kind, body, timeout)

    def stop(self):
        pass


def test_every_version_records_speaker_utterance_predicate_and_time(bus, db_dir):
    with robot(bus, db_dir):
        t0 = time.time()
        assert hear(bus, PASS_TOWARD)["ok"]
        versions = Dialogue(BusAgent(bus), db_dir).versions("pass")
    assert [v.number for v in versions] == [1, 2]
    new = versions[-1]
    assert new.speaker == "brad" and new.utterance == PASS_TOWARD and new.predicate == PASS_PRED
    assert t0 <= new.time <= time.time() and new.current and new.live and new.event == "overwrite"
    assert versions[0].event == "import" and not versions[0].live and not versions[0].current


def test_undo_that_restores_the_exact_previous_version_in_memory_and_on_disk(bus, db_dir):
    with robot(bus, db_dir):
        before = current(bus, "pass")
        number_before = ask(bus, "actiondb", "lookup", {"name": "pass"}).body["version"]
        assert hear(bus, PASS_TOWARD)["ok"]
        assert current(bus, "pass") != before
        reply = hear(bus, "Undo that.")
        assert reply["goal"] == "undo(self)" and reply["ok"]
        assert reply["text"] == f'Ok. I undid the last change to pass ("{PASS_TOWARD}"); it is as it was before.'
        assert current(bus, "pass") == before
        assert ask(bus, "actiondb", "lookup", {"name": "pass"}).body["version"] == number_before
        undo = history(bus, "pass")[-1]
        assert undo["event"] == "restore" and undo["meta"]["speaker"] == "brad" and undo["meta"]["utterance"] == "Undo that."
    assert codec.load(db_dir / "pass.yaml") == before


def test_undo_again_goes_further_back_then_there_is_nothing_left(bus, db_dir):
    with robot(bus, db_dir):
        pass0, squat0 = current(bus, "pass"), current(bus, "squat")
        assert hear(bus, PASS_TOWARD)["ok"]
        assert hear(bus, "When you do a squat make sure you lower your arms after you stand up.")["ok"]
        assert hear(bus, "Undo that.")["ok"] and current(bus, "squat") == squat0 and current(bus, "pass") != pass0
        assert hear(bus, "Undo that.")["ok"] and current(bus, "pass") == pass0
        last = hear(bus, "Undo that.")
        assert not last["ok"] and last["text"] == "Sorry, there is no change to undo."
        assert current(bus, "pass") == pass0 and current(bus, "squat") == squat0


def test_undo_the_last_change_to_a_name_leaves_later_changes_to_others(bus, db_dir):
    with robot(bus, db_dir):
        pass0 = current(bus, "pass")
        assert hear(bus, PASS_TOWARD)["ok"]
        assert hear(bus, "When you do a squat make sure you lower your arms after you stand up.")["ok"]
        squat1 = current(bus, "squat")
        reply = hear(bus, "Undo the last change to pass.")
        assert reply["goal"] == "undo(self,pass)" and reply["ok"]
        assert current(bus, "pass") == pass0 and current(bus, "squat") == squat1


def test_use_the_old_way_and_what_did_you_change_after_it(bus, db_dir):
    with robot(bus, db_dir):
        pass0 = current(bus, "pass")
        assert hear(bus, PASS_TOWARD)["ok"]
        pass1 = current(bus, "pass")
        reply = hear(bus, "Use the old way of passing.")
        assert reply["goal"] == "useOldVersion(self,pass)" and reply["text"] == "Ok. I went back to the earlier version of pass."
        assert current(bus, "pass") == pass0
        assert hear(bus, "What did you change?")["text"] == "I went back to the earlier version of pass."
        assert hear(bus, "Undo that.")["ok"] and current(bus, "pass") == pass1


def soon(condition, timeout: float = 2.0) -> bool:
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline:
            return False
        time.sleep(0.005)
    return True


def test_undoing_a_taught_script_forgets_it_but_keeps_its_history(bus, db_dir):
    with robot(bus, db_dir):
        r = submit(bus, "learnAction(self,fetch(self,knife),steps(findObj(self,knife),graspObj(self,knife)))")
        # script files are written behind the journal (the authority): give the store's writer a moment
        assert r.ok and current(bus, "fetch") is not None and soon(lambda: (db_dir / "fetch.yaml").exists())
        undone = submit(bus, "undo(self)")
        assert undone.ok and undone.reply["forgotten"] is True
        assert current(bus, "fetch") is None and soon(lambda: not (db_dir / "fetch.yaml").exists())
        assert submit(bus, "fetch(self,knife)").reason == P("not(knowHow(self,fetch))")
        vs = ask(bus, "actiondb", "versions", {"name": "fetch", "all": True}).body
        assert vs["current"] is None and [v["number"] for v in vs["versions"]] == [1]
        again = submit(bus, "learnAction(self,fetch(self,knife),steps(findObj(self,knife)))")
        assert again.ok and again.reply["decision"] == "create" and len(current(bus, "fetch").steps) == 1


def test_the_store_forgets_with_an_empty_live_list_and_remembers_that_when_reopened(db_dir):
    with ScriptStore.open(db_dir) as s:
        s.add(codec.loads("name: wave\nparams: [{act: agent}]\nsteps: ['raise(?act,arms)']\n"), {"speaker": "brad"})
        assert s.live_entries("wave") and s.known("wave")
        assert s.restore("wave", [], {"speaker": "brad"}) is None
        assert s.lookup("wave") is None and "wave" not in s.names() and s.live_entries("wave") == []
        assert s.known("wave") and len(s.all_versions("wave")) == 1 and s.history("wave")[-1]["meta"]["time"] > 0
        with pytest.raises(NotFoundError):
            s.current("wave")
    assert not (db_dir / "wave.yaml").exists()
    with ScriptStore.open(db_dir) as s:
        assert s.lookup("wave") is None and s.known("wave")
        assert s.make_current("wave", 1).script.steps == (P("raise(?act,arms)"),)
    assert (db_dir / "wave.yaml").exists()


def test_scripts_show_all_versions_lists_a_retained_change(bus, db_dir):
    with robot(bus, db_dir):
        assert hear(bus, "After you pick up the knife successfully you are holding the knife.")["ok"]
    out = subprocess.run([sys.executable, "-m", "minidiarc.app.cli", "scripts", "show", "pickUp",
                          "--all-versions", "--format", "yaml",
                          "--db", str(db_dir)], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    docs = [codec.loads(d) for d in out.stdout.split("---\n") if d.strip()]
    assert [d.name for d in docs] == ["pickUp", "pickUp"]
    assert list(docs[0].post) == [] and [str(f) for f in docs[1].post] == ["holding(?act1,?obj)"]
