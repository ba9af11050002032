"""The words of the user study's two tasks: corrections a participant might write, objects said together,
and "instead of" followed by the part of a step that differs."""

import pytest

from minidiarc.agent.errors import NotUnderstoodError
from minidiarc.components.nl import Understander

SET_CHANGE = "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
CLEAR_CHANGE = ("modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),"
                "step(before(emptyInto(self,plate,trash_bin))))")


@pytest.fixture(scope="module")
def u():
    return Understander()


SET_WORDINGS = [
    "When you set the table put the second fork left of the plate instead of on the fork.",
    "When you set the table, replace put the second fork on the fork with put the second fork to the left of "
    "the plate.",
    "When you set the table place the second fork to the left of the plate rather than on top of the fork.",
    "Instead of putting the second fork on the fork, put it to the left of the plate when you set the table.",
    "When you lay the table put the other fork on the left of the plate instead of putting the other fork "
    "on top of the fork.",
]
CLEAR_WORDINGS = [
    "When you clear the plate take the fork and the knife off the plate before you empty it into the trash.",
    "When you clear the plate make sure you take the silverware off the plate before you tip it into the trash can.",
    "Take the cutlery off the plate before you dump the plate in the garbage when you clear the plate.",
    "When you clear the plate, before you empty the plate into the bin, take the knife and fork off the plate.",
    "When you clean the plate you should take the fork and knife off of the plate before you empty it in the trash.",
]


@pytest.mark.parametrize("text, change", [(t, SET_CHANGE) for t in SET_WORDINGS]
                         + [(t, CLEAR_CHANGE) for t in CLEAR_WORDINGS])
def test_each_wording_of_a_correction_is_the_same_change(u, text, change):
    assert str(u.understand(text, "brad")) == change


@pytest.mark.parametrize("text, goal", [
    ("Take the knife, the fork and the spoon off the plate.", "takeOff(self,cutlery,plate)"),
    ("Take the knife, the fork, and the spoon off the plate.", "takeOff(self,cutlery,plate)"),
    ("Put the second fork to the right of the knife.", "placeRightOf(self,fork2,knife)"),
    ("Is the knife in the trash?", "queryState(self,in(knife,trash_bin))"),
])
def test_commands_and_questions(u, text, goal):
    assert str(u.understand(text, "brad")) == goal


def test_a_comma_alone_ends_a_clause_not_a_list(u):
    assert str(u.understand("before you hand me the knife, the knife must be within reach of you", "brad")) == \
        "modifyAction(handOver(self,brad,knife),insert(within_reach(knife,self)),pre-condition())"


@pytest.mark.parametrize("text", ["Take the knife and the knife off the plate.",     # one object twice
                                  "Take the knife and the mug off the plate."])      # no group holds both
def test_objects_no_group_holds_stay_apart_and_are_not_understood(u, text):
    with pytest.raises(NotUnderstoodError, match="and"):
        u.understand(text, "brad")


def test_instead_of_what_no_step_says_is_refused(u):
    with pytest.raises(NotUnderstoodError, match="instead of"):
        u.understand("When you set the table put the second fork left of the plate instead of under the fork.", "brad")
