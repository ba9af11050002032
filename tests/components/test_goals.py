"""The goal manager on the bus: ids and statuses, beliefs, pre-conditions, selection by name, types and
effect, the conversational goals, and serving while a goal runs (with a physics-free body)."""

from __future__ import annotations

import time

import pytest

from minidiarc.agent.terms import parse_term
from minidiarc.components.actiondb import ActionDB
from minidiarc.components.goals import Beliefs, GoalManager
from minidiarc.components.modifier import Modifier
from minidiarc.components.sequencer import Sequencer

from helpers import Background, ask, started, submit, wait_performable
from minidiarc.sim.scripted import ScriptedBody
from zoo import PAPER_MODS

P = parse_term


@pytest.fixture
def body():
    return ScriptedBody.of_robot("pr2", fail={"findObj(self,fork)": "not(see(self,fork))"},
                                 predicates=("holding", "see", "on"))


@pytest.fixture
def parts(bus, db_dir, body):
    with started(bus, ActionDB(db_dir), Modifier(), GoalManager(facts=["on(knife,table)"]), Sequencer(),
                 body) as cs:
        wait_performable(bus)
        yield cs


def test_beliefs_closed_world():
    b = Beliefs([P("holding(self,knife)")])
    assert b.holds(P("holding(self,knife)")) and b.holds(P("not(holding(brad,knife))"))
    assert b.assert_all([P("not(holding(self,knife))"), P("holding(brad,knife)")]) == (
        [P("holding(brad,knife)")], [P("holding(self,knife)")])
    assert b.query(P("holding(?a,knife)")) == [P("holding(brad,knife)")]
    with pytest.raises(Exception, match="ground"):
        b.holds(P("holding(?a,knife)"))


def test_an_action_goal_gets_an_id_statuses_and_a_justification(bus, parts):
    statuses = []
    bodies = []
    sub = bus.subscribe("goals/events/status", lambda k, m: (statuses.append((m.body["id"], m.body["status"])),
                                                             bodies.append(m.body)))
    r = submit(bus, "pass(self,brad,knife)")
    assert r.ok and r.justification == P("succeeded(pass(self,brad,knife))") and r.id.startswith("g")
    deadline = time.monotonic() + 2
    while len(statuses) < 3 and time.monotonic() < deadline:
        time.sleep(0.01)
    sub.close()
    assert [s for i, s in statuses if i == r.id] == ["accepted", "running", "succeeded"]
    assert r.reply["script"] == "pass" and len(r.reply["trace"]) == 5
    # an event says where the goal is; its reply (a trace, a listing of skills) is the result request's
    assert {k: bodies[-1][k] for k in ("goal", "speaker", "justification")} == {
        "goal": "pass(self,brad,knife)", "speaker": "brad", "justification": "succeeded(pass(self,brad,knife))"}
    assert all("reply" not in b for b in bodies)


def test_unknown_and_ill_typed_actions_are_not_known_how(bus, parts, body):
    r = submit(bus, "show(self,brad,knife)")
    assert r.status == "failed" and r.justification == P("cannot(show(self,brad,knife),because(not(knowHow(self,show))))")
    r = submit(bus, "pass(self,knife,brad)")
    assert r.reason == P("not(knowHow(self,pass))") and "agent" in r.reply["why"]
    assert body.performed == []


def test_a_primitive_the_body_lacks_is_not_capable(bus, parts, body):
    r = submit(bus, "crouch(self)")
    assert r.justification == P("cannot(crouch(self),because(not(capable(self,crouch))))")
    assert submit(bus, "findObj(self,knife)").ok and body.performed == ["findObj(self,knife)"]


def test_the_paper_justification_of_an_unmet_pre_condition(bus, parts, body):
    assert submit(bus, "pickUp(self,knife)").ok
    r = submit(bus, "handOver(self,brad,knife)")
    assert r.justification == P("cannot(handOver(self,brad,knife),because(not(holding(self,knife))))")
    assert "locate(self,brad)" not in body.performed
    assert submit(bus, PAPER_MODS["pickUp"]).ok
    assert submit(bus, "pickUp(self,knife)").ok
    assert "holding(self,knife)" in ask(bus, "goals", "beliefs").body["facts"]
    r = submit(bus, "handOver(self,brad,knife)")
    assert r.ok and r.reply["asserted"] == ["holding(brad,knife)"] and r.reply["retracted"] == ["holding(self,knife)"]


def test_a_state_goal_is_reached_by_effect(bus, parts, body):
    r = submit(bus, "holding(self,knife)")
    assert r.justification == P("cannot(holding(self,knife),because(noPlan))")     # planned: no way yet
    assert submit(bus, PAPER_MODS["pickUp"]).ok
    r = submit(bus, "holding(self,knife)")
    assert r.ok and r.reply["plan"] == ["pickUp(self,knife)"] and body.performed[-1] == "moveObj(self,knife,up)"
    n = len(body.performed)
    again = submit(bus, "holding(self,knife)")
    assert again.ok and again.reply["already"] and len(body.performed) == n


