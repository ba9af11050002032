"""The body on the bus: the real simulator on its own thread, primitives, ground truth, snapshots,
watched operating conditions (with the reaction time measured), cancel and the test hooks."""

from __future__ import annotations

import base64
import threading
import time

import pytest

from minidiarc.agent.bus import Bus
from minidiarc.agent.errors import RemoteError
from minidiarc.sim.body import Body

from helpers import Background, ask

PICK = ("findObj(self,knife)", "graspObj(self,knife)", "moveObj(self,knife,up)")


@pytest.fixture(scope="module")
def mbus():
    with Bus("robot") as b:
        yield b


@pytest.fixture(scope="module")
def body_component(mbus):
    b = Body("pr2")
    b.start(mbus)
    yield b
    b.stop()


@pytest.fixture
def body(mbus, body_component):
    ask(mbus, "body", "reset", {"scene": {}})
    ask(mbus, "body", "configure", {"pace": None, "check_every": 4})
    return mbus


def perform(bus, step, **kw):
    return ask(bus, "body", "perform", {"step": step, **kw}, timeout=60).body


def test_info_announces_primitives_with_signatures(body):
    info = ask(body, "body", "info").body
    prims = {p["name"]: p["params"] for p in info["primitives"]}
    assert prims["moveObj"] == ["agent", "object", "direction"] and "crouch" not in prims
    assert "holding" in info["predicates"] and "brad" in info["people"] and "knife" in info["objects"]


def test_primitives_change_the_ground_truth(body):
    assert not ask(body, "body", "holds", {"formula": "holding(self,knife)"}).body["value"]
    for s in PICK:
        r = perform(body, s)
        assert r["ok"] and r["reason"] is None and r["sim_steps"] >= 0, r
    assert ask(body, "body", "holds", {"formulas": ["holding(self,knife)", "not(on(knife,table))"]}).body["values"] == [True, True]
    assert "holding(self,knife)" in ask(body, "body", "facts").body["facts"]


def test_a_failed_primitive_says_why(body):
    r = perform(body, "crouch(self)")
    assert not r["ok"] and r["reason"] == "not(capable(self,crouch))"
    r = perform(body, "moveObj(self,knife,up)")
    assert not r["ok"] and r["reason"] == "not(holding(self,knife))"


def test_queries_must_be_ground_world_predicates(body):
    with pytest.raises(RemoteError, match="SimulationError"):
        ask(body, "body", "holds", {"formula": "likes(self,knife)"})
    with pytest.raises(RemoteError, match="ground"):
        ask(body, "body", "holds", {"formula": "holding(?x,knife)"})
    with pytest.raises(RemoteError, match="ground"):
        perform(body, "findObj(self,?o)")


def test_snapshot_as_base64_and_to_a_file(body, tmp_path):
    png = base64.b64decode(ask(body, "body", "snapshot", {"width": 64, "height": 48}).body["png"])
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    r = ask(body, "body", "snapshot", {"path": str(tmp_path / "scene.png")}).body
    assert (tmp_path / "scene.png").read_bytes()[:4] == b"\x89PNG" and r["bytes"] > 100


def test_a_watched_condition_false_at_the_start_stops_nothing_but_the_step(body):
    r = perform(body, "findObj(self,knife)", watch=["holding(self,knife)"])
    assert not r["ok"] and r["violated"] == "holding(self,knife)" and r["reason"] == "not(holding(self,knife))"
    assert r["sim_steps"] == 0


@pytest.mark.parametrize("action, watched", [("drop", "holding(self,knife)"), ("hide", "see(self,knife)")])
def test_a_violation_mid_primitive_aborts_it_at_once(body, action, watched):
    for s in PICK:
        assert perform(body, s)["ok"]
    events = []
    sub = body.subscribe("body/events/violation", lambda k, m: events.append(m.body))
    ask(body, "body", "inject", {"action": action, "object": "knife", "after_steps": 40})
    t_sent = time.monotonic()
    r = perform(body, "moveObj(self,knife,forward)", watch=[watched])
    t_back = time.monotonic()
    assert not r["ok"] and r["violated"] == watched
    # detected within one check (4 simulation steps) of the disturbance, stopped long before the move's end
    assert 40 <= r["sim_steps"] <= 48, r
    assert t_sent < r["injected_at"] < r["detected_at"] < t_back
    deadline = time.monotonic() + 2
    while not events and time.monotonic() < deadline:
        time.sleep(0.01)
    sub.close()
    assert events and events[0]["formula"] == watched
    if action == "drop":
        assert not ask(body, "body", "holds", {"formula": "holding(self,knife)"}).body["value"]


def test_without_a_disturbance_the_watched_move_completes(body):
    for s in PICK:
        assert perform(body, s)["ok"]
    r = perform(body, "moveObj(self,knife,forward)", watch=["holding(self,knife)", "see(self,knife)"])
    assert r["ok"] and r["sim_steps"] > 48


def test_cancel_aborts_a_paced_primitive(body):
    whole = perform(body, "graspObj(self,knife)")["sim_steps"]         # the grasp left to finish
    ask(body, "body", "reset", {"scene": {}})
    ask(body, "body", "configure", {"pace": 1.0})                        # real time: the grasp takes seconds
    grasp = Background(perform, body, "graspObj(self,knife)")
    deadline = time.monotonic() + 30
    while not ask(body, "body", "cancel").body["cancelled"]:            # until the grasp is under way
        assert not grasp.done and time.monotonic() < deadline
        time.sleep(0.01)
    r = grasp.result()
    assert not r["ok"] and r["cancelled"] and r["message"] == "stopped: cancelled"
    assert r["sim_steps"] < whole, (r["sim_steps"], whole)                # stopped part of the way


def test_pictures_taken_while_a_primitive_runs_show_it_moving(body):
    for s in PICK[:2]:
        assert perform(body, s)["ok"]
    ask(body, "body", "configure", {"pace": 0.3})        # slow motion: the lift takes seconds
    box = {}
    t = threading.Thread(target=lambda: box.setdefault("r", perform(body, "moveObj(self,knife,up)")))
    t.start()
    try:
        heights = []
        while t.is_alive() and len(heights) < 4:
            shot = ask(body, "body", "snapshot", {"width": 160, "height": 120}, timeout=30).body
            knife = [x for x in shot["labels"] if x["name"] == "knife"]
            if t.is_alive() and knife:            # answered while the primitive still runs
                heights.append(knife[0]["y"])
            time.sleep(0.15)
    finally:
        t.join(60)
    assert box["r"]["ok"]
    assert len(heights) >= 2, (heights, box["r"]["wall"])
    assert heights[-1] < heights[0]                       # higher in the picture as it rises
