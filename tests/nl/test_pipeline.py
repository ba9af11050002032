"""The understanding pipeline: normalize, segment, read, ground, compose; and precision first."""

import re

import pytest

from minidiarc.components.nl import parse_dialogue
from minidiarc.components.nl.normalize import Normalizer, lexicon_vocabulary
from minidiarc.components.nl.lexicon import shipped_lexicon
from minidiarc.components.nl.segment import segment

KNIFE = "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
FORK = "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
SQUAT = "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
PLATE = ("modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),"
         "step(before(emptyInto(self,plate,trash_bin))))")


@pytest.fixture(scope="module")
def normalize():
    vocab, content = lexicon_vocabulary(shipped_lexicon())
    return Normalizer(vocab, content)


@pytest.mark.parametrize("typed, read, guessed", [
    ("wen u pass the knife pls move it twords me", "when you pass the knife please move it towards me",
     {("twords", "towards")}),
    ("Pas me the fork", "pass me the fork", {("pas", "pass")}),
    ("lay the 2nd fork down by the plate, not on the other fork",
     "lay the second fork down by the plate, not on the other fork", set()),
    ("put the secnd frok left of teh plaet", "put the second fork left of the plate",
     {("secnd", "second"), ("frok", "fork"), ("plaet", "plate")}),
    ("You piled the forks up!", "you piled the forks up!", set()),          # English words stay as they are
    ("it should of moved it in stead", "it should have moved it instead", set()),
])
def test_normalizing_opens_text_speak_and_corrects_spelling_as_a_guess(normalize, typed, read, guessed):
    n = normalize(typed)
    assert n.text == read
    assert set(n.corrections) == guessed


def test_segmenting_tells_descriptions_from_instructions(normalize):
    kinds = [c.kind for c in segment(normalize("You piled the forks up! The second fork goes next to the plate. "
                                               "Thanks."), frozenset({"put"}))]
    assert kinds == ["description", "instruction", "filler"]


@pytest.mark.parametrize("robot, before, said", [
    ("pr2", "Pass me the knife.", "When you pass me the knife replace move the knife forward with move the knife toward me."),
    ("nao", "Do a squat.", "When you do a squat make sure you lower your arms after you stand up."),
    ("kinova", "Set the table.", "When you set the table put the second fork left of the plate instead of on the fork."),
])
def test_an_exact_sentence_is_done_at_once(robot, before, said):
    out = parse_dialogue([before, said], robot=robot)
    assert not out[1].startswith(("confirm:", "error:")), out


@pytest.mark.parametrize("robot, before, said, meant", [
    ("pr2", "Pass me the knife.", "Next time, when handing me the knife, bring it closer to me instead of pushing it forward.", KNIFE),
    ("pr2", "Pass me the knife.", "The robot should move the knife towards Brad rather than forwards.", KNIFE),
    ("kinova", "Set the table.", "You piled the forks up! The second fork goes next to the plate.", FORK),
    ("kinova", "Set the table.", "lay the 2nd fork down by the plate, not on the other fork", FORK),
    ("kinova", "Clear the plate.", "no no, take the silverware off the plate first, then dump it into the trash", PLATE),
    ("nao", "Do a squat.", "make sure you lower your arms after you stand up", SQUAT),
])
def test_a_reading_that_needed_a_guess_is_asked_and_yes_does_it(robot, before, said, meant):
    out = parse_dialogue([before, said, "yes"], robot=robot)
    assert out[1] == f"confirm: {meant}"
    assert out[2] == meant


def test_no_drops_the_proposal():
    out = parse_dialogue(["Pass me the knife.", "move it towards me instead of forward", "no"], robot="pr2")
    assert out[1].startswith("confirm:") and out[2] == "answer(no)"


def test_a_corrected_word_in_an_order_is_asked_about():
    assert parse_dialogue(["Pas me the fork", "yes"], robot="pr2") == ["confirm: pass(self,brad,fork)",
                                                                         "pass(self,brad,fork)"]


PARSER_TALK = re.compile(r"'[a-z]+' after '|stops too early|\b[A-Z_]{3,}\b|\?[a-z]|[a-z][A-Z]")


@pytest.mark.parametrize("said", [
    "That's not right.", "did you give it to me?", "The robot put a fork on another fork.",
    "Forks should not be on top of each other.", "no no no", "next time do better",
])
def test_a_refusal_says_what_was_understood_in_plain_english(said):
    out = parse_dialogue(["Set the table.", said], robot="kinova")[1]
    if out.startswith("error:"):
        assert not PARSER_TALK.search(out.removeprefix("error: ")), out
    else:
        assert out.startswith("confirm:"), out          # never a change done on a guess
