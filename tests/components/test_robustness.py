"""Robustness on the real bus: a body SIGKILLed in the middle of an action, malformed and unknown
messages to every component, and an operating-condition violation stopping a step (timed)."""

from __future__ import annotations

import json
import threading
import time

import pytest

from minidiarc.agent.component import rpc_key
from minidiarc.agent.errors import RemoteError
from minidiarc.app.launcher import Robot
from minidiarc.agent.store import copy_store, shipped_db_path
from minidiarc.agent.terms import parse_term
from minidiarc.agent import vocabulary as V

P = parse_term

CARRY = """name: carry
params:
  - act: agent
  - obj: object
operating:
  - holding(?act,?obj)
steps:
  - moveObj(?act,?obj,forward)
  - moveObj(?act,?obj,left)
"""


def test_a_body_killed_mid_action_fails_the_goal_fast_and_the_agent_serves_again(tmp_path):
    with Robot.start(db=copy_store(shipped_db_path(), tmp_path / "db"), processes=True) as agent:
        agent.call("body", "configure", {"pace": 1.0})      # real time: a pass takes seconds
        grasping = threading.Event()
        sub = agent.bus.subscribe("sequencer/events/step", lambda k, m: grasping.set()
                                  if m.body["step"] == "graspObj(self,knife)" and m.body["status"] == "started" else None)
        box = {}
        t = threading.Thread(target=lambda: box.setdefault("r", agent.submit("pass(self,brad,knife)", "brad")))
        t.start()
        assert grasping.wait(10)                             # the grasp (seconds long) is under way
        killed = time.monotonic()
        agent.kill("body")
        t.join(5)
        took = time.monotonic() - killed
        sub.close()
        r = box["r"]
        assert r.justification == P("cannot(pass(self,brad,knife),because(notResponding(body)))")
        assert r.reply["failed_step"] == "graspObj(self,knife)"
        print(f"\nbody SIGKILLed mid-grasp: the goal failed {took * 1e3:.1f} ms later")
        # nothing else hangs: the others still answer
        assert agent.submit("describeAction(self,pass)").ok
        q = agent.submit("queryState(self,holding(self,knife))")
        assert q.ok and q.reply["world"] is None and "notResponding(body)" in q.reply["world_error"]
        agent.restart("body")
        again = agent.submit("pass(self,brad,knife)", "brad")
        assert again.ok, again
        assert agent.world("not(within_reach(knife,brad))")


def components_agent(tmp_path):
    return Robot.start(db=copy_store(shipped_db_path(), tmp_path / "db"))


BAD_PAYLOADS = [
    b"",
    b"not json at all",
    b"\xff\xfe\x00garbage",
    b"[1,2,3]",
    b'{"v":2,"kind":"ping","id":"x","sender":"t","body":{}}',
    b'{"v":1,"kind":"ping"}',
    b'{"v":1,"kind":"no such kind","id":"x","sender":"t","body":{}}',
    json.dumps({"v": 1, "kind": "launchMissiles", "id": "x", "sender": "t", "body": {}}).encode(),
]

BAD_BODIES = {
    "actiondb": [("lookup", {"goal": "pass(self,"}), ("lookup", {"goal": 7}), ("lookup", {}),
                 ("commit", {"script": {"name": 3}, "base": None}), ("versions", {"name": "../etc"}),
                 ("announce", {"primitives": "all"}), ("by_effect", {"goal": "?x"})],
    "modifier": [("modify", {"predicate": "modifyAction("}), ("modify", {"predicate": "pass(self,brad,knife)"}),
                 ("learn", {"predicate": "learnAction(self,x,steps())"}), ("modify", {})],
    "goals": [("submit", {"goal": "pass(self,brad"}), ("submit", {"goal": ["x"]}), ("believe", {"formulas": ["on(?x,table)"]}),
              ("believes", {"formulas": "on(knife,table)"}), ("result", {"id": "nope"})],
    "sequencer": [("run", {"goal": "pass(self,brad,knife)", "script": {"name": "pass", "steps": ["("]}}),
                  ("run", {"goal": "x(", "script": {}}),
                  ("run", {"goal": "pass(self,brad,knife)", "script": {"name": "pass"}, "binding": {"x": 1}})],
    "body": [("perform", {"step": "findObj(self,"}), ("perform", {"step": "findObj(self,?o)"}),
             ("holds", {"formula": "flying(self)"}), ("inject", {"action": "explode", "object": "knife"}),
             ("configure", {"pace": -1}), ("snapshot", {"width": 1}), ("perform", {"step": "findObj(self,knife)", "watch": [1]})],
    "nl": [("hear", {}), ("hear", {"text": 5}), ("parse", {"text": "when you blorp the knife, stand up"}), ("hear", {"text": "hi", "timeout": "x"})],
}


def test_malformed_and_unknown_messages_get_an_error_reply_and_every_component_keeps_serving(tmp_path):
    with components_agent(tmp_path) as agent:
        for name in V.COMPONENTS:
            for payload in BAD_PAYLOADS:
                with pytest.raises(RemoteError) as e:
                    agent.bus.request_bytes(rpc_key(name), payload, timeout=5)
                assert e.value.kind in ("MessageError", "BusError"), (name, payload, e.value)
            for kind, body in BAD_BODIES[name]:
                with pytest.raises(RemoteError):
                    agent.call(name, kind, body)
            assert agent.call(name, "ping").body["component"] == name
        # and the whole still works after all that
        assert agent.submit("pickUp(self,knife)").ok
        assert agent.world("holding(self,knife)")


@pytest.mark.parametrize("processes", [False, True], ids=["one-process", "processes"])
def test_an_operating_condition_violation_stops_the_step_and_the_script(tmp_path, processes):
    """How fast (10 ms from the disturbance to the sequencer) is ``minidiarc bench``'s reaction figures."""
    db = copy_store(shipped_db_path(), tmp_path / "db")
    (db / "carry.yaml").write_text(CARRY)
    with Robot.start(db=db, processes=processes) as agent:
        assert agent.submit("pickUp(self,knife)").ok
        agent.call("body", "inject", {"action": "drop", "object": "knife", "after_steps": 40})
        r = agent.submit("carry(self,knife)")
        assert r.justification == P("cannot(carry(self,knife),because(violated(holding(self,knife))))")
        assert r.reply["failed_step"] == "moveObj(self,knife,forward)"
        assert [t["step"] for t in r.reply["trace"]] == ["moveObj(self,knife,forward)"]  # the second never ran
        (reaction,) = r.reply["reactions"]
        print(f"\nviolation reaction ({'processes' if processes else 'one process'}): disturbance to detection "
              f"{reaction['injected_to_detected'] * 1e3:.3f} ms, detection to sequencer "
              f"{reaction['body_to_sequencer'] * 1e3:.3f} ms")
        assert reaction["injected_to_detected"] >= 0 and reaction["body_to_sequencer"] >= 0
        assert not agent.world("holding(self,knife)")
