"""Words the robot learns live with its skills: a new verb taught in a dialogue is stored in the script's
``say:`` and is understood and spoken after the store restarts; a script added as a file brings its words."""

from minidiarc.agent import codec
from minidiarc.components.goals.roles import Roles

from helpers import current, hear, robot, seed

SET_TABLE = """name: setTable
say: ["set {obj} on the table", "lay {obj} out"]
params: [{act: agent}, {obj: object}]
steps: ["placeOn(?act,?obj,table)"]
"""


def test_a_new_verb_survives_a_restart_and_is_spoken(bus, db_dir):
    with robot(bus, db_dir):
        reply = hear(bus, "Offer me the mug is like pass me the mug without release the mug.")
        assert reply["ok"] and reply["text"].startswith("Ok. Now I know how to offer you the mug"), reply["text"]
        assert current(bus, "offer").say == ("offer {act2} {obj}",)
    stored = codec.load(db_dir / "offer.yaml")
    assert stored.say == ("offer {act2} {obj}",)
    with robot(bus, db_dir):                       # a new language component and store: nothing in memory
        reply = hear(bus, "Offer andy the cup.", "andy")
        assert reply["goal"] == "offer(self,andy,cup)"
        said = hear(bus, "Describe how to offer me the cup.")["text"]
        assert said == "To offer you the cup, I find it, I grab it, I move it up, and I move it forward.", said
        assert hear(bus, "What can you do?")["text"].count("offer") == 1


def test_a_script_added_as_a_file_brings_its_own_words(bus, db_dir):
    seed(db_dir, SET_TABLE)
    with robot(bus, db_dir):
        assert hear(bus, "Set the plate on the table.")["goal"] == "setTable(self,plate)"
        assert hear(bus, "Lay the fork out.")["goal"] == "setTable(self,fork)"
        said = hear(bus, "Do you know how to set the cup on the table?")["text"]
        assert said == "Yes, I know how to set the cup on the table.", said


def test_a_taught_verb_is_said_back_in_its_words_not_as_a_generic_action(bus, db_dir):
    with robot(bus, db_dir, roles=Roles({"brad": "supervisor"}, "user")):
        assert hear(bus, "I will teach you how to nod.")["text"] == "Ok. Show me how to nod."
        hear(bus, "Raise your head.")
        hear(bus, "Lower your head.")
        assert hear(bus, "That is how you nod.")["text"] == "Ok. Now I know how to nod."
        assert current(bus, "nod").say == ("nod",)
    with robot(bus, db_dir, roles=Roles({"brad": "supervisor"}, "user")):
        assert hear(bus, "Nod.")["goal"] == "nod(self)"
        assert hear(bus, "Describe how to nod.")["text"] == "To nod I look up and I look down."   # the frames that fix the head


def test_a_verb_taught_in_one_sentence_is_stored_with_its_words(bus, db_dir):
    with robot(bus, db_dir):
        reply = hear(bus, "To wiggle the cup, pick it up and put it on the plate.")
        assert reply["ok"] and reply["text"] == "Ok. Now I know how to wiggle the cup.", reply["text"]
    with robot(bus, db_dir):
        assert hear(bus, "Wiggle the fork.")["goal"] == "wiggle(self,fork)"
        assert current(bus, "wiggle").say == ("wiggle {obj}",)


def test_a_speaker_nobody_listed_is_known_by_name_from_their_first_words(bus, db_dir):
    with robot(bus, db_dir):
        assert hear(bus, "Pass me the knife.", "zelda")["goal"] == "pass(self,zelda,knife)"
        reply = hear(bus, "Pass the cup to zelda.")
        assert reply["ok"] and reply["goal"] == "pass(self,zelda,cup)", reply["text"]
        assert hear(bus, "Hello.", "zelda")["text"] == "Hello, Zelda."
