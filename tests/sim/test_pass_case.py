"""The paper's first and fourth cases, in physics: where the passed knife ends up decides Brad's reach."""

from minidiarc.agent.terms import parse_formula
from sim_steps import holds, run

P = parse_formula
PICK = ("findObj(self,knife)", "graspObj(self,knife)", "moveObj(self,knife,up)")


def test_brad_stands_beside_the_robot_not_in_front(pr2):
    bx, by = pr2.kitchen.people["brad"].position
    rx, ry, _ = pr2.config.base
    assert abs(by - ry) > abs(bx - rx)
    assert holds(pr2, "not(within_reach(knife,brad))")


def test_pass_forward_drops_the_knife_out_of_brads_reach(pr2):
    run(pr2, *PICK, "moveObj(self,knife,forward)", "releaseObj(self,knife)")
    assert holds(pr2, "on(knife,table)")
    assert holds(pr2, "not(within_reach(knife,brad))")


def test_pass_toward_brad_drops_the_knife_within_his_reach(pr2):
    run(pr2, *PICK, "moveObj(self,knife,toward(brad))", "releaseObj(self,knife)")
    assert holds(pr2, "on(knife,table)")
    assert holds(pr2, "within_reach(knife,brad)")


def test_toward_follows_the_person_wherever_they_stand(pr2):
    pr2.reset(scene={"people": {"brad": [-0.4, 0.8]}})  # now on the robot's left
    run(pr2, *PICK, "moveObj(self,knife,toward(brad))", "releaseObj(self,knife)")
    assert holds(pr2, "within_reach(knife,brad)")
    assert pr2.kitchen.position("knife")[1] > 0.25


def test_brad_cannot_take_a_knife_moved_forward(pr2):
    run(pr2, *PICK, "moveObj(self,knife,forward)")
    outcome = pr2.perform(P("graspObj(brad,knife)"))
    assert not outcome.ok and outcome.reason == P("not(within_reach(knife,brad))")
    assert not holds(pr2, "holding(brad,knife)")


def test_pick_up_then_hand_over(pr2):
    run(pr2, *PICK)
    assert holds(pr2, "holding(self,knife)")
    run(pr2, "locate(self,brad)", "moveObj(self,knife,toward(brad))", "graspObj(brad,knife)",
        "releaseObj(self,knife)")
    assert holds(pr2, "holding(brad,knife)") and holds(pr2, "not(holding(self,knife))")
    assert not holds(pr2, "on(knife,table)")  # in brad's hand, not dropped
    run(pr2, "releaseObj(brad,knife)")
    assert holds(pr2, "not(holding(brad,knife))") and holds(pr2, "on(knife,table)")


def test_show_keeps_holding_the_knife_near_brad(pr2):
    run(pr2, *PICK, "moveObj(self,knife,toward(brad))")
    assert holds(pr2, "holding(self,knife)") and holds(pr2, "within_reach(knife,brad)")


def test_an_undetectable_knife_cannot_be_found_or_grasped(pr2):
    pr2.reset(scene={"undetectable": ["knife"]})
    for step in ("findObj(self,knife)", "graspObj(self,knife)"):
        outcome = pr2.perform(P(step))
        assert not outcome.ok and outcome.reason == P("not(see(self,knife))"), step
    assert holds(pr2, "not(see(self,knife))") and holds(pr2, "see(self,fork)")
    assert holds(pr2, "on(knife,table)")
