"""The World's contracts: ground truth, scene validation, pictures, reset and determinism."""

import struct
import zlib

import pytest

from minidiarc.agent.errors import SimulationError
from minidiarc.agent.terms import parse_formula
from minidiarc.sim.outcome import Outcome
from minidiarc.sim.world import World
from sim_steps import holds, run

P = parse_formula
PASS = ("findObj(self,knife)", "graspObj(self,knife)", "moveObj(self,knife,up)",
        "moveObj(self,knife,toward(brad))", "releaseObj(self,knife)")


def test_unknown_predicate_names_it_and_the_known_ones(pr2):
    with pytest.raises(SimulationError, match=r"unknown world predicate 'flying'.*holding, on, within_reach"):
        pr2.holds(P("flying(knife)"))


def test_world_queries_must_be_ground_and_of_the_right_arity(pr2):
    with pytest.raises(SimulationError, match="ground"):
        pr2.holds(P("holding(self,?o)"))
    with pytest.raises(SimulationError, match="takes 2 argument"):
        pr2.holds(P("holding(self)"))


def test_negation_and_unknown_names(pr2):
    assert holds(pr2, "on(knife,table)") and not holds(pr2, "not(on(knife,table))")
    assert holds(pr2, "not(not(on(knife,table)))")
    assert not holds(pr2, "holding(self,unicorn)") and not holds(pr2, "on(unicorn,table)")


def test_facts_are_true_sorted_and_complete_for_the_start(pr2):
    facts = pr2.facts()
    texts = [str(f) for f in facts]
    assert texts == sorted(texts) and len(set(texts)) == len(texts)
    assert all(pr2.holds(f) for f in facts)
    for expected in ("on(knife,table)", "standing(self)", "see(self,knife)", "within_reach(knife,self)",
                     "see(self,brad)", "standing(brad)"):
        assert expected in texts
    assert not any(t.startswith("holding(") for t in texts)
    run(pr2, "graspObj(self,knife)")
    assert "holding(self,knife)" in [str(f) for f in pr2.facts()]


def test_objects_can_be_left_out_and_people_placed(pr2):
    pr2.reset(scene={"objects": ["knife", "mug"], "people": {"brad": None, "laura": [0.3, 0.8]}})
    assert set(pr2.kitchen.objects) == {"knife", "mug"}
    assert holds(pr2, "see(self,laura)") and holds(pr2, "standing(laura)")
    outcome = pr2.perform(P("findObj(self,fork)"))
    assert not outcome.ok and outcome.reason == P("not(see(self,fork))")
    outcome = pr2.perform(P("graspObj(andy,knife)"))
    assert not outcome.ok and outcome.reason == P("not(see(self,andy))")


@pytest.mark.parametrize("scene, message", [
    ({"furniture": []}, r"unknown scene key 'furniture'.*allowed keys: objects, positions, people, undetectable"),
    ({"objects": ["knife", "sword"]}, r"unknown object 'sword'.*allowed objects: knife"),
    ({"undetectable": ["sword"]}, r"'undetectable' names 'sword'"),
    ({"objects": ["mug"], "undetectable": ["knife"]}, r"'undetectable' names 'knife', which is not in the scene"),
    ({"positions": {"knife": [0.1]}}, r"'positions.knife' must be \[x, y\]"),
    ({"positions": {"knife": ["a", 0]}}, r"'positions.knife'"),
    ({"people": {"zed": None}}, r"'zed' has no default place"),
    ({"people": {"self": [0, 1]}}, r"invalid person name 'self'"),
    ({"people": {"knife": [0, 1]}}, r"'knife', which is an object"),
    ([1, 2], r"scene must be a mapping"),
])
def test_bad_scenes_are_refused_naming_the_key(pr2, scene, message):
    with pytest.raises(SimulationError, match=message):
        pr2.reset(scene=scene)


def test_unknown_robot_lists_the_known_ones():
    with pytest.raises(SimulationError, match=r"unknown robot 'r2d2'; known robots: kinova, nao, pr2"):
        World("r2d2")


def test_perform_needs_a_ground_compound(pr2):
    with pytest.raises(SimulationError, match="ground"):
        pr2.perform(P("findObj(self,?o)"))


def test_outcome_checks_itself():
    with pytest.raises(ValueError):
        Outcome(False, None, "no reason")
    with pytest.raises(ValueError):
        Outcome(True, P("not(see(self,knife))"), "")
    assert not Outcome.failure(P("not(see(self,knife))"), "x").ok


