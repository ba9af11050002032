"""A turn with ``reset: true`` lays the scene out again before it is said: the robot's skills stay."""

import pytest

from minidiarc.agent.errors import ScriptFileError
from minidiarc.app.dialogue import Dialogue
from minidiarc.app.transcript import load_transcript


def test_reset_is_read_and_defaults_to_false(tmp_path):
    t = tmp_path / "t.yaml"
    t.write_text("robot: pr2\nturns:\n  - say: Pick up the knife.\n  - say: Pick up the knife.\n    reset: true\n")
    turns = load_transcript(t).turns
    assert [turn.reset for turn in turns] == [False, True]


def test_a_reset_that_is_not_true_or_false_names_file_and_line(tmp_path):
    t = tmp_path / "t.yaml"
    t.write_text("robot: pr2\nturns:\n  - say: Pick up the knife.\n    reset: 3\n")
    with pytest.raises(ScriptFileError, match=r"t\.yaml:4: reset: expected true or false"):
        load_transcript(t)


def test_reset_scene_puts_things_back_and_keeps_what_was_learned():
    with Dialogue.open(robot="pr2", fresh=True) as d:
        start = d.facts()
        assert d.say("When you pass me the knife replace move the knife forward with move the knife toward me.",
                     "brad").text.startswith("Ok")
        assert d.say("Pass me the knife.", "brad").text.startswith("Ok")
        assert d.facts() != start
        d.reset_scene()
        assert d.facts() == start
        assert "moveObj(?act1,?obj,toward(?act2))" in [str(s) for s in d.script("pass").steps]
