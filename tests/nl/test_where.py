""""Where is the knife?": what the robot believes of where an object is, or that it does not know."""

import pytest

from minidiarc.agent.terms import parse_term as P
from minidiarc.components.nl.generation import where

from helpers import hear, robot


@pytest.mark.parametrize("text, goal", [
    ("Where is the knife?", "whereIs(self,knife)"),
    ("where's the mug", "whereIs(self,mug)"),
    ("where did you put the cup?", "whereIs(self,cup)"),
    ("Do you know where the knife is?", "whereIs(self,knife)"),
    ("where did you leave the spoon", "whereIs(self,spoon)"),
    ("Where is Andy?", "whereIs(self,andy)"),
    ("where am I?", "whereIs(self,brad)"),
    ("Where are you?", "whereIs(self,self)"),
])
def test_the_question_is_understood(understander, context, text, goal):
    assert understander.understand(text, "brad", context) == P(goal)


def test_the_answer_says_each_place_believed_or_that_it_does_not_know():
    assert where(P("knife"), [P("on(knife,table)")], "brad") == "The knife is on the table."
    assert where(P("cup"), [P("holding(brad,cup)")], "brad") == "You are holding the cup."
    assert where(P("mug"), [], "brad") == "I do not know where the mug is."


def test_what_holds_it_up_comes_first_and_its_name_is_said_once():
    facts = [P("left_of(knife,spoon)"), P("on(knife,table)"), P("right_of(knife,fork)")]
    assert where(P("knife"), facts, "brad") == "The knife is on the table, left of the spoon and right of the fork."
    assert where(P("knife"), facts[:2], "brad") == "The knife is on the table and left of the spoon."
    assert where(P("knife"), [*facts, P("holding(self,knife)")], "brad") == "I am holding the knife."


def test_a_person_or_the_robot_nobody_knows_the_place_of_is_said_with_its_own_verb():
    assert where(P("andy"), [], "brad") == "I do not know where Andy is."
    assert where(P("brad"), [], "brad") == "I do not know where you are."
    assert where(P("self"), [], "brad") == "I do not know where I am."


def test_asked_of_the_robot_it_answers_from_its_beliefs(bus, db_dir):
    with robot(bus, db_dir, facts=["on(knife,table)", "holding(andy,cup)"]):
        assert hear(bus, "Where is the knife?")["text"] == "The knife is on the table."
        assert hear(bus, "where is the cup?")["text"] == "Andy is holding the cup."
        assert hear(bus, "Where is the mug?")["text"] == "I do not know where the mug is."
