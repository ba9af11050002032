"""Replies to what is not understood: the word or place where understanding stopped, what might be meant,
and no change to the dialogue context."""

import random

import pytest

from minidiarc.agent.errors import LanguageError, NotUnderstoodError
from minidiarc.agent.terms import Compound, Const
from minidiarc.components.nl import DialogueContext, Understander


@pytest.fixture(scope="module")
def u():
    return Understander()


@pytest.mark.parametrize("text,message,word", [
    # unknown words, with a suggestion when one is close
    ("when you florp the knife, stand up", r"^Sorry, I don't understand the word 'florp'\.$", "florp"),
    ("pick up the knfe", r"^Sorry, I don't understand 'knfe' in 'pick up the knfe'\. Did you mean 'knife'\?$", "knfe"),
    ("Describe how to grabb the cup", r"the word 'grabb'\. Did you mean 'grab'\?", "grabb"),
    ("move the knife sideways", r"'sideways' in 'move the knife sideways'", "sideways"),
    ("before you hand me the knife, you must be flying", r"'flying' in 'must be flying'", "flying"),
    # missing parts
    ("pass me", r"^Sorry, I don't understand 'pass me': something is missing; I know 'pass someone something'\.$",
     "pass"),
    ("give", r"'give': someone is missing", "give"),
    ("when you pass me the knife", r"stops too early; I expected an action such as 'pick up the knife'", None),
    ("show me the knife is like pass me the knife but", r"how is it different\? Say 'without \.\.\.'", None),
    ("when you pass me the knife replace move it forward", r"replace it with what\?", None),
    # ungrammatical or out of place
    ("knife the pass me", r"^Sorry, I don't understand 'pass' after 'knife'\.$", "pass"),
    ("pass me the knife the fork", r"'fork' in 'pass me the knife the fork'", "fork"),
    ("raise the knife", r"'knife' in 'raise the knife'", "knife"),
    ("put the cup on andy", r"'andy' in 'put the cup on andy'", "andy"),
    ("pick up the knife and and", r"'and' after 'pick up the knife'", "and"),
    ("when you pass me the knife, you are holding it",
     r"'are' after 'me the knife, you'; to add a condition, say 'before you \.\.\.'", "are"),
    ("after you stand up, lower your arms", r"'lower' after 'you stand up,'; to add a step, say which action", "lower"),
    ("remove release the knife", r"which action do you mean\? Say 'when you \.\.\.'", None),
    ("do not crouch down", r"which action do you mean\? Say 'when you \.\.\.'", None),
    ("when you do a squat, do not crouch at the start", r"to remove or replace one, tell me which step", None),
    ("pass me the knife is like pass me the knife without releasing it", r"cannot be like itself", None),
    # nothing to understand, or a pronoun with nothing to refer to
    ("", r"^Sorry, I didn't hear anything", None),
    ("?!", r"^Sorry, I didn't hear anything", None),
    ("pick it up", r"I don't know what 'it' refers to", "it"),
    ("hand him the knife", r"I don't know who 'him' is", "him"),
    ("when you pass me the knife, locate me first", r"I don't know the steps of pass", None),
])
def test_not_understood(u, text, message, word):
    with pytest.raises(NotUnderstoodError, match=message) as info:
        u.understand(text, "brad", DialogueContext())
    assert str(info.value).startswith("Sorry, I")
    assert info.value.word == word
    assert info.value.text == text


def test_the_error_is_a_language_error_with_a_position(u):
    with pytest.raises(LanguageError) as info:
        u.understand("pick up the knfe", "brad")
    e = info.value
    assert e.position == "pick up the knfe".index("knfe")
    assert e.suggestion == "knife"


def test_a_failure_changes_nothing(u):
    ctx = DialogueContext()
    u.understand("find the spoon", "brad", ctx)
    u.understand("to do a wave, raise your right arm and lower your right arm", "brad", ctx)
    before = (ctx.last_object, ctx.last_agent, dict(ctx.learned.actions))
    for bad in ["to do a jig, pick up the fork and blorp it", "pick up the fork and and",
                "pass the cup to andy with", "to do a hop, florp"]:
        with pytest.raises(NotUnderstoodError):
            u.understand(bad, "brad", ctx)
        assert (ctx.last_object, ctx.last_agent, dict(ctx.learned.actions)) == before
    assert "jig" not in ctx.learned.actions and "hop" not in ctx.learned.actions
    assert str(u.understand("pick it up", "brad", ctx)) == "pickUp(self,spoon)"


def test_never_a_traceback(u):
    """Random word salad from the vocabulary is understood or refused, never anything else."""
    vocab = ("pass me the knife it when you replace with move toward up after before while if fail to "
             "is like without but instead of make sure must not be holding on table andy do a squat "
             "action 0 , and describe how what are why undo use old way of stand crouch down lower arms "
             "florp successfully first at the end add the pre-condition that I have").split()
    rng = random.Random(4)
    understood = refused = 0
    for _ in range(600):
        text = " ".join(rng.choice(vocab) for _ in range(rng.randint(1, 12)))
        try:
            goal = u.understand(text, "brad", DialogueContext(last_object=Const("cup")))
            assert isinstance(goal, Compound)
            understood += 1
        except NotUnderstoodError as e:
            assert str(e).startswith("Sorry, I")
            refused += 1
    assert refused > 0 and understood + refused == 600


@pytest.mark.parametrize("text", ["tHAT:KNIFE\n0", "THAT(KNIFE\r\n0", "glorp\tthe\n\nknife"])
def test_a_refusal_is_said_on_one_line_whatever_was_pasted(understander, text):
    with pytest.raises(NotUnderstoodError) as e:
        understander.understand(text, "brad")
    assert not any(c in str(e.value) for c in "\r\n\t"), str(e.value)
