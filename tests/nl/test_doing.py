""""What are you doing?": the action goal being carried out, said from the asker's side, or nothing."""

import pytest

from minidiarc.agent.terms import parse_term as P
from minidiarc.components.nl import doing

from helpers import Background, hear, robot


@pytest.mark.parametrize("text", ["What are you doing?", "what are you doing now", "What are you up to?",
                                  "what are you working on"])
def test_the_question_is_understood(understander, context, text):
    assert understander.understand(text, "brad", context) == P("whatDoing(self)")


def test_the_answer_says_the_goal_from_the_speakers_side():
    assert doing(None, None, "brad") == "I am not doing anything right now."
    assert doing(P("pass(self,brad,knife)"), "brad", "brad") == "I am passing you the knife."
    assert doing(P("pass(self,brad,knife)"), "brad", "andy") == "I am passing Brad the knife, as Brad asked."
    assert doing(P("holding(brad,knife)"), "brad", "brad") == "I am making sure that you are holding the knife."


def test_asked_while_it_acts_the_robot_says_what_it_is_doing(bus, db_dir):
    with robot(bus, db_dir) as body:
        assert hear(bus, "What are you doing?")["text"] == "I am not doing anything right now."
        body.hold()
        passing = Background(hear, bus, "Pass me the knife.")
        assert body.entered.wait(10)
        reply = hear(bus, "What are you doing?", speaker="andy")
        assert reply["ok"] and reply["text"] == "I am passing Brad the knife, as Brad asked.", reply["text"]
        body.release()
        assert passing.result()["ok"]
        assert hear(bus, "what are you doing now?")["text"] == "I am not doing anything right now."
