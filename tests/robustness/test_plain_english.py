"""Every reply is plain English: no predicate, variable, functor or error class name reaches a person.

A property over every error path the language component renders — understanding's refusals (the fuzzers'
corpus), every justification the goal manager can give for every kind of goal, refused changes of every
error kind, lessons, questions — checked by :func:`assert_plain`: no ``(``, no ``?x`` variable, no ``_``
and no camelCase word, outside what the reply quotes of what the person said.
"""

from __future__ import annotations

import re

from hypothesis import HealthCheck, given, settings

from minidiarc.agent import vocabulary as V
from minidiarc.agent.errors import NotUnderstoodError
from minidiarc.agent.terms import parse_term
from minidiarc.components.nl import Understander
from minidiarc.components.nl.generation import (REFUSALS, explain, knows_how, lapsed_lesson,
                                                lesson_said, offer)

from language_cases import SEEDS, copy_context, examples, primed_context, utterances

P = parse_term
U = Understander()
PRIMED = primed_context(U)

_QUOTE = re.compile(r"(?:(?<=\s)|^)(['\"])(.*?)\1(?=[\s,.;:!?)]|$)")


def robot_words(reply: str, said: str = "") -> str:
    """The reply without what it quotes of the person's own words."""
    low = said.lower()
    one_line = re.sub(r"\s*[\r\n\t\v\f]+\s*", " ", low)      # a refusal quotes it on one line
    return _QUOTE.sub(lambda m: "" if m.group(2).strip().lower() in low or m.group(2).strip().lower() in one_line
                      else m.group(0), reply)


def assert_plain(reply: str, said: str = "") -> None:
    words = robot_words(reply, said)
    assert "(" not in words, reply
    assert not re.search(r"\?[A-Za-z]", words), reply
    assert "_" not in words, reply
    assert not re.search(r"\b[a-z]+[A-Z]\w*", words), reply
    assert reply and reply[0].isupper(), reply


def test_the_check_catches_each_kind_of_leak():
    for leak in ["Sorry, I cannot pass(self,brad,knife).", "I moved ?obj up.", "Sorry, trash_bin.",
                 "I do not know how to handOver.", "something went wrong (rejected(NoMatchError))"]:
        try:
            assert_plain(leak)
        except AssertionError:
            continue
        raise AssertionError(f"not caught: {leak}")
    assert_plain("Sorry, I don't understand 'handOver(x)' in 'handOver(x)'.", "handOver(x)")   # a quote is theirs


# --- understanding: the seeds and the fuzzers' corpus ------------------------------------------------

def refusal(text: str) -> str | None:
    try:
        U.understand(text, "brad", copy_context(PRIMED))
    except NotUnderstoodError as e:
        return str(e)
    return None


def test_every_refusal_of_a_seed_utterance_cut_short_is_plain():
    checked = 0
    for seed in SEEDS:
        words = seed.split()
        for cut in range(1, len(words)):
            said = " ".join(words[:cut])
            reply = refusal(said)
            if reply is not None:
                assert_plain(reply, said)
                checked += 1
    assert checked > 200


