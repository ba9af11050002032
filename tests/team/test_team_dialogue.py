"""A team of two Naos in one process: shared skills under concurrent change, undo across robots,
a name of no robot, and a robot whose components die."""

import threading

import pytest

from minidiarc.app.team import TeamConfig
from minidiarc.app.team_dialogue import TeamDialogue
from minidiarc.agent.terms import parse_term

NAOS = TeamConfig({"dempster": "nao", "shafer": "nao"})
LOWER = "When you do a squat make sure you lower your arms after you stand up."
STAND_FIRST = "When you do a squat make sure you stand up before you raise your arms."


@pytest.fixture
def team():
    d = TeamDialogue.open(NAOS, fresh=True, roles={"laura": "supervisor"})
    try:
        yield d
    finally:
        d.close()


def steps(team, robot, name="squat"):
    return [str(s) for s in team.script(name, robot).steps]


def test_two_speakers_changing_one_script_through_two_robots_at_once_lose_no_update(team):
    start = threading.Barrier(2)
    replies = {}

    def speak(speaker, text):
        start.wait()
        replies[speaker] = team.say(text, speaker)

    threads = [threading.Thread(target=speak, args=("brad", f"dempster, {LOWER}")),
               threading.Thread(target=speak, args=("laura", f"shafer, {STAND_FIRST}"))]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    assert replies["brad"].ok and replies["brad"].robot == "dempster", replies["brad"].text
    assert replies["laura"].ok and replies["laura"].robot == "shafer", replies["laura"].text
    for robot in ("dempster", "shafer"):        # one store: both see both changes
        got = steps(team, robot)
        assert sorted(got) == sorted(["standUp(?act)", "raise(?act,arms)", "crouch(?act)", "standUp(?act)",
                                      "lower(?act,arms)"]), got
    records = [r for r in team.history("squat") if (r.get("meta") or {}).get("speaker")]
    assert sorted(r["meta"]["speaker"] for r in records) == ["brad", "laura"]


def test_a_change_through_one_robot_is_undone_through_the_other(team):
    assert team.say(f"dempster, {LOWER}", "brad").ok
    assert "lower(?act,arms)" in steps(team, "shafer")
    r = team.say("shafer, undo that", "brad")
    assert r.ok and r.text.startswith("Shafer: "), r.text
    assert steps(team, "dempster") == ["raise(?act,arms)", "crouch(?act)", "standUp(?act)"]


def test_only_a_supervisor_changes_a_shared_skill_whichever_robot_hears_it(team):
    r = team.say(f"shafer, {LOWER}", "tyler")
    assert not r.ok and r.text.startswith("Shafer: ")
    assert "lower(?act,arms)" not in steps(team, "dempster")


def test_a_name_of_no_robot_here_changes_nothing(team):
    before = (team.history(), sorted(map(str, team.facts())))
    for text in (f"kasper, {LOWER}", "hello kasper", "Do a squat, kasper."):
        r = team.say(text, "brad")
        assert r.text == "There is no robot called Kasper here." and not r.ok
    assert team.say(LOWER, "brad", robot="kasper").text == "There is no robot called Kasper here."
    assert (team.history(), sorted(map(str, team.facts()))) == before
    assert team.current("brad") == "dempster"        # nor who brad is talking to


def test_each_speaker_keeps_talking_to_the_robot_they_last_addressed(team):
    assert team.say("shafer, raise your arms", "brad").robot == "shafer"
    assert team.say("crouch down", "tyler").robot == "dempster"
    assert team.say("lower your arms", "brad").robot == "shafer"
    assert team.holds(parse_term("crouching(dempster)")) and team.holds(parse_term("not(raised(shafer,arms))"))
    assert team.believes(parse_term("crouching(dempster)"))
    assert not team.believes(parse_term("crouching(shafer)"))


