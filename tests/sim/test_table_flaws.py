"""The user study's two flaws come from the physics alone: the kinova's shipped scripts, expanded down to
their primitives and performed on the simulator (no agent, no bus), stack the forks and throw the cutlery
away — every run alike, with the same poses to the bit (ten runs on one world, each after a reset: a reset
that left anything behind would part the second run from the first) — and the corrected steps do neither."""

import pytest

from minidiarc.agent import codec
from minidiarc.agent.store import ScriptStore, copy_store, shipped_db_path
from minidiarc.agent.terms import Var, parse_formula, substitute
from sim_steps import holds, run

RUNS = 10
CLEAR_SCENE = {"objects": {"plate": [-0.15, 0.0], "fork": [-0.15, 0.06], "knife": [-0.15, -0.06],
                           "bread": [-0.09, 0.0], "cheese": [-0.06, 0.032], "carrot": [-0.065, -0.03],
                           "trash_bin": [-0.30, 0.36]}}


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    db = copy_store(shipped_db_path(), tmp_path_factory.mktemp("kinova") / "db", "kinova")
    with ScriptStore.open(db, writable=False) as s:
        yield s


def primitives_of(store, goal):
    """The primitive steps ``goal`` comes to, sub-scripts expanded depth first, as text."""
    script = store.lookup(goal.functor)
    if script.primitive:
        return [str(goal)]
    binding = {Var(p.name): a for p, a in zip(script.params, goal.args)}
    out = []
    for step in script.steps:
        out += primitives_of(store, substitute(step, binding))
    return out


def test_the_shipped_scripts_are_the_robots_own(store):
    assert store.lookup("setTable") is not None and store.lookup("clearPlate") is not None
    with ScriptStore.open(shipped_db_path(), writable=False) as common:
        assert common.lookup("setTable") is None        # only a kinova store has them


def test_setting_the_table_stacks_the_forks_every_time_alike(store, kinova_world):
    world = kinova_world
    steps = primitives_of(store, parse_formula("setTable(self)"))
    assert "placeOn(self,fork2,fork)" in steps
    finals = []
    for _ in range(RUNS):
        world.reset(scene={})
        run(world, *steps)
        assert holds(world, "on(fork2,fork)") and holds(world, "not(on(fork2,table))")
        assert holds(world, "left_of(fork,plate)") and holds(world, "right_of(knife,plate)")
        finals.append(world.poses())
    assert all(f == finals[0] for f in finals[1:])


def test_clearing_the_plate_throws_the_cutlery_away_every_time_alike(store, kinova_world):
    world = kinova_world
    steps = primitives_of(store, parse_formula("clearPlate(self)"))
    assert steps[1:] == ["graspObj(self,plate)", "tipInto(self,plate,trash_bin)", "placeOn(self,plate,table)"]
    finals = []
    for _ in range(RUNS):
        world.reset(scene=CLEAR_SCENE)
        run(world, *steps)
        for thing in ("fork", "knife", "bread", "cheese", "carrot"):
            assert holds(world, f"in({thing},trash_bin)"), thing
        assert holds(world, "on(plate,table)")
        finals.append(world.poses())
    assert all(f == finals[0] for f in finals[1:])


def test_the_corrected_steps_keep_the_forks_apart_and_the_cutlery_out_of_the_bin(store, kinova_world):
    world = kinova_world
    fixed_table = [s.replace("placeOn(self,fork2,fork)", "placeLeftOf(self,fork2,plate)")
                   for s in primitives_of(store, parse_formula("setTable(self)"))]
    world.reset(scene={})
    run(world, *fixed_table)
    assert holds(world, "not(on(fork2,fork))") and holds(world, "left_of(fork2,plate)")
    clear = primitives_of(store, parse_formula("clearPlate(self)"))
    world.reset(scene=CLEAR_SCENE)
    run(world, clear[0], "takeOff(self,cutlery,plate)", *clear[1:])
    assert holds(world, "on(fork,table)") and holds(world, "not(in(knife,trash_bin))")
    assert holds(world, "in(bread,trash_bin)")


def test_the_shipped_task_scripts_read_back_the_same(store):
    for name in ("setTable", "clearPlate", "emptyInto"):
        path = shipped_db_path() / "kinova" / f"{name}.yaml"
        assert codec.load(path) == store.lookup(name)
