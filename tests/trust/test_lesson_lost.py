"""A lesson the goal manager loses (it crashed and came back) leaves nothing stored; the teacher's next
utterance is treated normally and the robot says the lesson was dropped."""

import time

from minidiarc.components.actiondb import ActionDB
from minidiarc.components.goals import GoalManager
from minidiarc.components.modifier import Modifier
from minidiarc.components.nl.component import Language
from minidiarc.components.sequencer import Sequencer

from minidiarc.sim.scripted import ScriptedBody

from helpers import ask, current, hear


def test_a_goal_manager_restarted_mid_lesson_is_told_and_nothing_is_stored(bus, db_dir):
    goals = GoalManager()
    parts = [ActionDB(db_dir), Modifier(), goals, Sequencer(), ScriptedBody(), Language()]
    started = []
    try:
        for c in parts:
            c.start(bus)
            started.append(c)
        while not ask(bus, "actiondb", "primitives").body["performable"]:
            time.sleep(0.01)
        assert hear(bus, "I will teach you how to nod.")["text"] == "Ok. Show me how to nod."
        assert hear(bus, "Raise your head.")["text"] == "Ok."
        goals.stop()                                   # the goal manager goes, and a new one comes
        started.remove(goals)
        fresh = GoalManager()
        fresh.start(bus)
        started.append(fresh)
        reply = hear(bus, "Lower your head.")
        assert reply["ok"] and reply["text"] == ("I dropped the lesson on how to nod, because my goal manager "
                                                 "was restarted; none of it was stored. Ok."), reply["text"]
        assert hear(bus, "That is how you nod.")["text"].startswith("I was not learning anything")
        assert current(bus, "nod") is None
    finally:
        for c in reversed(started):
            c.stop()