@settings(max_examples=examples(1500), deadline=None, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(utterances)
def test_every_refusal_of_the_fuzzers_utterances_is_plain(text):
    reply = refusal(text)
    if reply is not None:
        assert_plain(reply, text)


# --- every justification for every kind of goal -------------------------------------------------------

GOALS = ["pass(self,brad,knife)", "squat(self)", "handOver(self,andy,trash_bin)", "wave(self)", "action_0(self,ball)",
         "modifyAction(pass(self,brad,knife),remove(releaseObj(self,knife)),step())",
         "modifyAction(squat(self),remove(crouch(self)),step(after(standUp(self))))",
         "modifyAction(squat(self),insert(lower(self,arms)),step(before(jump(self))))",
         "modifyAction(offer(self,brad,mug),pass(self,brad,mug),remove(releaseObj(self,mug)),step())",
         "modifyAction(pickUp(self,knife),remove(holding(self,knife)),pre-condition())",
         "learnAction(self,nod(self),steps(raise(self,head)))", "beginLearning(self,serve(self,brad,plate))",
         "endLearning(self,nod(self))", "stopLearning(self)", "likeAction(self,offer(self,brad,mug),pass(self,brad,mug))",
         "done(self)", "knowsHow(self,juggle(self))", "forgetAction(self,pickUp)", "undo(self)", "undo(self,pickUp)",
         "useOldVersion(self,handOver)", "describeAction(self,pickUp(self,knife))", "listActions(self)",
         "queryState(self,holding(self,?x))", "answer(yes)", "greet(self)", "thank(self)", "cancel(self)"]

REASONS = ["not(holding(self,knife))", "holding(self,knife)", "not(knowHow(self,trash_bin))", "not(knowHow(self,pickUp))",
           "not(capable(self,crouch))", "failed(findObj(self,knife),not(see(self,knife)))", "failed(graspObj(self,fork))",
           "violated(holding(self,knife))", "violated(not(see(self,cup)))", "nothingToConfirm",
           "not(hasRole(andy,supervisor))", "notLearning", "stillLearning(fetch(self,plate))", "noSteps(nod(self))",
           "cancelled", "weird(thing,3)", "oddConstant", "on(knife,table)", "within_reach(knife,brad)"]
REASONS += [f"notResponding({c})" for c in V.COMPONENTS]
REASONS += [f"rejected({k})" for k in [*REFUSALS, "NoMatchError", "ModificationError", "Error", "SomethingNew"]]


def test_every_justification_of_every_goal_is_said_plainly():
    for goal in GOALS:
        for reason in REASONS:
            j = P(f"cannot({goal},because({reason}))")
            for details in ({}, {"missing": "anchor", "nearest": ["raise(self,arms)"]},
                            {"missing": "item", "nearest": ["crouch(self)"]}):
                assert_plain(explain(j, "brad", details=details))
            assert_plain(offer(j, [P("pickUp(self,knife)"), P("findObj(self,trash_bin)")], "brad"))
        assert_plain(explain(P(f"succeeded({goal})"), "brad"))


def test_lessons_and_questions_are_said_plainly():
    for kind, reply in [(V.BEGIN_LEARNING, {"lesson": {"goal": "serve(self,brad,trash_bin)", "begun": True,
                                                       "outer": "setTable(self,plate)"}}),
                        (V.STOP_LEARNING, {"dropped": "lesson", "goal": "nod(self)", "outer": "wave_hand(self)"}),
                        (V.STOP_LEARNING, {"dropped": "differences", "goal": "offer(self,brad,mug)"}),
                        (V.STOP_LEARNING, {"dropped": None})]:
        assert_plain(lesson_said(kind, reply, "brad"))
    for why in ("cancelled", "idle", "interrupted", "speaker:andy", "speaker:", "mystery"):
        assert_plain(lapsed_lesson([{"kind": "lesson", "goal": "setTable(self,plate)", "why": why},
                                    {"kind": "differences", "goal": "offer(self,brad,mug)", "why": why}], "brad"))
    for goal in GOALS[:5]:
        for knows in (True, False):
            for primitive, known in ((False, False), (True, False), (False, True)):
                assert_plain(knows_how(P(goal), knows, "brad", primitive=primitive, known=known))


def test_a_state_said_as_an_order_is_refused_in_the_persons_words():
    # found by the fuzzer above: "DEMPSTER:_" was echoed back as "dEMPSTER:_" inside a suggestion
    for text in ("DEMPSTER:_", "DEMPSTER:0"):
        try:
            reply = U.understand(text, "brad", primed_context(U))
        except NotUnderstoodError as e:
            reply = str(e)
        assert_plain(str(reply), text)


def test_a_state_said_as_an_order_is_not_echoed_inside_a_suggestion():
    # found by the fuzzer: "I aA" came back inside "say 'make sure I aA'"
    try:
        reply = str(U.understand("I aA", "brad", primed_context(U)))
    except NotUnderstoodError as e:
        reply = str(e)
    assert_plain(reply, "I aA")
