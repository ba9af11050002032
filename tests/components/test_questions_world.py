"""Questions about the world answered from what the simulated robot sees, in one process: "where is the
knife?" tells what the world shows (on the table, beside what), then that the robot holds it; "is there
... on the table?" is the question without "there"."""

from minidiarc.app.launcher import Robot
from minidiarc.agent.store import copy_store, shipped_db_path


def test_where_and_is_there_are_answered_from_the_world(tmp_path):
    with Robot.start(robot="pr2", db=copy_store(shipped_db_path(), tmp_path / "db")) as agent:
        said = lambda text: agent.hear(text, "brad")["text"]
        where = said("Where is the knife?")
        assert where.startswith("The knife is on the table, ") and "right of the fork" in where, where
        assert said("Is there a knife on the table?") == "Yes."
        assert said("Is there a plate in the trash bin?") == "No."
        listed = said("Is there anything on the table?")
        assert listed.startswith("The ") and "the knife is on the table" in listed, listed
        assert said("Pick up the knife.") == "Ok."
        assert said("Where is the knife?") == "I am holding the knife."
        assert said("Is there a knife on the table?") == "No."
        assert said("Where is Andy?") == "I do not know where Andy is."
