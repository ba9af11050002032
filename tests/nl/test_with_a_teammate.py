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


def test_steps_said_to_be_done_at_the_same_time_are_one_together_step():
    assert parse_lines(["at the same time, raise your arms and shafer raise your arms",
                        "simultaneously crouch down, and dempster, stand up",
                        "at once raise your arms and have andy lower your arms"]) == \
        ["together(raise(self,arms),raise(shafer,arms))", "together(crouch(self),standUp(dempster))",
         "together(raise(self,arms),lower(andy,arms))"]


def test_a_together_step_is_said_back_in_words():
    from minidiarc.agent.script import ActionScript, Param
    from minidiarc.agent.terms import parse_term
    from minidiarc.components.nl import describe
    cheer = ActionScript(name="cheer", params=(Param("a1", "agent"), Param("a2", "agent")),
                         steps=(parse_term("together(raise(?a1,arms),raise(?a2,arms))"), parse_term("crouch(?a2)")))
    said = describe(cheer, parse_term("cheer(self,shafer)"), "brad")
    assert "at the same time I raise my arms and Shafer raises" in said and said.endswith("then Shafer crouches down.")
    assert "together" not in said and "?" not in said
