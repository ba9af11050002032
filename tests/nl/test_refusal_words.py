"""How refusals are said for the cases held-out dialogues reach: a goal whose own step failed is said
once, a body without a capability says so, a teammate's failed step is said with the teammate, steps at
once for one robot and remaking a known skill get their reason."""

from minidiarc.agent.terms import parse_term
from minidiarc.components.nl import explain

P = parse_term


def test_the_goal_that_failed_itself_is_not_said_twice():
    text = explain(P("cannot(raise(self,legs),because(failed(raise(self,legs),not(capable(self,raise(self,legs))))))"),
                   "brad")
    assert text == "Sorry, I cannot raise my legs because my body has no way to do that."


def test_a_step_of_a_script_that_failed_is_said_with_its_reason():
    text = explain(P("cannot(squat(self),because(failed(raise(self,legs),not(capable(self,raise(self,legs))))))"),
                   "brad")
    assert text == "Sorry, I cannot do a squat because I cannot raise my legs: my body has no way to do that."
    assert explain(P("cannot(squat(self),because(not(capable(self,raise(self,legs)))))"), "brad") == \
        "Sorry, I cannot do a squat because I am not able to raise my legs."


def test_a_teammates_failed_step_is_said_with_the_teammate():
    text = explain(P("cannot(together(raise(self,arms),raise(shafer,legs)),because(failed(raise(shafer,legs),"
                     "not(capable(shafer,raise(shafer,legs))))))"), "brad")
    assert text.startswith("Sorry, I cannot raise my arms while Shafer raises")
    assert "because Shafer cannot raise" in text and text.endswith("Shafer's body has no way to do that.")
    assert "I cannot raise the legs" not in text


def test_steps_at_once_for_one_robot_get_their_reason():
    text = explain(P("cannot(together(raise(self,arms),raise(self,head)),because(rejected(MalformedTogether)))"),
                   "brad")
    assert text.endswith("steps done at the same time must be two or more, each by a different robot.")


def test_remaking_a_known_skill_says_how_to_change_it_instead():
    text = explain(P("cannot(likeAction(self,handOver(self,brad,fork),pass(self,brad,fork)),"
                     "because(rejected(AlreadyKnownError)))"), "brad")
    assert text == ("Sorry, I already know how to hand you the fork, so I will not make it again from another "
                    "action. To change it, say 'when you hand me the fork, ...'.")
    text = explain(P("cannot(modifyAction(handOver(self,andy,cup),pass(self,andy,cup),remove(releaseObj(self,cup)),"
                     "step()),because(rejected(AlreadyKnownError)))"), "brad")
    assert text.startswith("Sorry, I already know how to hand Andy the cup,") and "'when you hand Andy the cup" in text
