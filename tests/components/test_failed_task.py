"""A failed task on the simulated pr2 leaves the body safe: the knife it could not hand over is set down
on the table, not left hanging in the air, and the goal's reply says what was put down and what the robot
still holds (for the language component to say)."""

from __future__ import annotations

from minidiarc.agent.store import copy_store, shipped_db_path
from minidiarc.app.launcher import Robot

from zoo import PAPER_MODS


def test_a_hand_over_to_someone_out_of_reach_fails_with_the_knife_put_down(tmp_path):
    scene = {"people": {"brad": None, "andy": None}}            # Andy across the table, out of the arm's reach
    with Robot.start(robot="pr2", db=copy_store(shipped_db_path(), tmp_path / "db"), scene=scene) as agent:
        assert agent.submit(PAPER_MODS["pickUp"], "brad").ok
        assert agent.submit("pickUp(self,knife)", "brad").ok and agent.believes("holding(self,knife)")
        r = agent.submit("handOver(self,andy,knife)", "brad")
        assert r.status == "failed" and r.reply["failed_step"] == "graspObj(andy,knife)", r
        assert r.reply["put_down"] == {"object": "knife", "on": "table"} and r.reply["holding"] == []
        assert agent.world("on(knife,table)") and agent.world("not(holding(self,knife))")
        assert agent.believes("not(holding(self,knife))")
        assert agent.submit("pickUp(self,knife)", "brad").ok          # and it is where it can take it again


def test_the_reply_after_a_failed_task_says_what_was_put_down_and_what_is_held():
    from minidiarc.components.nl.component import after_failure
    assert after_failure({"put_down": {"object": "knife", "on": "table"}, "holding": []}, "brad") == \
        " I put the knife down on the table."
    assert after_failure({"put_down": None, "holding": ["cup"]}, "brad") == " I am still holding the cup."
    assert after_failure({}, "brad") == ""
