"""The kinova's table primitives, each checked by what physically happened, and the ground truth they rest on."""

import math

import pytest

from minidiarc.agent.terms import parse_formula
from sim_steps import holds, run

P = parse_formula

#: the clearing-the-plate scene of transcripts/11: the fork and the knife on the plate among leftovers
ON_THE_PLATE = {"objects": {"plate": [-0.15, 0.0], "fork": [-0.15, 0.06], "knife": [-0.15, -0.06],
                            "bread": [-0.09, 0.0], "cheese": [-0.06, 0.032], "carrot": [-0.065, -0.03],
                            "trash_bin": [-0.30, 0.36]}}
LEFTOVERS = ("bread", "cheese", "carrot")


@pytest.fixture
def plate_scene(kinova_world):
    kinova_world.reset(scene=ON_THE_PLATE)
    return kinova_world


def edge(world, name, axis, high):
    lo, hi = world.physics.client.getAABB(world.kitchen.objects[name])
    return (hi if high else lo)[axis]


def test_the_scene_is_built_resting_where_it_was_put(kinova, plate_scene):
    for thing in ("fork", "knife") + LEFTOVERS:
        assert holds(plate_scene, f"on({thing},plate)"), thing
    assert holds(plate_scene, "on(plate,table)")


def test_the_plate_is_grasped_by_its_rim_with_a_finger_on_each_side_of_the_wall(plate_scene):
    run(plate_scene, "graspObj(self,plate)")
    c, arm, plate = plate_scene.physics.client, plate_scene.body.arm, plate_scene.kitchen.objects["plate"]
    assert holds(plate_scene, "holding(self,plate)")
    assert c.getContactPoints(arm, plate, 9, -1) and c.getContactPoints(arm, plate, 10, -1)
    z0 = plate_scene.kitchen.position("plate")[2]
    run(plate_scene, "moveObj(self,plate,up)")
    assert plate_scene.kitchen.position("plate")[2] - z0 > 0.15
    assert all(holds(plate_scene, f"on({t},plate)") for t in LEFTOVERS + ("fork", "knife"))  # carried along


def test_place_left_of_puts_the_fork_past_the_plates_edge_on_the_table(kinova):
    run(kinova, "graspObj(self,fork)", "moveObj(self,fork,up)", "placeLeftOf(self,fork,plate)")
    assert holds(kinova, "left_of(fork,plate)") and holds(kinova, "on(fork,table)")
    assert holds(kinova, "not(right_of(fork,plate))") and holds(kinova, "not(holding(self,fork))")
    assert edge(kinova, "fork", 1, False) > edge(kinova, "plate", 1, True)      # left is +y for this robot


def test_place_right_of_puts_the_knife_on_the_other_side(kinova):
    run(kinova, "graspObj(self,knife)", "moveObj(self,knife,up)", "placeRightOf(self,knife,plate)")
    assert holds(kinova, "right_of(knife,plate)") and holds(kinova, "not(left_of(knife,plate))")
    assert edge(kinova, "knife", 1, True) < edge(kinova, "plate", 1, False)


def test_a_second_fork_put_left_of_the_plate_lies_beside_the_first_not_on_it(kinova):
    run(kinova, "graspObj(self,fork)", "moveObj(self,fork,up)", "placeLeftOf(self,fork,plate)",
        "graspObj(self,fork2)", "moveObj(self,fork2,up)", "placeLeftOf(self,fork2,plate)")
    assert holds(kinova, "not(on(fork2,fork))") and holds(kinova, "on(fork2,table)")
    assert holds(kinova, "left_of(fork2,plate)") and holds(kinova, "left_of(fork,plate)")
    assert edge(kinova, "fork2", 1, False) > edge(kinova, "fork", 1, True)      # farther out, clear of it


