"""The scripted body: the real body's requests on the real bus, its outcomes by a script."""

import time

import pytest

from minidiarc.agent.errors import RemoteError
from minidiarc.sim.config import load_robot
from minidiarc.sim.scripted import ScriptedBody, shipped_primitives

from helpers import Background, ask, started


def test_it_announces_the_primitives_of_a_configured_robot_with_their_shipped_signatures():
    body = ScriptedBody.of_robot("nao")
    assert set(body.primitives) == load_robot("nao").primitives
    assert body.primitives["raise"] == shipped_primitives(["raise"])["raise"] == ["agent", "bodypart"]


def test_a_reason_must_be_a_ground_formula():
    with pytest.raises(ValueError, match="must be ground"):
        ScriptedBody(fail={"findObj(self,fork)": "not(see(self,?x))"})


def test_it_performs_by_its_script_and_records_what_it_was_asked(bus):
    body = ScriptedBody.of_robot("pr2", fail={"findObj(self, fork)": "not(see(self,fork))"})
    with started(bus, body):
        ok = ask(bus, "body", "perform", {"step": "findObj(self,knife)", "watch": ["see(self,knife)"]}).body
        no = ask(bus, "body", "perform", {"step": "findObj(self,fork)"}).body
        with pytest.raises(RemoteError, match="must be ground"):
            ask(bus, "body", "perform", {"step": "findObj(self,?x)"})
    assert ok["ok"] and ok["step"] == "findObj(self,knife)" and not ok["cancelled"]
    assert not no["ok"] and no["reason"] == "not(see(self,fork))"
    assert body.performed == ["findObj(self,knife)", "findObj(self,fork)"]
    assert body.watched == [["see(self,knife)"], []]


def test_a_held_step_waits_until_released_or_cancelled(bus):
    body = ScriptedBody.of_robot("pr2")
    with started(bus, body):
        replies = []
        for finish in (body.release, lambda: ask(bus, "body", "cancel")):
            body.hold()
            running = Background(ask, bus, "body", "perform", {"step": "findObj(self,knife)"})
            assert body.entered.wait(5)
            time.sleep(0.05)
            assert body.performed[-1] == "findObj(self,knife)" and not running.done   # held: begun, no reply
            finish()
            replies.append(running.result().body)
        body.release()
    assert [(r["ok"], r["cancelled"]) for r in replies] == [(True, False), (False, True)]
