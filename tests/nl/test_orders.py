"""Several orders in one breath ("raise your arms and then crouch"), and orders said politely with the
verb's -ing form ("would you mind standing up")."""

import threading

import pytest

from minidiarc.agent.terms import parse_term as P

from helpers import hear, robot


@pytest.mark.parametrize("text, goal", [
    ("would you mind standing up", "standUp(self)"),
    ("Would you mind handing me the knife?", "handOver(self,brad,knife)"),
    ("do you mind picking up the knife", "pickUp(self,knife)"),
    ("how about crouching", "crouch(self)"),
])
def test_a_polite_order_with_the_ing_form_is_the_order(understander, context, text, goal):
    assert understander.understand(text, "brad", context) == P(goal)


@pytest.mark.parametrize("text, done", [
    ("raise your arms and then crouch", ["raise(self,arms)", "crouch(self)"]),
    ("Raise your arms, then crouch down.", ["raise(self,arms)", "crouch(self)"]),
    ("crouch and stand up", ["crouch(self)", "standUp(self)"]),
    ("raise your arms and lower your arms and crouch", ["raise(self,arms)", "lower(self,arms)", "crouch(self)"]),
])
def test_orders_said_in_one_breath_are_done_in_turn(bus, db_dir, text, done):
    with robot(bus, db_dir) as body:
        reply = hear(bus, text)
        assert reply["ok"] and reply["text"] == "Ok.", reply["text"]
        assert body.performed == done
        assert reply["orders"] == done


def test_an_order_not_understood_leaves_all_undone_and_a_failed_one_stops_the_rest(bus, db_dir):
    with robot(bus, db_dir) as body:
        reply = hear(bus, "glorp and then crouch")
        assert not reply["ok"] and "glorp" in reply["text"] and body.performed == []
        reply = hear(bus, "hand me the knife and then crouch")
        assert not reply["ok"] and reply["text"].startswith("Sorry, I cannot hand you the knife because")
        assert "crouch(self)" not in body.performed


def test_steps_taught_in_one_breath_are_two_steps(bus, db_dir):
    with robot(bus, db_dir):
        assert hear(bus, "I will teach you how to nod.")["ok"]
        assert hear(bus, "Raise your head and then lower your head.")["ok"]
        assert hear(bus, "That is how you nod.")["ok"]
        assert hear(bus, "Describe how to nod.")["text"] == "To nod I look up and I look down."


def test_a_change_of_a_skill_is_not_cut_into_a_change_and_an_order(bus, db_dir):
    """The steps after "when you do a squat" are the squat's: the robot must not crouch now."""
    with robot(bus, db_dir) as body:
        reply = hear(bus, "When you do a squat, raise your arms and then crouch.")
        assert body.performed == [] and not reply["ok"] and reply["status"] == "not-understood", reply
        assert hear(bus, "Describe how to do a squat.")["text"] == \
            "To do a squat I raise my arms, I crouch down, and I stand up."


@pytest.mark.parametrize("text, order, done", [
    ("Stop, crouch down instead.", "crouch(self)", ["crouch(self)"]),
    ("wait, pick up the cup first", "pickUp(self,cup)", ["findObj(self,cup)", "graspObj(self,cup)",
                                                          "moveObj(self,cup,up)"]),
    ("Hold on! Stand up.", "standUp(self)", ["standUp(self)"])])
def test_an_interruption_stops_what_is_being_done_then_gives_the_new_order(bus, db_dir, text, order, done):
    with robot(bus, db_dir) as body:
        reply = hear(bus, text)
        assert reply["ok"] and reply["text"] == "Ok, I stopped. Ok.", reply["text"]
        assert body.performed == done and reply["orders"] == ["cancel(self)", order]


def test_no_before_an_order_and_a_change_after_stop_are_not_cut_as_an_interruption(bus, db_dir):
    with robot(bus, db_dir) as body:
        # neither is done at once: refused, or (the order after "No,") asked about first
        assert hear(bus, "No, pick up the cup.")["status"] in ("not-understood", "asked")
        assert hear(bus, "stop, when you squat raise your arms")["status"] in ("not-understood", "asked")
        assert body.performed == []


def test_an_interruption_while_acting_cancels_the_action_then_does_the_new_order(bus, db_dir):
    with robot(bus, db_dir) as body:
        body.hold()
        first, second = {}, {}
        acting = threading.Thread(target=lambda: first.update(hear(bus, "raise your arms")))
        acting.start()
        assert body.entered.wait(10)
        interrupting = threading.Thread(target=lambda: second.update(hear(bus, "Stop, crouch down instead.")))
        interrupting.start()
        acting.join(20)                         # the raise is cancelled ...
        body.release()                          # ... and the crouch is let through
        interrupting.join(20)
        assert first["status"] == "cancelled" and second["ok"], (first, second)
        assert body.performed == ["raise(self,arms)", "crouch(self)"]