def test_a_name_said_last_addresses_unless_the_goal_takes_it_as_an_argument(team):
    assert team.say("dempster, stand up", "brad").robot == "dempster"
    r = team.say("thank you shafer", "brad")          # thank(self): the name is no part of the goal
    assert r.robot == "shafer" and r.text == "Shafer: You are welcome, Brad.", r.text
    r = team.say("dempster, do the dance with shafer", "brad")
    assert r.robot == "dempster" and "shafer" in str(r.goal), r    # dance(shafer): the name takes part


def test_a_robot_whose_components_die_is_reported_by_name_and_the_others_keep_serving(team):
    team.team.kill("shafer", "nl")
    team.team.kill("shafer", "goals")
    r = team.say("shafer, do a squat", "brad")
    assert r.text == "Shafer is not responding." and not r.ok
    r = team.say("dempster, do a squat", "brad")
    assert r.ok and r.text.startswith("Dempster: "), r.text
    assert team.holds(parse_term("raised(dempster,arms)"))


def dance():
    from minidiarc.app.transcript import load_transcript
    from pathlib import Path
    return load_transcript(Path(__file__).resolve().parents[2] / "transcripts" / "20-team-dance.yaml").scripts


def test_two_robots_each_running_a_script_with_steps_for_the_other_both_finish():
    with TeamDialogue.open(NAOS, scripts=dance(), fresh=True) as team:
        start = threading.Barrier(2)
        replies = {}

        def speak(speaker, text):
            start.wait()
            replies[speaker] = team.say(text, speaker)
        threads = [threading.Thread(target=speak, args=("brad", "shafer, do the dance with dempster")),
                   threading.Thread(target=speak, args=("tyler", "dempster, do the dance with shafer"))]
        for t in threads:
            t.start()
        for t in threads:
            t.join(120)
        assert not any(t.is_alive() for t in threads), "the two dances wait on each other"
        assert replies["brad"].ok and replies["tyler"].ok, (replies["brad"].text, replies["tyler"].text)


def test_a_shared_script_whose_teammate_is_gone_fails_naming_it(tmp_path):
    with TeamDialogue.open(NAOS, scripts=dance(), fresh=True) as team:
        team.team.kill("dempster", "body")
        r = team.say("shafer, do the dance with dempster", "brad")
        assert not r.ok and r.text.startswith("Shafer: Sorry, ") and r.text.endswith("Dempster is not responding.")
        assert team.holds(parse_term("standing(shafer)"))        # its own first step was done


def test_a_robot_whose_processes_die_is_reported_by_name():
    with TeamDialogue.open(NAOS, fresh=True, processes=True) as team:
        team.team.kill("shafer", "nl")
        assert team.say("shafer, do a squat", "brad").text == "Shafer is not responding."
        r = team.say("do a squat dempster", "brad")
        assert r.ok and r.text == "Dempster: Ok.", r.text


def test_initial_facts_naming_a_robot_are_that_robots_beliefs():
    with TeamDialogue.open(NAOS, fresh=True, facts=[parse_term("crouching(shafer)")]) as team:
        assert team.believes(parse_term("crouching(shafer)"))
        assert not team.believes(parse_term("crouching(dempster)"))
        beliefs = {r: set(map(str, team.views[r].beliefs())) for r in team.robots}
        assert "crouching(self)" in beliefs["shafer"] and "crouching(shafer)" in beliefs["dempster"]


def test_a_change_one_robot_retains_is_retained_for_the_other(team):
    r = team.say("dempster, after you do a squat successfully you are standing.", "brad")
    assert r.ok and "kept the old version" in r.text, r.text
    live = [v for v in team.views["shafer"].versions("squat") if v.live]
    assert len(live) == 2 and [str(p) for p in live[-1].script.post] == ["standing(?act)"]
    assert team.say("shafer, do a squat", "brad").ok
    assert team.believes(parse_term("standing(shafer)"))