def test_failure_and_what_changed_are_remembered(bus, parts):
    assert submit(bus, "explainFailure(self)").reply == {"failure": None}
    assert submit(bus, "pass(self,brad,fork)").status == "failed"
    r = submit(bus, "explainFailure(self)")
    assert r.justification == P("cannot(pass(self,brad,fork),because(failed(findObj(self,fork),not(see(self,fork)))))")
    assert submit(bus, "whatChanged(self)").reply == {"change": None}
    submit(bus, PAPER_MODS["pass"])
    ch = submit(bus, "whatChanged(self)").reply["change"]
    assert ch["outcome"]["decision"] == "overwrite" and ch["goal"] == PAPER_MODS["pass"]


def test_modify_failures_carry_the_reason(bus, parts):
    r = submit(bus, "modifyAction(fly(self),insert(crouch(self)),step())")
    assert r.justification == P("cannot(modifyAction(fly(self),insert(crouch(self)),step()),because(not(knowHow(self,fly))))")
    r = submit(bus, "modifyAction(pass(self,brad,knife),remove(crouch(self)),step())")
    assert r.reason == P("rejected(NoMatchError)") and r.reply["error"] == "NoMatchError"
    r = submit(bus, "modifyAction(show(self,brad,knife),fly(self,brad,knife),remove(releaseObj(self,knife)),step())")
    assert r.reason == P("not(knowHow(self,fly))")


def test_describe_list_query(bus, parts):
    d = submit(bus, "describeAction(self,squat)")
    assert d.ok and d.reply["script"]["steps"] == ["raise(?act,arms)", "crouch(?act)", "standUp(?act)"]
    d = submit(bus, "describeAction(self,pass(knife))")
    assert d.reply["binding"] == {"?obj": "knife"}
    assert submit(bus, "describeAction(self,show)").reason == P("not(knowHow(self,show))")
    names = [s["name"] for s in submit(bus, "listActions(self)").reply["scripts"]]
    assert "pass" in names and "handOver" in names
    q = submit(bus, "queryState(self,on(?x,table))").reply
    assert q["believed"] == ["on(knife,table)"] and q["world"] is None  # the scripted body knows "on", but no facts
    q = submit(bus, "queryState(self,touching(self,knife))").reply
    assert q["believed"] is False and q["world_known"] is False


def test_undo_and_old_versions(bus, parts):
    submit(bus, PAPER_MODS["pass"])
    assert submit(bus, "undo(self)").ok
    steps = ask(bus, "actiondb", "lookup", {"name": "pass"}).body["script"]["steps"]
    assert steps[3] == "moveObj(?act1,?obj,forward)"
    assert submit(bus, "useOldVersion(self,pass)").ok
    assert ask(bus, "actiondb", "lookup", {"name": "pass"}).body["script"]["steps"][3] == "moveObj(?act1,?obj,toward(?act2))"
    r = submit(bus, "undo(self,squat)")
    assert r.status == "failed" and r.reason == P("rejected(StoreError)")


def test_answer_has_nothing_to_confirm(bus, parts):
    r = submit(bus, "answer(yes)")
    assert r.justification == P("cannot(answer(yes),because(nothingToConfirm))")
    assert r.reply["message"] == "nothing to confirm"


def test_requests_are_served_while_a_goal_runs_and_cancel_stops_it(bus, parts, body):
    body.hold()
    running = Background(submit, bus, "pass(self,brad,knife)")
    assert body.entered.wait(5)
    assert submit(bus, "describeAction(self,pass)").ok       # served while pass is held in its first step
    queued = ask(bus, "goals", "submit", {"goal": "pickUp(self,knife)", "wait": False}).body
    assert queued["status"] == "accepted"
    c = submit(bus, "cancel(self)")
    assert set(c.reply["cancelled"]) == {queued["id"], "g1"}
    body.release()
    r = running.result()
    assert r.status == "cancelled" and r.justification == P("cancelled(pass(self,brad,knife))")
    later = ask(bus, "goals", "result", {"id": queued["id"], "timeout": 5}).body
    assert later["status"] == "cancelled"
    assert body.performed == ["findObj(self,knife)"]


def test_goal_manager_without_a_sequencer_says_so(bus, db_dir):
    with started(bus, ActionDB(db_dir), GoalManager()):
        r = submit(bus, "pass(self,brad,knife)")
        assert r.justification == P("cannot(pass(self,brad,knife),because(notResponding(sequencer)))")