def test_a_fork_put_on_the_fork_lands_on_top_of_it(kinova):
    run(kinova, "graspObj(self,fork)", "moveObj(self,fork,up)", "placeLeftOf(self,fork,plate)",
        "graspObj(self,fork2)", "moveObj(self,fork2,up)", "placeOn(self,fork2,fork)")
    assert holds(kinova, "on(fork2,fork)") and holds(kinova, "not(on(fork2,table))")
    assert kinova.kitchen.position("fork2")[2] - kinova.kitchen.position("fork")[2] > 0.02


def test_take_off_the_cutlery_puts_each_piece_down_beside_the_plate_and_leaves_the_food(plate_scene):
    outcome = run(plate_scene, "takeOff(self,cutlery,plate)")[0]
    assert "fork" in outcome.message and "knife" in outcome.message
    for piece in ("fork", "knife"):
        assert holds(plate_scene, f"on({piece},table)") and holds(plate_scene, f"not(on({piece},plate))")
    assert all(holds(plate_scene, f"on({t},plate)") for t in LEFTOVERS)
    assert holds(plate_scene, "not(holding(self,fork))") and holds(plate_scene, "not(holding(self,knife))")


def test_take_off_what_is_not_there_moves_nothing(kinova):
    before = kinova.poses()
    outcome = run(kinova, "takeOff(self,cutlery,plate)")[0]
    assert "nothing" in outcome.message
    assert {k: v for k, v in kinova.poses().items() if not k.startswith("arm/")} == \
           {k: v for k, v in before.items() if not k.startswith("arm/")}


def test_tipping_the_plate_over_the_bin_empties_everything_on_it_into_the_bin(plate_scene):
    start = plate_scene.kitchen.position("plate")
    run(plate_scene, "graspObj(self,plate)", "tipInto(self,plate,trash_bin)")
    for thing in ("fork", "knife") + LEFTOVERS:
        assert holds(plate_scene, f"in({thing},trash_bin)"), thing
        assert holds(plate_scene, f"not(on({thing},plate))"), thing
    assert holds(plate_scene, "holding(self,plate)")
    now = plate_scene.kitchen.position("plate")
    assert math.dist(now[:2], start[:2]) < 0.05            # brought back over where it was taken from
    run(plate_scene, "placeOn(self,plate,table)")
    assert holds(plate_scene, "on(plate,table)")


@pytest.mark.parametrize("step, reason", [
    ("tipInto(self,plate,trash_bin)", "not(holding(self,plate))"),
    ("placeLeftOf(self,fork,plate)", "not(holding(self,fork))"),
    ("takeOff(self,cutlery,mug)", "not(see(self,mug))"),
])
def test_steps_that_cannot_be_done_say_why(kinova, step, reason):
    outcome = kinova.perform(P(step))
    assert not outcome.ok and outcome.reason == P(reason)


def test_take_off_with_a_full_hand_fails_naming_what_is_held(plate_scene):
    run(plate_scene, "graspObj(self,plate)")
    outcome = plate_scene.perform(P("takeOff(self,cutlery,plate)"))
    assert not outcome.ok and outcome.reason == P("holding(self,plate)")


def test_the_relations_are_read_from_where_things_are(kinova):
    kinova.reset(scene={"objects": {"plate": [-0.15, 0.0], "fork": [-0.15, 0.17], "knife": [-0.15, -0.17],
                                    "trash_bin": [-0.30, 0.36], "spoon": [-0.30, 0.36]}})   # built in the bin
    assert holds(kinova, "left_of(fork,plate)") and holds(kinova, "right_of(knife,plate)")
    assert holds(kinova, "not(left_of(knife,plate))") and holds(kinova, "not(right_of(fork,plate))")
    assert holds(kinova, "in(spoon,trash_bin)") and holds(kinova, "not(in(fork,trash_bin))")
    facts = {str(f) for f in kinova.facts()}
    assert {"left_of(fork,plate)", "right_of(knife,plate)", "in(spoon,trash_bin)"} <= facts
    assert "left_of(plate,fork)" not in facts and "right_of(plate,fork)" in facts
