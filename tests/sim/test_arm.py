"""The pr2's primitives, each checked by what physically happened."""

import math

import pytest

from minidiarc.agent.terms import parse_formula
from sim_steps import holds, run

P = parse_formula


def xyz(world, name):
    return world.kitchen.position(name)


def test_find_reports_the_knife_without_moving_anything(pr2):
    before = pr2.poses()
    outcome = pr2.perform(P("findObj(self,knife)"))
    assert outcome.ok and outcome.reason is None
    assert "knife" in outcome.message
    assert pr2.poses() == before


def test_grasp_holds_the_knife_between_both_fingers(pr2):
    assert not holds(pr2, "holding(self,knife)")
    run(pr2, "graspObj(self,knife)")
    assert holds(pr2, "holding(self,knife)")
    c, arm, knife = pr2.physics.client, pr2.body.arm, pr2.kitchen.objects["knife"]
    assert c.getContactPoints(arm, knife, 9, -1) and c.getContactPoints(arm, knife, 10, -1)


def test_move_up_lifts_the_knife(pr2):
    run(pr2, "graspObj(self,knife)")
    z0 = xyz(pr2, "knife")[2]
    run(pr2, "moveObj(self,knife,up)")
    assert xyz(pr2, "knife")[2] - z0 > 0.15
    assert not holds(pr2, "on(knife,table)")


@pytest.mark.parametrize("direction, axis, sign", [("forward", 0, 1), ("left", 1, 1), ("right", 1, -1),
                                                   ("down", 2, -1)])
def test_move_goes_the_named_way_in_the_robot_frame(pr2, direction, axis, sign):
    run(pr2, "graspObj(self,knife)", "moveObj(self,knife,up)")
    before = xyz(pr2, "knife")
    run(pr2, f"moveObj(self,knife,{direction})")
    after = xyz(pr2, "knife")
    moved = [a - b for a, b in zip(after, before)]
    assert sign * moved[axis] > 0.10
    assert all(abs(m) < 0.03 for i, m in enumerate(moved) if i != axis)


def test_release_drops_the_knife_onto_the_table_where_it_rests(pr2):
    run(pr2, "graspObj(self,knife)", "moveObj(self,knife,up)", "releaseObj(self,knife)")
    assert holds(pr2, "on(knife,table)") and holds(pr2, "not(holding(self,knife))")
    lin, ang = pr2.physics.client.getBaseVelocity(pr2.kitchen.objects["knife"])
    assert math.hypot(*lin) < 0.01
    assert abs(xyz(pr2, "knife")[2] - 0.64) < 0.005


def test_place_on_puts_the_fork_on_the_plate(pr2):
    assert not holds(pr2, "on(fork,plate)")
    run(pr2, "graspObj(self,fork)", "moveObj(self,fork,up)", "placeOn(self,fork,plate)")
    assert holds(pr2, "on(fork,plate)") and not holds(pr2, "on(fork,table)")


def test_place_on_the_trash_bin(pr2):
    run(pr2, "graspObj(self,spoon)", "placeOn(self,spoon,trash_bin)")
    assert holds(pr2, "on(spoon,trash_bin)")


def test_locate_finds_people_in_the_scene_only(pr2):
    assert "brad" in run(pr2, "locate(self,brad)")[0].message
    outcome = pr2.perform(P("locate(self,laura)"))
    assert not outcome.ok and outcome.reason == P("not(see(self,laura))")


@pytest.mark.parametrize("step", ["releaseObj(self,knife)", "moveObj(self,knife,up)", "placeOn(self,knife,plate)"])
def test_steps_on_an_object_not_held_fail_with_not_holding(pr2, step):
    outcome = pr2.perform(P(step))
    assert not outcome.ok and outcome.reason == P("not(holding(self,knife))")


def test_a_knife_out_of_reach_cannot_be_grasped(pr2):
    pr2.reset(scene={"positions": {"knife": [0.6, 0.0]}})
    assert holds(pr2, "not(within_reach(knife,self))")
    outcome = pr2.perform(P("graspObj(self,knife)"))
    assert not outcome.ok and outcome.reason == P("not(within_reach(knife,self))")
    assert not holds(pr2, "holding(self,knife)")


def test_a_plate_too_wide_for_the_gripper_is_held_by_its_rim(pr2):
    run(pr2, "graspObj(self,plate)")
    assert holds(pr2, "holding(self,plate)")
    run(pr2, "moveObj(self,plate,up)")
    assert holds(pr2, "not(on(plate,table))") and holds(pr2, "holding(self,plate)")
    run(pr2, "releaseObj(self,plate)")
    assert holds(pr2, "on(plate,table)") and holds(pr2, "not(holding(self,plate))")


def test_grasping_with_a_full_hand_fails(pr2):
    run(pr2, "graspObj(self,knife)")
    outcome = pr2.perform(P("graspObj(self,fork)"))
    assert not outcome.ok and outcome.reason == P("holding(self,knife)")


def test_primitives_the_arm_lacks_fail_with_a_reason_and_do_not_raise(pr2):
    assert pr2.primitives == {"findObj", "graspObj", "moveObj", "releaseObj", "placeOn", "locate"}
    outcome = pr2.perform(P("crouch(self)"))
    assert not outcome.ok and outcome.reason == P("not(capable(self,crouch))")
    outcome = pr2.perform(P("moveObj(self,knife)"))
    assert not outcome.ok and outcome.reason == P("not(capable(self,moveObj))")
    outcome = pr2.perform(P("moveObj(brad,knife,up)"))
    assert not outcome.ok and outcome.reason == P("not(capable(brad,moveObj))")


def test_an_unknown_direction_fails(pr2):
    run(pr2, "graspObj(self,knife)")
    outcome = pr2.perform(P("moveObj(self,knife,sideways)"))
    assert not outcome.ok and outcome.reason == P("not(capable(self,moveObj(self,knife,sideways)))")


def test_toward_an_object_brings_the_held_one_over_it(pr2):
    run(pr2, "graspObj(self,fork)", "moveObj(self,fork,up)", "moveObj(self,fork,toward(plate))",
        "releaseObj(self,fork)")
    assert holds(pr2, "on(fork,plate)")


def test_a_person_step_with_the_wrong_arguments_fails_without_raising(pr2):
    for step in ("graspObj(brad)", "graspObj(brad,knife,fork)"):
        outcome = pr2.perform(P(step))
        assert not outcome.ok and outcome.reason == P("not(capable(brad,graspObj))"), step
    outcome = pr2.perform(P("releaseObj(brad,knife)"))
    assert not outcome.ok and outcome.reason == P("not(holding(brad,knife))")