def test_a_teammate_named_in_a_lesson_is_the_actor_of_its_next_step_not_the_listener(team):
    assert team.say("dempster, let me teach you how to dance with shafer", "brad").robot == "dempster"
    r = team.say("raise your arms shafer", "brad")
    assert (r.robot, str(r.goal)) == ("dempster", "raise(shafer,arms)")
    assert team.holds(parse_term("raised(shafer,arms)")) and not team.holds(parse_term("raised(dempster,arms)"))
    assert str(team.say("shafer crouch down", "brad").goal) == "crouch(shafer)"
    assert team.say("that is how you dance with shafer", "brad").ok
    dance = team.script("dance", "dempster")
    mate = dance.params[1].name             # the teammate's part: the second parameter
    assert len(dance.params) == 2 and steps(team, "dempster", "dance") == [f"raise(?{mate},arms)", f"crouch(?{mate})"]
    # the lesson is closed: a name addresses again
    assert team.say("shafer, lower your arms", "brad").robot == "shafer"
    assert team.holds(parse_term("not(raised(shafer,arms))"))


def test_another_speakers_lesson_does_not_capture_a_name(team):
    team.say("dempster, I will teach you how to dance with shafer", "brad")
    r = team.say("shafer, raise your arms", "tyler")
    assert r.robot == "shafer" and str(r.goal) == "raise(self,arms)"


def test_both_of_you_is_one_step_done_by_the_listener_and_its_teammate_at_once(team):
    r = team.say("shafer, both of you raise your arms", "brad")
    assert (r.robot, str(r.goal), r.ok) == ("shafer", "together(raise(self,arms),raise(dempster,arms))", True)
    assert team.holds(parse_term("raised(shafer,arms)")) and team.holds(parse_term("raised(dempster,arms)"))
    assert team.believes(parse_term("raised(dempster,arms)"))


@pytest.mark.parametrize("text, listener", [("Everyone, raise your arms.", "dempster"),  # nobody addressed: the first
                                            ("you two raise your arms", "dempster"),
                                            ("Dempster and Shafer, raise your arms!", "dempster"),  # the first named
                                            ("shafer and dempster, raise your arms", "shafer")])
def test_an_order_to_every_robot_or_to_those_named_is_done_by_each_at_once(team, text, listener):
    r = team.say(text, "brad")
    assert r.ok and str(r.goal).startswith("together(raise(self,arms),raise(") and r.robot == listener
    assert team.holds(parse_term("raised(shafer,arms)")) and team.holds(parse_term("raised(dempster,arms)"))
    first = r.robot.capitalize()
    other = "Shafer" if first == "Dempster" else "Dempster"
    assert r.text == f"{first}: Ok.\n{other}: Ok."          # each robot that acted answers


def test_an_order_to_everyone_is_answered_by_the_robot_last_addressed(team):
    assert team.say("shafer, crouch", "brad").robot == "shafer"
    r = team.say("Everyone, raise your arms.", "brad")
    assert r.ok and r.robot == "shafer" and str(r.goal) == "together(raise(self,arms),raise(dempster,arms))"


def test_can_a_robot_by_name_is_asked_of_that_robot(team):
    r = team.say("Can Dempster stand?", "brad")
    assert (r.robot, str(r.goal), r.text) == ("dempster", "knowsHow(self,standUp(self))",
                                              "Dempster: Yes, I know how to stand up.")
    assert team.say("could shafer do a squat?", "brad").robot == "shafer"


def test_names_before_an_order_that_are_not_all_robots_here_address_no_group(team):
    r = team.say("Dempster and Kasper, crouch.", "brad")
    assert not str(r.goal or "").startswith("together") and team.holds(parse_term("not(crouching(shafer))"))


def test_steps_at_once_by_the_same_robot_are_refused_and_nothing_moves(team):
    r = team.say("at the same time raise your arms and lower your arms", "brad")
    assert not r.ok and "together" not in r.text and "(" not in r.text
    assert team.holds(parse_term("not(raised(dempster,arms))"))
