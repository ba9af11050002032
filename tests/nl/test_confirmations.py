"""Answers to the robot's questions, and a taught script run by its name with the actor unsaid."""

import pytest

from minidiarc.agent import codec
from minidiarc.components.nl import DialogueContext, Understander

U = Understander()


@pytest.mark.parametrize("text, goal", [
    ("Keep the change.", "answer(yes)"), ("Yes, keep it.", "answer(yes)"), ("yes, go ahead", "answer(yes)"),
    ("No, leave it as it was.", "answer(no)"), ("Don't change it.", "answer(no)"), ("no, cancel that", "answer(no)"),
])
def test_answers_to_a_question(text, goal):
    assert str(U.understand(text, "brad")) == goal


def test_a_known_script_gets_its_unsaid_actor():
    exercise = codec.loads("name: exercise\nparams: [{act: agent}]\nsteps:\n  - squat(?act)\n")
    ctx = DialogueContext(scripts=lambda n: exercise if n == "exercise" else None)
    assert str(U.understand("Do the exercise.", "brad", ctx)) == "exercise(self)"
    assert str(U.understand("Do the exercise.", "brad")) == "exercise()"     # unknown arity: nothing implied
