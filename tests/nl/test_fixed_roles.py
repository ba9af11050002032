"""Frames that fix a role ("look up" is raising the head): understood, said back, and checked when read."""

import pytest

from minidiarc.agent.errors import NotUnderstoodError
from minidiarc.agent.terms import parse_term
from minidiarc.components.nl import DialogueContext
from minidiarc.components.nl.lexicon import Lexicon, action_entry, shipped_lexicon
from minidiarc.components.nl.voice import Voice, person_voice, robot_voice

P = parse_term


@pytest.mark.parametrize("text, goal", [
    ("Look up.", "raise(self,head)"),
    ("Please look upwards.", "raise(self,head)"),
    ("Raise your head.", "raise(self,head)"),
    ("Lift your head up.", "raise(self,head)"),
    ("Tilt your head back.", "raise(self,head)"),
    ("Put your head up.", "raise(self,head)"),
    ("Look down.", "lower(self,head)"),
    ("Lower your head.", "lower(self,head)"),
    ("Tilt your head down.", "lower(self,head)"),
    ("Put your head down.", "lower(self,head)"),
    ("Have Andy look up.", "raise(andy,head)"),
    ("Tilt your arms up.", "raise(self,arms)"),       # the general frames still take any body part
    ("Raise your left arm.", "raise(self,left_arm)"),
    ("Look for the knife.", "findObj(self,knife)"),   # the verb's other frames are untouched
])
def test_fixed_and_general_frames_are_understood(understander, text, goal):
    assert understander.understand(text, "brad", DialogueContext()) == P(goal)


def test_a_fixed_frame_takes_no_noun_phrase(understander):
    with pytest.raises(NotUnderstoodError) as err:
        understander.understand("Look up the knife.", "brad", DialogueContext())
    assert err.value.word == "knife"


def test_when_you_look_up_names_the_step(understander):
    goal = understander.understand("When you do a squat, look up after you stand up.", "brad", DialogueContext())
    assert goal == P("modifyAction(squat(self),insert(raise(self,head)),step(after(standUp(self))))")


@pytest.mark.parametrize("step, order, clause", [
    ("raise(self,head)", "look up", "I look up"),
    ("lower(self,head)", "look down", "I look down"),
    ("raise(self,arms)", "raise your arms", "I raise my arms"),
    ("lower(self,left_arm)", "lower your left arm", "I lower my left arm"),
])
def test_the_robot_says_a_step_by_the_frame_that_fits_it_and_understands_it_back(understander, step, order, clause):
    s = P(step)
    assert person_voice("brad").order(s) == order
    assert robot_voice("brad").clause(s) == clause
    assert understander.understand(order, "brad", DialogueContext()) == s


def test_looking_up_is_inflected_like_any_verb():
    v = robot_voice("brad")
    assert v.clause(P("raise(andy,head)")) == "Andy looks up"
    assert v.gerund(P("lower(self,head)")) == "looking down"


def _lexicon(frames, params=("actor", "bodypart")):
    data = dict(shipped_lexicon().data)
    data["actions"] = {"raise": {"params": list(params), "frames": frames}}
    return Lexicon(data)


def test_a_fixed_slot_must_name_a_known_constant_of_its_role():
    with pytest.raises(ValueError, match="fixes bodypart to tail"):
        _lexicon(["look up {bodypart=tail}"])
    with pytest.raises(ValueError, match="fixes bodypart to knife"):
        _lexicon(["look up {bodypart=knife}"])
    with pytest.raises(ValueError, match="names role part"):
        _lexicon(["look up {part=head}"])


def test_an_action_with_only_fixed_frames_says_other_arguments_generically():
    lex = _lexicon(["look up {bodypart=head}"])
    v = Voice(P("self"), P("brad"), lex)
    assert v.vp(P("raise(self,head)")) == "look up"
    assert v.vp(P("raise(self,arms)")) == "do raise with myself and my arms"


def test_a_fixed_slot_survives_being_written_back_as_an_entry():
    action = shipped_lexicon().actions["raise"]
    entry = action_entry(action)
    assert "look up {bodypart=head}" in entry["frames"]
    again = _lexicon(entry["frames"]).actions["raise"]
    assert [f.fixed for f in again.frames] == [f.fixed for f in action.frames]
    assert again.frames[0].fixed == {} and {"bodypart": "head"} in [f.fixed for f in again.frames]
