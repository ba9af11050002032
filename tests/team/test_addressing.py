"""Who an utterance to a team is for (pure text: no robot needed)."""

import pytest

from minidiarc.app.addressing import address

TEAM = ("dempster", "shafer")


@pytest.mark.parametrize("text, robot, rest", [
    ("shafer, do a squat", "shafer", "do a squat"),
    ("Shafer: do a squat.", "shafer", "do a squat."),
    ("Shafer do a squat", "shafer", "do a squat"),
    ("do a squat shafer", "shafer", "do a squat"),
    ("Do a squat, Dempster!", "dempster", "Do a squat!"),
    ("do a squat", None, "do a squat"),
    ("dance with shafer", "shafer", "dance with"),     # a trailing name: the caller asks its language component
])
def test_a_name_at_the_start_or_end_addresses(text, robot, rest):
    a = address(text, TEAM)
    assert (a.robot, a.text, a.greeting, a.unknown) == (robot, rest, False, None)


def test_a_trailing_name_without_a_comma_may_be_an_argument():
    assert address("do the dance with shafer", TEAM).trailing
    assert not address("do the dance, shafer", TEAM).trailing
    assert not address("shafer, do the dance with dempster", TEAM).trailing


@pytest.mark.parametrize("text, robot", [("hello shafer", "shafer"), ("Hi, Dempster!", "dempster"),
                                         ("hello", None), ("good morning shafer", "shafer"),
                                         ("hello there", None), ("hey everyone", None)])
def test_greetings(text, robot):
    a = address(text, TEAM)
    assert a.greeting and a.robot == robot and a.unknown is None and a.text == ""


@pytest.mark.parametrize("text, name, rest", [("hello kasper", "kasper", ""), ("Kasper, do a squat", "kasper", "do a squat"),
                                              ("do a squat, kasper", "kasper", "do a squat")])
def test_a_name_of_no_robot_here_is_reported(text, name, rest):
    a = address(text, TEAM)
    assert a.robot is None and a.unknown == name and a.text == rest
