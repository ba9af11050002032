"""After a failed task the body is left safe: what the hand holds is set down on what is under it, not
left hanging in the air, and the body says what it put down on what and what it still holds."""

from sim_steps import holds, run

PICK = ("findObj(self,knife)", "graspObj(self,knife)", "moveObj(self,knife,up)")


def test_a_knife_held_in_the_air_is_set_down_on_the_table(pr2):
    run(pr2, *PICK)
    assert pr2.secure() == {"put_down": {"object": "knife", "on": "table"}, "holding": []}
    assert holds(pr2, "on(knife,table)") and holds(pr2, "not(holding(self,knife))")
    lin, _ = pr2.physics.client.getBaseVelocity(pr2.kitchen.objects["knife"])
    assert max(map(abs, lin)) < 0.01


def test_it_is_set_down_on_what_is_under_it(pr2):
    run(pr2, *PICK, "moveObj(self,knife,toward(plate))")
    assert pr2.secure()["put_down"] == {"object": "knife", "on": "plate"}
    assert holds(pr2, "on(knife,plate)")


def test_held_out_past_the_tables_edge_it_is_brought_back_over_the_table_first(pr2):
    run(pr2, *PICK, "moveObj(self,knife,right)", "moveObj(self,knife,right)", "moveObj(self,knife,right)")
    assert pr2.kitchen.position("knife")[1] < -0.5                      # over the floor
    assert pr2.secure()["put_down"] == {"object": "knife", "on": "table"}
    assert holds(pr2, "on(knife,table)") and holds(pr2, "within_reach(knife,self)")


def test_a_plate_held_by_its_rim_is_set_down_level(kinova):
    run(kinova, "graspObj(self,plate)", "moveObj(self,plate,up)")
    assert kinova.secure()["put_down"] == {"object": "plate", "on": "table"}
    assert holds(kinova, "on(plate,table)")


def test_an_empty_hand_and_a_body_without_hands_have_nothing_to_set_down(pr2, nao):
    before = pr2.poses()
    assert pr2.secure() == {"put_down": None, "holding": []} and pr2.poses() == before
    assert nao.secure() == {"put_down": None, "holding": []}
    assert not holds(nao, "holding(self,knife)")
