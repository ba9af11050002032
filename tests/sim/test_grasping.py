"""Grasping from wherever an object rests within reach, per arm robot, measured over seeded random places
(the sweeps of :mod:`minidiarc.bench.grasping`; the bench runs them ten times larger).

Each pick-up is real physics: the scene is built with the object where it was drawn, and the robot finds,
grasps and lifts it. What the world says is out of reach must be refused as such, the arm unmoved."""

import pytest

from minidiarc.bench import grasping
from minidiarc.sim.world import World

RATE = 0.99


def _report(trials):
    return "\n".join(str(t) for t in trials if not t.ok)


@pytest.mark.parametrize("robot", grasping.ROBOTS)
def test_an_object_is_picked_up_wherever_it_rests_within_reach(robot):
    with World(robot) as world:
        trials = grasping.placed(world, 14, seed=0)
    tried = [t for t in trials if t.reachable]
    assert len(tried) >= 8, "the sweep should mostly draw places within reach"
    assert grasping.rate(trials) >= RATE, _report(trials)
    assert all(t.ok for t in trials if not t.reachable), _report(trials)


@pytest.mark.parametrize("robot", grasping.ROBOTS)
def test_an_object_is_picked_up_again_where_the_last_task_left_it(robot):
    with World(robot) as world:
        trials = grasping.again(world, 7, seed=0)
    assert grasping.rate(trials) >= RATE, _report(trials)


def test_within_reach_is_where_the_hand_gets_down_to(pr2):
    """Beside the robot's base the arm cannot bring its gripper down pointing down: the world says the
    knife there is out of reach, and the grasp is refused with that reason."""
    pr2.reset({"objects": {"knife": [-0.45, 0.0, 1.57]}, "people": {"brad": None}})   # 0.20 m from the base
    trial = grasping.pick_up(pr2, "knife")
    assert not trial.reachable and trial.ok, trial
