"""Teaching said the way people say it: a lesson on "a new trick called wave", the opener said again
inside it, "lower it" for the arm just raised, then the skill done, "do it again" and "stop waving"."""

import pytest

from minidiarc.agent.errors import NotUnderstoodError
from minidiarc.agent.terms import parse_term as P
from minidiarc.components.nl import DialogueContext

from helpers import current, hear, robot


@pytest.mark.parametrize("text", ["Let me teach you a new trick called wave.", "I'll teach you a skill named wave",
                                  "I am going to teach you a new move, wave", "let me teach you a dance known as wave"])
def test_a_lesson_on_a_trick_called_by_its_name(understander, text):
    assert understander.understand(text, "brad", DialogueContext()) == P("beginLearning(self,wave(self))")


def test_it_after_a_verb_that_moves_body_parts_is_the_part_said_last(understander):
    ctx = DialogueContext()
    understander.understand("pick up the cup", "brad", ctx)
    assert understander.understand("raise your right arm", "brad", ctx) == P("raise(self,right_arm)")
    assert understander.understand("now lower it", "brad", ctx) == P("lower(self,right_arm)")
    assert understander.understand("hand it to me", "brad", ctx) == P("handOver(self,brad,cup)")


def test_again_is_the_last_order_and_nothing_before_one(understander):
    ctx = DialogueContext()
    with pytest.raises(NotUnderstoodError, match="not asked me to do anything yet"):
        understander.understand("do it again", "brad", ctx)
    understander.understand("crouch down", "brad", ctx)
    understander.understand("what are you holding?", "brad", ctx)        # a question is no order
    for text in ("do it again", "Once more, please.", "repeat that"):
        assert understander.understand(text, "brad", ctx) == P("crouch(self)")


@pytest.mark.parametrize("text", ["Stop waving.", "please stop moving your arms", "stop doing that", "freeze", "Wait!",
                                  "hold on"])
def test_stopping_what_is_being_done_however_it_is_called(understander, text):
    assert understander.understand(text, "brad", DialogueContext()) == P("cancel(self)")


def test_a_lesson_said_as_people_say_it(bus, db_dir):
    with robot(bus, db_dir):
        assert hear(bus, "Let me teach you a new trick called wave.")["text"] == "Ok. Show me how to wave."
        assert hear(bus, "I'm going to show you how to wave.")["text"] == \
            "We are already on how to wave: show me what to do first."
        assert hear(bus, "First raise your right arm.")["ok"]
        assert hear(bus, "I will teach you to wave")["text"] == \
            "We are already on how to wave: one step so far; what comes next?"
        assert hear(bus, "Then lower it.")["goal"] == "lower(self,right_arm)"
        assert hear(bus, "That's all.")["text"] == "Ok. Now I know how to wave."
        assert [str(s) for s in current(bus, "wave").steps] == ["raise(?act,right_arm)", "lower(?act,right_arm)"]
        assert hear(bus, "Now wave.")["goal"] == "wave(self)"
        assert hear(bus, "Do it again.")["goal"] == "wave(self)"


@pytest.mark.parametrize("text", ["put down the knife", "Put the knife down.", "set the knife down"])
def test_putting_a_thing_down_lets_go_of_it_and_a_body_part_down_lowers_it(understander, text):
    assert understander.understand(text, "brad", DialogueContext()) == P("releaseObj(self,knife)")
    assert understander.understand("put your arms down", "brad", DialogueContext()) == P("lower(self,arms)")
    assert understander.understand("put the knife down on the table", "brad", DialogueContext()) == \
        P("placeOn(self,knife,table)")


@pytest.mark.parametrize("text, goal", [
    ("To pick up the knife, you must see it.", "modifyAction(pickUp(self,knife),insert(see(self,knife)),pre-condition())"),
    ("to hand the cup to andy you need to be holding it",
     "modifyAction(handOver(self,andy,cup),insert(holding(self,cup)),pre-condition())"),
    ("to crouch you have to be standing", "modifyAction(crouch(self),insert(standing(self)),pre-condition())"),
    ("to wave, you raise your arms and you lower your arms",          # steps after "to X,": still a lesson
     "learnAction(self,wave(self),steps(raise(self,arms),lower(self,arms)))"),
])
def test_what_must_hold_to_do_something_is_its_pre_condition(understander, text, goal):
    assert understander.understand(text, "brad", DialogueContext()) == P(goal)


def test_a_skill_taught_anew_says_what_became_of_the_old_way(bus, db_dir):
    with robot(bus, db_dir):
        for text in ("I will teach you how to nod", "raise your head"):
            hear(bus, text)
        assert hear(bus, "that's how you nod")["text"] == "Ok. Now I know how to nod."
        for text in ("I will teach you how to nod", "lower your head"):
            hear(bus, text)
        assert hear(bus, "that's how you nod")["text"] == \
            "Ok. Now I nod the way you showed me, instead of the way I did it before."
        assert [str(s) for s in current(bus, "nod").steps] == ["lower(?act,head)"]


@pytest.mark.parametrize("text, perform", [("Just remember the steps.", "no"), ("don't execute while learning", "no"),
                                           ("execute while learning", "yes"), ("do each step as I teach it", "yes")])
def test_whether_a_lesson_does_its_steps_is_said_in_words(understander, text, perform):
    assert understander.understand(text, "brad", DialogueContext()) == P(f"performWhileLearning(self,{perform})")


def test_a_lesson_that_only_records_does_nothing_and_keeps_only_known_actions(bus, db_dir):
    with robot(bus, db_dir) as body:
        assert hear(bus, "Just remember the steps.")["text"] == \
            "Ok, I will only remember the steps you teach me, without doing them."
        hear(bus, "I will teach you how to wave")
        assert hear(bus, "raise your right arm")["ok"] and hear(bus, "lower it")["ok"]
        assert body.performed == []                                         # nothing was done
        refused = hear(bus, "show me the knife")                            # no such skill: not a step
        assert not refused["ok"] and refused["text"].startswith("Sorry, I do not know how to show you the knife")
        assert hear(bus, "that's how you wave")["text"] == "Ok. Now I know how to wave."
        assert [str(s) for s in current(bus, "wave").steps] == ["raise(?act,right_arm)", "lower(?act,right_arm)"]
        assert hear(bus, "Do each step as I teach it.")["text"] == "Ok, I will do each step as you teach it."
        hear(bus, "wave")
        assert body.performed == ["raise(self,right_arm)", "lower(self,right_arm)"]


@pytest.mark.parametrize("text, goal", [("Everyone, raise your arms.", "raise(self,arms)"),
                                        ("everybody stand up", "standUp(self)"),
                                        ("forget that", "stopLearning(self)")])
def test_an_order_to_everyone_is_the_robot_s_own_when_it_is_alone(understander, text, goal):
    assert understander.understand(text, "brad", DialogueContext()) == P(goal)
