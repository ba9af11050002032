"""Who may change skills: only a supervisor may modify, teach, undo or use an old version; anyone else is
refused politely and nothing changes. Roles come from the robot configuration and can be overridden."""

from __future__ import annotations

import pytest

from minidiarc.app.dialogue import Dialogue
from minidiarc.agent.errors import MessageError
from minidiarc.app.launcher import initial_roles
from minidiarc.agent.terms import parse_term as P
from minidiarc.components.goals.roles import SUPERVISOR, Roles
from minidiarc.components.nl.generation import explain

from helpers import current, hear, history, robot, submit

REFUSAL = "Sorry, Andy, only a supervisor can change how I do things."
ROLES = Roles({"Brad": SUPERVISOR})


def test_roles_values():
    assert ROLES.role("brad") == ROLES.role("BRAD") == SUPERVISOR and ROLES.role("andy") == "user"
    assert ROLES.may_change("Brad") and not ROLES.may_change("andy") and not ROLES.may_change("")
    assert Roles.open().may_change("anyone")
    assert ROLES.with_overrides({"andy": SUPERVISOR}).may_change("andy") and not ROLES.may_change("andy")
    assert Roles.from_config(ROLES.to_config()) == ROLES and Roles.from_config(None) == Roles.open()
    with pytest.raises(MessageError, match="role"):
        Roles({"andy": "super visor"})
    with pytest.raises(MessageError, match="default_role"):
        Roles({}, "")


def test_the_robot_configuration_names_the_supervisor_and_a_transcript_can_override():
    assert initial_roles("pr2") == {"assigned": {"brad": SUPERVISOR}, "default": "user"}
    assert initial_roles("nao", {"andy": SUPERVISOR})["assigned"] == {"brad": SUPERVISOR, "andy": SUPERVISOR}
    assert initial_roles("pr2", {"brad": "user"})["assigned"] == {"brad": "user"}


@pytest.mark.parametrize("goal", [
    "modifyAction(pass(self,andy,knife),remove(moveObj(self,knife,up)),step())",
    "learnAction(self,fetch(self,knife),steps(findObj(self,knife)))",
    "undo(self)", "undo(self,pass)", "useOldVersion(self,pass)",
])
def test_admin_goals_from_a_speaker_without_the_role_are_refused_and_change_nothing(bus, db_dir, goal):
    with robot(bus, db_dir, roles=ROLES):
        assert submit(bus, "modifyAction(pass(self,brad,knife),remove(moveObj(self,knife,up)),step())").ok
        pass1, records = current(bus, "pass"), history(bus)
        r = submit(bus, goal, speaker="andy")
        assert r.status == "failed" and r.justification == P(f"cannot({goal},because(not(hasRole(andy,supervisor))))")
        assert r.reply["role"] == "user"
        assert current(bus, "pass") == pass1 and history(bus) == records and current(bus, "fetch") is None


def test_a_refusal_in_english_and_asking_is_for_everyone(bus, db_dir):
    with robot(bus, db_dir, roles=ROLES) as body:
        said = hear(bus, "When you pass me the knife replace move the knife forward with move the knife toward me.",
                    speaker="andy")
        assert said["text"] == REFUSAL and not said["ok"]
        assert hear(bus, "Describe how to pass me the knife.", speaker="andy")["text"].startswith("To pass you the knife,")
        assert hear(bus, "Pass me the knife.", speaker="andy")["ok"] and body.performed
        assert hear(bus, "When you pass me the knife replace move the knife forward with move the knife toward me.",
                    speaker="brad")["ok"]
    assert explain(P("cannot(undo(self),because(not(hasRole(andy,supervisor))))"), "andy") == REFUSAL


def test_a_role_given_at_start_up_lets_that_speaker_change_skills(tmp_path):
    with Dialogue.open(robot="pr2", fresh=True, roles={"andy": SUPERVISOR, "brad": "user"}) as d:
        assert d.say("When you pass me the knife replace move the knife forward with move the knife toward me.",
                     "andy").text.startswith("Ok. When I pass you the knife")
        assert d.say("Undo that.", "brad").text == "Sorry, Brad, only a supervisor can change how I do things."
        assert d.script("pass").steps[3] == P("moveObj(?act1,?obj,toward(?act2))")
        assert [v.speaker for v in d.versions("pass")] == ["", "andy"]


def test_a_goal_manager_built_from_a_configuration_without_roles_reads_the_robots():
    from minidiarc.app.launcher import build_component
    goals = build_component("goals", {"robot": "nao", "facts": []})
    assert goals.roles.may_change("brad") and not goals.roles.may_change("andy")
    goals = build_component("goals", {"robot": "nao", "roles": {"assigned": {"andy": SUPERVISOR}, "default": "user"}})
    assert goals.roles.may_change("andy") and not goals.roles.may_change("brad")


def test_the_goal_manager_says_what_role_a_speaker_has(bus, db_dir):
    with robot(bus, db_dir, roles=ROLES):
        assert bus.request("goals/rpc", "role", {"speaker": "BRAD"}).body == {
            "speaker": "brad", "role": SUPERVISOR, "may_change": True}
        assert bus.request("goals/rpc", "role", {"speaker": "andy"}).body == {
            "speaker": "andy", "role": "user", "may_change": False}