def _png_chunks(data):
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    i, chunks = 8, []
    while i < len(data):
        (n,) = struct.unpack(">I", data[i:i + 4])
        kind, body = data[i + 4:i + 8], data[i + 8:i + 8 + n]
        (crc,) = struct.unpack(">I", data[i + 8 + n:i + 12 + n])
        assert crc == zlib.crc32(kind + body) & 0xFFFFFFFF
        chunks.append((kind, body))
        i += 12 + n
    return chunks


def test_snapshot_is_a_valid_png_that_shows_something(pr2):
    data = pr2.snapshot_png(160, 120)
    chunks = _png_chunks(data)
    assert chunks[0][0] == b"IHDR" and chunks[-1][0] == b"IEND"
    width, height, depth, colour = struct.unpack(">IIBB", chunks[0][1][:10])
    assert (width, height, depth, colour) == (160, 120, 8, 2)
    raw = zlib.decompress(b"".join(body for kind, body in chunks if kind == b"IDAT"))
    assert len(raw) == height * (3 * width + 1)
    rows = [raw[r * (3 * width + 1):(r + 1) * (3 * width + 1)] for r in range(height)]
    assert all(row[0] == 0 for row in rows)
    pixels = {row[1 + 3 * x:4 + 3 * x] for row in rows for x in range(width)}
    assert len(pixels) > 200


def test_snapshot_labels_say_where_the_objects_and_people_show(pr2):
    png, where = pr2.snapshot(160, 120)
    assert png == pr2.snapshot_png(160, 120)
    seen = {w["name"]: w for w in where}
    assert {"knife", "brad"} <= set(seen)
    assert set(seen) <= set(pr2.kitchen.objects) | set(pr2.kitchen.people)
    assert all(0 <= w["x"] < 160 and 0 <= w["y"] < 120 and w["pixels"] > 0 for w in where)
    before = seen["knife"]
    run(pr2, "graspObj(self,knife)", "moveObj(self,knife,up)")
    after = {w["name"]: w for w in pr2.snapshot(160, 120)[1]}["knife"]
    assert after["y"] < before["y"]     # lifted: higher in the picture


def test_snapshot_changes_when_the_world_does(pr2):
    before = pr2.snapshot_png(96, 72)
    run(pr2, "graspObj(self,knife)", "moveObj(self,knife,up)", "moveObj(self,knife,left)")
    assert pr2.snapshot_png(96, 72) != before


def test_reset_rebuilds_the_scene_exactly(pr2):
    start, steps = pr2.poses(), pr2.steps_simulated
    run(pr2, *PASS)
    assert pr2.poses() != start and pr2.steps_simulated > steps
    pr2.reset()
    assert pr2.poses() == start and pr2.steps_simulated == steps


def test_two_fresh_worlds_end_bitwise_identical():
    ends = []
    for _ in range(2):
        with World("pr2") as world:
            run(world, *PASS)
            ends.append(world.poses())
    assert ends[0] == ends[1]
    with World("pr2") as fresh:
        start = fresh.poses()
    assert ends[0]["knife"] != start["knife"] and ends[0]["arm/link11"] != start["arm/link11"]


def test_a_pick_and_place_takes_seconds_of_simulated_time(pr2):
    """Simulated, not wall-clock time: how much faster than real time it runs is ``minidiarc bench``'s
    ``sim.rtf``."""
    steps = pr2.steps_simulated
    run(pr2, *PASS)
    assert (pr2.steps_simulated - steps) / 240.0 > 2.0


def test_objects_at_rest_sleep_until_touched(pr2):
    """Resting objects sleep (Bullet solves no contacts for them): stepping leaves them exactly where they
    lie, and a touch still moves them (the pass)."""
    lying = {name: pose for name, pose in pr2.poses().items() if name in pr2.kitchen.objects}
    pr2.physics.step(240)
    assert {name: pr2.poses()[name] for name in lying} == lying
    run(pr2, *PASS[:3])
    assert pr2.poses()["knife"] != lying["knife"]


def test_an_object_a_person_lets_go_falls_even_after_resting_in_the_hand(pr2):
    """A person's hand is static: the object it held still has gone to sleep, and letting go wakes it."""
    run(pr2, *PASS[:4], "graspObj(brad,knife)", "releaseObj(self,knife)")
    pr2.physics.step(720)                 # longer than Bullet's two seconds at rest before sleeping
    held_at = pr2.kitchen.position("knife")[2]
    run(pr2, "releaseObj(brad,knife)")
    assert pr2.kitchen.position("knife")[2] < held_at - 0.1
