"""Repair suggestions: a goal that fails on a pre-condition some action's effect would establish is
answered with an offer; "yes" carries out the plan and then the goal, "no" drops it; the plan chains
backwards over pre-conditions and effects; no offer when nothing would establish the condition."""

from __future__ import annotations

from minidiarc.agent.terms import parse_term as P
from minidiarc.components.nl.generation import offer

from minidiarc.sim.scripted import ScriptedBody, shipped_primitives
from helpers import hear, robot, seed, submit
from zoo import PICKUP_WITH_EFFECT

HAND = "handOver(self,brad,knife)"
PICKUP_STEPS = ["findObj(self,knife)", "graspObj(self,knife)", "moveObj(self,knife,up)"]
HAND_STEPS = ["locate(self,brad)", "moveObj(self,knife,toward(brad))", "graspObj(brad,knife)", "releaseObj(self,knife)"]


def test_no_offer_when_no_action_establishes_the_condition(bus, db_dir):
    with robot(bus, db_dir) as body:                         # the shipped pickUp declares no effect
        r = submit(bus, HAND)
        assert r.reason == P("not(holding(self,knife))") and "offer" not in r.reply
        assert submit(bus, "answer(yes)").reason == P("nothingToConfirm") and body.performed == []


def test_yes_picks_the_knife_up_first_then_hands_it_over(bus, db_dir):
    seed(db_dir, PICKUP_WITH_EFFECT)
    with robot(bus, db_dir) as body:
        failed = hear(bus, "Hand me the knife.")
        assert failed["status"] == "failed" and failed["reply"]["offer"] == ["pickUp(self,knife)"]
        assert failed["text"] == ("Sorry, I cannot hand you the knife because I am not holding the knife. "
                                  "Shall I pick it up first?")
        assert body.performed == []
        yes = hear(bus, "Yes.")
        assert yes["ok"] and yes["text"] == "Ok." and yes["justification"] == f"succeeded({HAND})"
        assert body.performed == PICKUP_STEPS + HAND_STEPS
        assert yes["reply"]["done"] == ["pickUp(self,knife)"]
        facts = {str(f) for f in submit(bus, "queryState(self,holding(?a,?o))").reply["believed"]}
        assert facts == {"holding(brad,knife)"}


def test_no_drops_the_offer(bus, db_dir):
    seed(db_dir, PICKUP_WITH_EFFECT)
    with robot(bus, db_dir) as body:
        assert submit(bus, HAND).reply["offer"] == ["pickUp(self,knife)"]
        no = hear(bus, "No.")
        assert no["ok"] and no["text"] == "Ok, I will not." and body.performed == []
        assert submit(bus, "answer(yes)").reason == P("nothingToConfirm") and body.performed == []


def test_the_plan_chains_backwards_over_pre_conditions(bus, db_dir):
    seed(db_dir,
         "name: look\nprimitive: true\nparams: [{act: agent}, {obj: object}]\npost: ['see(?act,?obj)']\n",
         "name: takeSeen\nparams: [{act1: agent}, {obj: object}]\npre: ['see(?act1,?obj)']\n"
         "post: ['holding(?act1,?obj)']\nsteps: ['graspObj(?act1,?obj)']\n")
    body = ScriptedBody({**shipped_primitives(), "look": ["agent", "object"]})
    with robot(bus, db_dir, body=body):
        r = submit(bus, HAND)
        assert r.reply["offer"] == ["look(self,knife)", "takeSeen(self,knife)"]
        assert submit(bus, "answer(yes)").ok
        assert body.performed == ["look(self,knife)", "graspObj(self,knife)"] + HAND_STEPS


def test_an_offer_the_robot_cannot_carry_out_is_not_made(bus, db_dir):
    seed(db_dir, "name: look\nprimitive: true\nparams: [{act: agent}, {obj: object}]\npost: ['see(?act,?obj)']\n",
         "name: takeSeen\nparams: [{act1: agent}, {obj: object}]\npre: ['see(?act1,?obj)']\n"
         "post: ['holding(?act1,?obj)']\nsteps: ['graspObj(?act1,?obj)']\n")
    with robot(bus, db_dir):                                 # this body cannot look
        assert "offer" not in submit(bus, HAND).reply


def test_the_offer_in_english():
    just = P("cannot(handOver(self,brad,knife),because(not(holding(self,knife))))")
    assert offer(just, [P("pickUp(self,knife)")], "brad") == (
        "Sorry, I cannot hand you the knife because I am not holding the knife. Shall I pick it up first?")
    assert offer(just, [P("findObj(self,knife)"), P("graspObj(self,knife)")], "brad").endswith(
        "Shall I find it, then grab it first?")
    assert offer(just, [], "brad") == "Sorry, I cannot hand you the knife because I am not holding the knife."
