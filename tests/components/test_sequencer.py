"""The sequencer's logic on the bus, with a physics-free body (a real Component): steps in order,
sub-scripts with their own conditions and effects, operating conditions, failures and cancel."""

from __future__ import annotations

import time

import pytest

from minidiarc.agent.terms import parse_term
from minidiarc.components.actiondb import ActionDB
from minidiarc.components.goals import GoalManager
from minidiarc.components.modifier import Modifier
from minidiarc.components.sequencer import Sequencer

from helpers import Background, ask, started, wait_performable
from minidiarc.sim.scripted import ScriptedBody
from zoo import PAPER_MODS

CAREFUL = """name: careful
params:
  - act: agent
  - obj: object
operating:
  - touching(?act,?obj)
steps:
  - findObj(?act,?obj)
"""

AT_ONCE = """name: atOnce
params:
  - act: agent
  - act2: agent
  - obj: object
  - obj2: object
steps:
  - together(findObj(?act,?obj),findObj(?act2,?obj2))
  - graspObj(?act,?obj)
"""


def script(bus, name):
    return ask(bus, "actiondb", "lookup", {"name": name}).body


def run(bus, goal, timeout=10.0):
    g = parse_term(goal)
    found = ask(bus, "actiondb", "lookup", {"goal": goal}).body
    assert found["found"], found
    return ask(bus, "sequencer", "run", {"id": "t1", "goal": goal, "script": found["script"],
                                         "binding": found["binding"], "as_of": found["since"]},
               timeout=timeout).body


@pytest.fixture
def body():
    return ScriptedBody.of_robot("pr2", fail={"findObj(self,fork)": "not(see(self,fork))",
                                              "findObj(self,spoon)": "not(capable(self,findObj))",
                                              "moveObj(self,cup,forward)": "not(reachable(self,forward))"},
                                 predicates=("holding", "see", "on"))


@pytest.fixture
def parts(bus, db_dir, body):
    (db_dir / "careful.yaml").write_text(CAREFUL)
    (db_dir / "atOnce.yaml").write_text(AT_ONCE)
    with started(bus, ActionDB(db_dir), Modifier(), GoalManager(), Sequencer(), body) as cs:
        wait_performable(bus)
        yield cs


def beliefs(bus):
    return set(ask(bus, "goals", "beliefs").body["facts"])


def test_a_script_runs_its_primitives_in_order_on_the_body(bus, parts, body):
    events = []
    sub = bus.subscribe("sequencer/events/step", lambda k, m: events.append((m.body["step"], m.body["status"])))
    out = run(bus, "pass(self,brad,knife)")
    assert out["status"] == "succeeded" and out["justification"] == "succeeded(pass(self,brad,knife))"
    assert body.performed == ["findObj(self,knife)", "graspObj(self,knife)", "moveObj(self,knife,up)",
                              "moveObj(self,knife,forward)", "releaseObj(self,knife)"]
    assert [t["step"] for t in out["trace"]] == body.performed
    deadline = time.monotonic() + 2
    while len(events) < 10 and time.monotonic() < deadline:
        time.sleep(0.01)
    sub.close()
    assert events[:2] == [("findObj(self,knife)", "started"), ("findObj(self,knife)", "succeeded")]


def test_a_failing_step_is_reported_with_the_bodys_reason(bus, parts, body):
    out = run(bus, "pass(self,brad,fork)")
    assert out["status"] == "failed" and out["failed_step"] == "findObj(self,fork)"
    assert out["justification"] == "cannot(pass(self,brad,fork),because(failed(findObj(self,fork),not(see(self,fork)))))"
    assert body.performed == ["findObj(self,fork)"]
    nope = run(bus, "pass(self,brad,spoon)")
    assert nope["reason"] == "not(capable(self,findObj))"


def test_a_failed_run_leaves_the_body_safe_and_says_what_it_put_down_and_still_holds(bus, parts, body):
    ask(bus, "goals", "believe", {"formulas": ["holding(self,cup)"]})
    out = run(bus, "pass(self,brad,cup)")                  # fails with the cup in the hand, up in the air
    assert out["status"] == "failed" and out["failed_step"] == "moveObj(self,cup,forward)"
    assert body.secured == 1 and body.held is None
    assert out["put_down"] == {"object": "cup", "on": "table"} and out["holding"] == []
    assert "holding(self,cup)" not in beliefs(bus)        # it knows it let go
    nothing = run(bus, "pass(self,brad,fork)")             # fails before taking anything
    assert nothing["put_down"] is None and nothing["holding"] == [] and body.secured == 2
    assert "put_down" not in run(bus, "pass(self,brad,knife)") and body.secured == 2   # succeeded: left as it is


