"""'<verb> with <someone>' as a new action's frame: taught, said back, and understood with any name."""

import pytest

from minidiarc.components.nl import parse_lines


@pytest.mark.parametrize("verb", ["dance", "juggle", "waltz"])
@pytest.mark.parametrize("mate,other", [("shafer", "dempster"), ("dempster", "andy")])
def test_a_new_verb_with_a_robot_is_a_two_place_action(verb, mate, other):
    out = parse_lines([f"I will teach you how to {verb} with {mate}", f"let me teach you how to {verb} with {mate}",
                       f"that is how you {verb} with {mate}", f"{verb} with {other}"])
    assert out == [f"beginLearning(self,{verb}(self,{mate}))", f"beginLearning(self,{verb}(self,{mate}))",
                   f"endLearning(self,{verb}(self,{mate}))", f"{verb}(self,{other})"]


def test_with_before_no_person_keeps_its_old_meaning():
    out = parse_lines(["raise your arms with shafer", "when you do a squat replace raise your arms with crouch"])
    assert out[0].startswith("error: ")
    assert out[1] == "modifyAction(squat(self),replace(crouch(self),raise(self,arms)),step())"


def test_a_teammates_step_said_with_have_names_it_as_actor():
    assert parse_lines(["have shafer then lower your arms", "then have dempster raise your arms"]) == \
        ["lower(shafer,arms)", "raise(dempster,arms)"]