def test_a_lesson_records_the_orders_that_succeed_and_teaches_them_at_its_end(bus, parts, body):
    assert submit(bus, "beginLearning(self,fetch(self,knife))").ok
    assert submit(bus, "findObj(self,knife)").reply["lesson"] == {"goal": "fetch(self,knife)", "recorded": 1}
    failed = submit(bus, "findObj(self,fork)")                       # the body cannot see the fork
    assert not failed.ok and failed.reply["lesson"]["recorded"] is None
    assert submit(bus, "graspObj(self,knife)").reply["lesson"]["recorded"] == 2
    assert submit(bus, "describeAction(self,fetch(self,knife))").status == "failed"    # nothing stored yet
    done = submit(bus, "endLearning(self,fetch(self,knife))")
    assert done.ok and done.reply["name"] == "fetch" and done.reply["decision"] == "create"
    steps = ask(bus, "actiondb", "lookup", {"name": "fetch"}).body["script"]["steps"]
    assert steps == ["findObj(?act,?obj)", "graspObj(?act,?obj)"]
    assert submit(bus, "endLearning(self,fetch(self,knife))").reason == P("notLearning")


def test_done_with_nothing_open_changes_nothing_and_says_so(bus, parts):
    before = ask(bus, "actiondb", "lookup", {"name": "pass"}).body["version"]
    r = submit(bus, "done(self)")
    assert r.ok and r.reply["open"] is None and "name" not in r.reply
    assert ask(bus, "actiondb", "lookup", {"name": "pass"}).body["version"] == before


def test_taking_leave_is_answered_as_a_farewell(bus, parts):
    assert submit(bus, "greet(self,goodbye)").reply["farewell"] is True
    assert submit(bus, "greet(self)").reply["farewell"] is False


def test_a_skill_already_known_is_not_made_again_like_another(bus, parts):
    before = ask(bus, "actiondb", "lookup", {"name": "handOver"}).body["script"]
    bare = submit(bus, "likeAction(self,handOver(self,brad,fork),pass(self,brad,fork))")
    assert bare.status == "failed" and bare.reason == P("rejected(AlreadyKnownError)")
    assert "session" not in bare.reply                                     # no differences asked for
    said = submit(bus, "modifyAction(handOver(self,brad,fork),pass(self,brad,fork),"
                       "remove(releaseObj(self,fork)),step())")
    assert said.status == "failed" and said.reply["error"] == "AlreadyKnownError"
    assert ask(bus, "actiondb", "lookup", {"name": "handOver"}).body["script"] == before


def test_the_differences_are_checked_one_by_one_and_stored_at_once(bus, parts):
    asked = submit(bus, "likeAction(self,offer(self,brad,mug),pass(self,brad,mug))")
    assert asked.ok and asked.justification == P("asked(differences(offer(self,brad,mug)))")
    assert asked.reply["session"] == {"differences": ["offer(self,brad,mug)", "pass(self,brad,mug)"]}
    assert submit(bus, "modifyAction(offer(self,brad,mug),remove(releaseObj(self,mug)),step())").ok
    wrong = submit(bus, "modifyAction(offer(self,brad,mug),remove(crouch(self)),step())")
    assert wrong.status == "failed" and wrong.reply["error"] == "NoMatchError"
    assert not ask(bus, "actiondb", "lookup", {"name": "offer"}).body.get("found")       # nothing half-stored
    done = submit(bus, "done(self)")
    assert done.ok and done.reply["name"] == "offer" and "session" not in done.reply
    steps = ask(bus, "actiondb", "lookup", {"name": "offer"}).body["script"]["steps"]
    assert steps == ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)",
                     "moveObj(?act1,?obj,forward)"]


def test_another_speakers_order_drops_a_lesson_and_the_teacher_is_told(bus, parts):
    assert submit(bus, "beginLearning(self,nod(self))").ok
    assert submit(bus, "findObj(self,knife)").ok
    ask(bus, "goals", "submit", {"goal": "findObj(self,knife)", "speaker": "andy"}, timeout=30)
    told = submit(bus, "listActions(self)")
    assert told.reply["lapsed"] == [{"kind": "lesson", "goal": "nod(self)", "why": "speaker:andy"}]
    assert "lapsed" not in submit(bus, "listActions(self)").reply


def test_an_old_goal_keeps_its_whole_reply_packed(bus, parts):
    from minidiarc.components.goals.manager import LIVE_REPLIES
    listed = submit(bus, "listActions(self)")
    for _ in range(LIVE_REPLIES + 1):             # enough newer goals for its reply to be packed
        submit(bus, "describeAction(self,squat)")
    manager = parts[2]
    assert manager._goals[listed.id]._packed is not None and manager._goals[listed.id].reply == {}
    later = ask(bus, "goals", "result", {"id": listed.id}).body
    assert later["status"] == "succeeded" and later["reply"] == listed.reply
