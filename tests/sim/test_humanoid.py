"""The nao's primitives: joint angles and body height after each, and the paper's squat."""

import math

import pytest

from minidiarc.agent.terms import parse_formula
from sim_steps import holds, run

P = parse_formula


def shoulders(world):
    return world.body.angle("left_shoulder"), world.body.angle("right_shoulder")


def test_the_nao_starts_standing_with_its_arms_down(nao):
    assert holds(nao, "standing(self)") and holds(nao, "not(crouching(self))")
    assert all(abs(a) < 0.05 for a in shoulders(nao))
    assert holds(nao, "not(raised(self,arms))")


def test_raise_arms_turns_both_shoulders_forward(nao):
    run(nao, "raise(self,arms)")
    assert all(abs(a - math.pi / 2) < 0.1 for a in shoulders(nao))
    assert holds(nao, "raised(self,arms)") and holds(nao, "raised(self,left_arm)")


def test_lower_arms_brings_them_back_down(nao):
    run(nao, "raise(self,arms)", "lower(self,arms)")
    assert all(abs(a) < 0.1 for a in shoulders(nao))
    assert holds(nao, "not(raised(self,arms))") and holds(nao, "not(raised(self,right_arm))")


def test_one_arm_at_a_time(nao):
    run(nao, "raise(self,right_arm)")
    left, right = shoulders(nao)
    assert right > 1.4 and abs(left) < 0.1
    assert holds(nao, "raised(self,right_arm)") and holds(nao, "not(raised(self,arms))")


def face(world):
    """Where the head's face points: the height of a point 0.1 m ahead of the head, from its link pose."""
    c = world.physics.client
    state = c.getLinkState(world.body.body, world.body.joints["neck"], computeForwardKinematics=True)
    ahead, _ = c.multiplyTransforms(state[4], state[5], [0.1, 0, 0.05], [0, 0, 0, 1])
    return ahead[2] - state[4][2]


def test_the_nao_starts_looking_ahead(nao):
    assert abs(nao.body.angle("neck")) < 0.05 and abs(face(nao) - 0.05) < 0.01
    assert holds(nao, "not(raised(self,head))")


def test_raising_the_head_tilts_it_up_and_lowering_it_tilts_it_down(nao):
    level = face(nao)
    run(nao, "raise(self,head)")
    assert nao.body.angle("neck") > 0.4 and face(nao) - level > 0.03
    assert holds(nao, "raised(self,head)") and holds(nao, "not(raised(self,arms))")
    assert raised_facts(nao) == ["raised(self,head)"]
    run(nao, "lower(self,head)")
    assert nao.body.angle("neck") < -0.3 and level - face(nao) > 0.03
    assert holds(nao, "not(raised(self,head))") and raised_facts(nao) == []
    assert holds(nao, "standing(self)"), "nodding does not topple the nao"


def raised_facts(world):
    return [str(f) for f in world.facts() if f.functor == "raised"]


def test_crouch_bends_the_knees_and_lowers_the_body(nao):
    height = nao.body.pelvis_height()
    run(nao, "crouch(self)")
    assert min(nao.body.knees()) > 1.3
    assert height - nao.body.pelvis_height() > 0.04
    assert holds(nao, "crouching(self)") and holds(nao, "not(standing(self))")
    feet = nao.physics.client.getContactPoints(nao.body.body, nao.kitchen.floor)
    assert feet, "the feet stay on the floor while crouching"


def test_stand_up_straightens_the_legs(nao):
    run(nao, "crouch(self)")
    low = nao.body.pelvis_height()
    run(nao, "standUp(self)")
    assert max(nao.body.knees()) < 0.1 and nao.body.pelvis_height() - low > 0.04
    assert holds(nao, "standing(self)") and holds(nao, "not(crouching(self))")


def test_the_squat_as_taught_leaves_the_arms_up_and_as_repaired_lowers_them(nao):
    run(nao, "raise(self,arms)", "crouch(self)", "standUp(self)")
    assert holds(nao, "standing(self)") and holds(nao, "raised(self,arms)")
    run(nao, "lower(self,arms)")
    assert holds(nao, "standing(self)") and holds(nao, "not(raised(self,arms))")


def test_legs_cannot_be_raised_and_the_nao_does_not_fall(nao):
    before = nao.poses()
    outcome = nao.perform(P("raise(self,legs)"))
    assert not outcome.ok and outcome.reason == P("not(capable(self,raise(self,legs)))")
    assert holds(nao, "standing(self)")
    assert nao.poses()["nao/pelvis"] == before["nao/pelvis"]


@pytest.mark.parametrize("step", ["findObj(self,knife)", "graspObj(self,knife)", "moveObj(self,knife,up)"])
def test_the_nao_holds_pass_but_cannot_perform_its_primitives(nao, step):
    assert nao.primitives == {"raise", "lower", "crouch", "standUp"}
    outcome = nao.perform(P(step))
    assert not outcome.ok
    assert outcome.reason == P(f"not(capable(self,{P(step).functor}))")
