"""A task asked for again on a world where it is already done is done again, in physics: the primitives of
the transcripts' tasks performed a second time where the first left everything."""

from minidiarc.agent.terms import parse_formula
from sim_steps import holds, run

P = parse_formula
PICK = ("findObj(self,{0})", "graspObj(self,{0})", "moveObj(self,{0},up)")


def pick(obj):
    return tuple(s.format(obj) for s in PICK)


PASS_TOWARD = pick("knife") + ("moveObj(self,knife,toward(brad))", "releaseObj(self,knife)")
SET_TABLE = pick("fork") + ("placeLeftOf(self,fork,plate)",) + pick("fork2") + ("placeOn(self,fork2,fork)",) \
    + pick("knife") + ("placeRightOf(self,knife,plate)",)            # as shipped, flawed (transcripts/24)
SET_TABLE_CORRECTED = tuple(s.replace("placeOn(self,fork2,fork)", "placeLeftOf(self,fork2,plate)") for s in SET_TABLE)


def test_the_knife_passed_again_where_brad_already_can_take_it_lands_within_his_reach(pr2):
    """transcripts/01 after its correction: the knife lies by Brad; passed again, it is lifted and is
    already where it goes, so it is let go there again."""
    run(pr2, *PASS_TOWARD)
    assert holds(pr2, "within_reach(knife,brad)")
    run(pr2, *PASS_TOWARD)
    assert holds(pr2, "within_reach(knife,brad)") and holds(pr2, "on(knife,table)")
    assert holds(pr2, "not(holding(self,knife))")


def test_moving_toward_someone_still_fails_where_it_cannot_get_nearer(pr2):
    """Only a held object already where it goes counts as moved there: Andy across the table stays out of
    reach, and the second move says it could go no farther."""
    pr2.reset(scene={"people": {"andy": None}})
    run(pr2, *pick("knife"), "moveObj(self,knife,toward(andy))")
    outcome = pr2.perform(P("moveObj(self,knife,toward(andy))"))
    assert not outcome.ok and outcome.reason == P("not(reachable(self,toward(andy)))")


def test_the_table_set_again_is_set_again(kinova):
    """transcripts/24: set as shipped, then again on the set table; laid out again (as between the study's
    trials), set as corrected, twice."""
    for _ in range(2):
        run(kinova, *SET_TABLE)
        assert holds(kinova, "on(fork2,fork)") and holds(kinova, "left_of(fork,plate)")
        assert holds(kinova, "right_of(knife,plate)") and holds(kinova, "on(knife,table)")
    kinova.reset()
    for _ in range(2):
        run(kinova, *SET_TABLE_CORRECTED)
        for f in ("on(fork2,table)", "left_of(fork2,plate)", "left_of(fork,plate)", "on(fork,table)",
                  "right_of(knife,plate)", "on(plate,table)", "not(on(fork2,fork))"):
            assert holds(kinova, f), f
