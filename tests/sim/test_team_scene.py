"""Several bodies in one scene: each robot's view has itself as self and its teammates by name."""

import pytest

from minidiarc.agent.errors import SimulationError
from minidiarc.agent.terms import parse_term as P
from minidiarc.sim.team import TeamScene, default_places


@pytest.fixture(scope="module")
def naos():
    scene = TeamScene({"dempster": "nao", "shafer": "nao"})
    try:
        yield scene
    finally:
        scene.close()


def test_one_robot_moves_and_the_others_see_it_in_the_same_physics(naos):
    d, s = naos.view("dempster"), naos.view("shafer")
    assert d.perform(P("crouch(self)")).ok
    assert d.holds(P("crouching(self)")) and s.holds(P("crouching(dempster)"))
    assert s.holds(P("standing(self)")) and d.holds(P("standing(shafer)"))
    assert d.holds(P("see(self,shafer)")) and d.holds(P("see(brad,shafer)"))
    facts = set(map(str, s.facts()))
    assert {"crouching(dempster)", "standing(self)"} <= facts and "crouching(self)" not in facts
    assert s.perform(P("crouch(dempster)")).ok is False          # another's body is not this body's to move
    assert d.perform(P("standUp(self)")).ok and s.holds(P("standing(dempster)"))


def test_an_arm_and_a_nao_share_one_kitchen():
    scene = TeamScene({"robbie": "pr2", "dempster": "nao"})
    try:
        arm, nao = scene.view("robbie"), scene.view("dempster")
        assert arm.kitchen is nao.kitchen and arm.physics is nao.physics
        assert arm.perform(P("findObj(self,knife)")).ok and arm.perform(P("graspObj(self,knife)")).ok
        assert nao.holds(P("holding(robbie,knife)")) and not nao.holds(P("holding(self,knife)"))
        assert not nao.perform(P("graspObj(self,knife)")).ok     # a Nao has no such primitive
        with pytest.raises(SimulationError, match="no robot called kasper"):
            scene.view("kasper")
    finally:
        scene.close()


def test_robots_of_one_kind_stand_apart_by_default():
    places = default_places({"a": "nao", "b": "nao", "c": "pr2"})
    assert places["a"][1] != places["b"][1] and places["a"][0] == places["b"][0]
    assert places["c"] != places["a"]