def test_a_sub_script_without_the_effect_leaves_the_next_pre_condition_unmet(bus, parts, body):
    ask(bus, "modifier", "learn", {"predicate": "learnAction(self,serve0(self,brad,knife),steps(pickUp(self,knife)))"})
    out = run(bus, "serve0(self,brad,knife)")   # pickUp without effects
    assert out["status"] == "succeeded" and "holding(self,knife)" not in beliefs(bus)
    ask(bus, "modifier", "learn", {"predicate":
        "learnAction(self,serve(self,brad,knife),steps(pickUp(self,knife),handOver(self,brad,knife)))"})
    out = run(bus, "serve(self,brad,knife)")
    assert out["status"] == "failed" and out["failed_step"] == "handOver(self,brad,knife)"
    assert out["reason"] == "not(holding(self,knife))" and out["path"] == ["serve"]
    assert "locate(self,brad)" not in body.performed
    ask(bus, "modifier", "modify", {"predicate": PAPER_MODS["pickUp"]})
    # serve was written against the original pickUp and keeps calling it (retained, not overwritten) ...
    assert run(bus, "serve(self,brad,knife)")["reason"] == "not(holding(self,knife))"
    # ... a script taught after the change calls the new one, which asserts its effect
    ask(bus, "modifier", "learn", {"predicate":
        "learnAction(self,serve2(self,brad,knife),steps(pickUp(self,knife),handOver(self,brad,knife)))"})
    body.performed.clear()
    out = run(bus, "serve2(self,brad,knife)")
    assert out["status"] == "succeeded", out
    assert body.performed[-4:] == ["locate(self,brad)", "moveObj(self,knife,toward(brad))",
                                   "graspObj(brad,knife)", "releaseObj(self,knife)"]
    assert {"holding(brad,knife)"} <= beliefs(bus) and "holding(self,knife)" not in beliefs(bus)


def test_an_operating_condition_ended_by_the_script_is_watched_through_all_but_the_last_step(bus, parts, body):
    ask(bus, "goals", "believe", {"formulas": ["holding(self,knife)"]})
    ask(bus, "modifier", "learn", {"predicate":
        "learnAction(self,give(self,brad,knife),steps(handOver(self,brad,knife)))"})
    assert run(bus, "give(self,brad,knife)")["status"] == "succeeded"
    assert body.watched == [["holding(self,knife)"]] * 3 + [[]]


def test_a_condition_the_body_does_not_know_is_checked_against_beliefs(bus, parts, body):
    out = run(bus, "careful(self,knife)")
    assert out["status"] == "failed" and out["reason"] == "violated(touching(self,knife))"
    assert body.performed == []
    ask(bus, "goals", "believe", {"formulas": ["touching(self,knife)"]})
    assert run(bus, "careful(self,knife)")["status"] == "succeeded" and body.performed == ["findObj(self,knife)"]


def test_cancel_stops_the_run(bus, parts, body):
    body.hold()
    running = Background(run, bus, "pass(self,brad,knife)")
    assert body.entered.wait(5)
    assert ask(bus, "sequencer", "cancel", {"id": "t1"}).body["cancelled"] == ["t1"]
    body.release()
    out = running.result()
    assert out["status"] == "cancelled" and out["justification"] == "cancelled(pass(self,brad,knife))"
    assert len(body.performed) == 1


def test_a_body_that_is_gone_is_not_responding(bus, parts, body):
    body.stop()
    out = run(bus, "pass(self,brad,knife)")
    assert out["status"] == "failed" and out["reason"] == "notResponding(body)"


def test_the_parts_of_a_together_step_are_all_dispatched_before_any_is_done(bus, parts, body):
    body.hold()
    running = Background(run, bus, "atOnce(self,andy,knife,cup)")
    deadline = time.monotonic() + 5
    while len(body.performed) < 2 and time.monotonic() < deadline:
        time.sleep(0.01)
    assert sorted(body.performed) == ["findObj(andy,cup)", "findObj(self,knife)"]   # both waiting, held
    body.release()
    out = running.result()
    assert out["status"] == "succeeded"
    assert body.performed[2:] == ["graspObj(self,knife)"]


def test_a_together_step_fails_when_either_part_fails_and_the_next_step_is_not_run(bus, parts, body):
    out = run(bus, "atOnce(andy,self,knife,fork)")
    assert out["status"] == "failed" and out["failed_step"] == "findObj(self,fork)"
    assert out["reason"] == "failed(findObj(self,fork),not(see(self,fork)))"
    assert sorted(body.performed) == ["findObj(andy,knife)", "findObj(self,fork)"]


def test_a_together_step_needs_two_parts():
    from minidiarc.agent.errors import ScriptError
    from minidiarc.agent.script import ActionScript
    from minidiarc.agent.typecheck import check_step
    one = ActionScript(name="lone", steps=(parse_term("together(crouch(self))"),))
    with pytest.raises(ScriptError, match="two steps or more"):
        check_step(one.steps[0], one, None, lambda name: None)   # refused before any type is looked at


def test_a_together_step_needs_a_different_robot_for_each_part():
    from minidiarc.agent.errors import ScriptError
    from minidiarc.agent.script import ActionScript
    from minidiarc.agent.typecheck import check_step
    same = ActionScript(name="twice", steps=(parse_term("together(crouch(self),standUp(self))"),))
    with pytest.raises(ScriptError, match="different robot"):
        check_step(same.steps[0], same, None, lambda name: None)
