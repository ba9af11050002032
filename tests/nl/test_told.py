"""Facts a person tells the robot ("the knife is on the table", "you are holding the knife", "forget that
...") are believed at once, and act: a pre-condition told true lets the skill run. "Do you trust me?"
says whom the robot believes and who may change its skills."""

import pytest

from minidiarc.agent.terms import parse_term as P
from minidiarc.components.goals.roles import Roles
from minidiarc.components.nl import DialogueContext

from helpers import hear, robot


@pytest.mark.parametrize("text, goal", [
    ("The knife is on the table.", "toldThat(self,on(knife,table))"),
    ("you are holding the knife", "toldThat(self,holding(self,knife))"),
    ("I am holding the spoon.", "toldThat(self,holding(brad,spoon))"),
    ("Andy is not holding the cup", "toldThat(self,not(holding(andy,cup)))"),
    ("Forget that the knife is on the table.", "toldThat(self,not(on(knife,table)))"),
    ("it is not true that Andy is holding the cup", "toldThat(self,not(holding(andy,cup)))"),
    ("you can forget that the mug is not on the table", "toldThat(self,on(mug,table))"),
    ("Do you trust me?", "trusts(self)"),
    ("do you believe what I tell you, Shafer?", "trusts(self)"),
    ("Do you trust Andy?", "trusts(self,andy)"),
    ("who do you trust?", "trusts(self,?x)"),
    ("Who do you trust, Shafer?", "trusts(self,?x)"),
    ("do you trust Andy, Shafer?", "trusts(self,andy)"),
    ("the knife should be on the table", "on(knife,table)"),         # a state wanted, not a fact told
])
def test_a_statement_is_a_fact_told(understander, text, goal):
    assert understander.understand(text, "brad", DialogueContext()) == P(goal)


def test_a_fact_told_is_believed_and_lets_a_skill_run(bus, db_dir):
    with robot(bus, db_dir):
        refused = hear(bus, "Hand me the knife.")
        assert refused["text"] == "Sorry, I cannot hand you the knife because I am not holding the knife.", refused
        assert hear(bus, "You are holding the knife.")["text"] == "Ok, now I know that I am holding the knife."
        assert hear(bus, "you are holding the knife")["text"] == "Ok, I already believed that I am holding the knife."
        assert hear(bus, "Hand me the knife.")["text"] == "Ok."
        assert hear(bus, "Andy is holding the cup.")["text"] == "Ok, now I know that Andy is holding the cup."
        assert hear(bus, "Who is holding the cup?")["text"] == "Andy is holding the cup."
        assert hear(bus, "Forget that Andy is holding the cup.")["text"] == \
            "Ok, I no longer believe that Andy is holding the cup."
        assert hear(bus, "Who is holding the cup?")["text"] == "Nobody is holding the cup."


def test_whom_the_robot_trusts(bus, db_dir):
    with robot(bus, db_dir, roles=Roles({"brad": "supervisor"})):
        assert hear(bus, "Do you trust me?")["text"] == "Yes, Brad: I believe what you tell me."
        assert hear(bus, "do you trust me?", "andy")["text"] == \
            "Yes, Andy: I believe what you tell me, but only a supervisor may change what I know how to do."
        assert hear(bus, "The mug is on the table.", "andy")["text"] == "Ok, now I know that the mug is on the table."
        assert hear(bus, "Do you trust Andy?")["text"] == \
            "Yes: I believe what Andy tells me, but only a supervisor may change what I know how to do."
        assert hear(bus, "Who do you trust?", "andy")["text"] == \
            "I believe what anyone tells me; only Brad may change what I know how to do."


@pytest.mark.parametrize("text", ["What is your name?", "who are you?", "What's your name?", "introduce yourself"])
def test_the_robot_is_asked_its_name(understander, text):
    assert understander.understand(text, "brad", DialogueContext()) == P("greet(self,name)")


@pytest.mark.parametrize("text, goal", [("Are your arms up?", "queryState(self,raised(self,arms))"),
                                        ("is your right hand raised?", "queryState(self,raised(self,right_arm))"),
                                        ("are your hands still down?", "queryState(self,not(raised(self,arms)))")])
def test_a_body_part_asked_about_as_the_subject(understander, text, goal):
    assert understander.understand(text, "brad", DialogueContext()) == P(goal)
