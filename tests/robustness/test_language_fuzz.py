"""Language fuzzing: whatever a person says, understanding answers with a goal predicate or with a reason.

Hypothesis generates word salad (mostly lexicon words, some outside it), mutated utterances (the
understood sentences of the nl tests and transcripts, truncated, repeated, swapped, spliced, with
unicode put in) and arbitrary unicode text. For every one: no exception but NotUnderstoodError escapes;
a rejection starts "Sorry, I", says why, names a word or place, is short, and leaves the dialogue
context as it was; an understood utterance is a canonical predicate. Over 10,000 cases in all
(``MINIDIARC_FUZZ_EXAMPLES=N`` multiplies them). Very long input is refused fast (linear time) and
briefly. Through a real agent, utterances not understood change nothing in the store, the beliefs or
the world.
"""

from __future__ import annotations

import hashlib
import time

import pytest
from hypothesis import HealthCheck, example, given, settings, strategies as st

from minidiarc.agent.errors import NotUnderstoodError
from minidiarc.app.launcher import Robot
from minidiarc.agent.store import copy_store, shipped_db_path
from minidiarc.agent.terms import Const, parse_term
from minidiarc.components.nl.pipeline import default_pipeline
from minidiarc.components.nl import DialogueContext, Understander
from minidiarc.components.nl.understanding import MAX_REASON
from minidiarc.components.nl.orders import orders

from language_cases import (SCALE, SCRIPTS, check_understanding, context_state, copy_context, examples, mutated,
                            names_a_word_or_place, primed_context, utterances, word_salad)

# on one worker: the count test and the agent's before-and-after test read what the tests
# before them recorded in this process
pytestmark = pytest.mark.xdist_group("language-fuzz")

FUZZ = dict(deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])

U = Understander()
PRIMED = primed_context(U)
COUNTS = {"understood": 0, "refused": 0}
RAN: set[str] = set()
"""The fuzz tests that have run in this session (each adds its name when hypothesis calls it)."""


def run(text: str, test: str) -> None:
    RAN.add(test)
    ctx = copy_context(PRIMED)
    goal = check_understanding(U, text, ctx)
    COUNTS["understood" if goal is not None else "refused"] += 1


def test_the_primed_context_has_something_in_every_part():
    assert PRIMED.last_object == Const("cup") and PRIMED.last_agent == Const("andy")
    assert "wave" in PRIMED.learned.actions and PRIMED.last_failure is not None
    assert PRIMED.last_part == Const("right_arm") and str(PRIMED.last_order) == "findObj(self,cup)"


BATCH = 5
"""Utterances checked per generated example: Hypothesis's own cost is paid per example, so five to an
example check as many utterances in about half the time (a failing one still shrinks to itself)."""


def batches(strategy):
    return st.lists(strategy, min_size=BATCH, max_size=BATCH)


@settings(max_examples=examples(4500 // BATCH), **FUZZ)
@given(batches(word_salad()))
@example(["", ", , ,", "are you", "is the knife"])    # "are you" once: "Sorry, I don't understand '': what is ..."
def test_word_salad(texts):
    for text in texts:
        run(text, "word salad")


@settings(max_examples=examples(3500 // BATCH), **FUZZ)
@given(batches(mutated()))
@example(["When you pass me the knife replace move the knife forward with move the knife toward me."])
def test_mutated_utterances(texts):
    for text in texts:
        run(text, "mutated")


@settings(max_examples=examples(2000 // BATCH), **FUZZ)
@given(batches(st.text(max_size=80)))
@example(["\ud800\udfff", "\x00" * 10, "\u202epass me the knife"])
def test_arbitrary_unicode(texts):
    for text in texts:
        run(text, "unicode")


@settings(max_examples=examples(300), **FUZZ)
@given(st.lists(utterances, min_size=2, max_size=6))
def test_a_dialogue_of_fuzz_keeps_its_context_straight(texts):
    """One context through many utterances: each rejection leaves it exactly as the last success did."""
    ctx = copy_context(PRIMED)
    refused = 0
    for text in texts:
        before = context_state(ctx)
        if check_understanding(U, text, ctx) is None:
            assert context_state(ctx) == before
            refused += 1
    if refused == len(texts):   # nothing was understood: "it" is still the cup
        assert str(U.understand("pick it up", "brad", ctx)) == "pickUp(self,cup)"


def test_the_fuzz_ran_ten_thousand_cases_of_both_outcomes():
    """Guards the strategies: at least 10,000 utterances were checked above, and both outcomes were
    common (were they all rejections, the success side would go unchecked, and the other way round).
    Run alone (``-k``), it runs the three fuzz tests itself first."""
    for name, test in (("word salad", test_word_salad), ("mutated", test_mutated_utterances),
                       ("unicode", test_arbitrary_unicode)):
        if name not in RAN:
            test()
    total = COUNTS["understood"] + COUNTS["refused"]
    print(f"\nlanguage fuzz: {total} utterances, {COUNTS['understood']} understood, {COUNTS['refused']} refused")
    assert total >= 10_000 * min(SCALE, 1.0), COUNTS
    assert COUNTS["understood"] > 200 and COUNTS["refused"] > 2000, COUNTS


# --- very long input ---------------------------------------------------------------------------------

LONG_PIECES = ["ok ", ", ", "can you ", "please ", "the ", "and ", "it ", "when ", "do ", "me ", "you ",
               "instead of ", "pass me the knife ", "florp ", "x", "knfe ", "'", "n't ", "is like ", "to "]


@pytest.mark.parametrize("piece", LONG_PIECES, ids=repr)
def test_very_long_input_is_answered_briefly(piece):
    """100,000 characters of one piece: a rejection quotes the utterance shortened, not whole (that it
    is answered in linear time is the ``perf`` test below)."""
    text = piece * (100_000 // len(piece))
    try:
        goal = U.understand(text, "brad", DialogueContext())
    except NotUnderstoodError as e:
        assert str(e).startswith("Sorry, I") and len(e.reason) <= MAX_REASON
        assert names_a_word_or_place(e, text), str(e)
    else:
        assert parse_term(str(goal)) == goal


@pytest.mark.perf
def test_long_input_costs_linear_time():
    """Ten times the input costs about ten times the time, not a hundred."""
    def cost(n):
        best = float("inf")
        for _ in range(3):
            t0 = time.perf_counter()
            with pytest.raises(NotUnderstoodError):
                U.understand(", " * n + "can you " * n + "florp", "brad", DialogueContext())
            best = min(best, time.perf_counter() - t0)
        return best
    small, big = cost(2_000), cost(20_000)
    assert big < 30 * small + 0.05, (small, big)


def test_a_non_string_is_refused_with_a_reason():
    for thing in (None, 5, b"pass me the knife", ["pass", "me"]):
        with pytest.raises(NotUnderstoodError, match="^Sorry, I"):
            U.understand(thing, "brad", DialogueContext())


# --- through a real agent: nothing changes when the utterance is not understood -------------------

@pytest.fixture(scope="module")
def agent(tmp_path_factory):
    db = copy_store(shipped_db_path(), tmp_path_factory.mktemp("fuzz") / "db")
    a = Robot.start(db=db)
    try:
        yield a
    finally:
        a.stop()


def store_state(agent):
    db = agent.config["db"]
    from pathlib import Path
    files = {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(Path(db).iterdir()) if p.is_file()}
    history = agent.call("actiondb", "history").body["records"]
    return files, len(history), history[-1] if history else None


REFUSED_SAMPLE = []


def refused_locally(text: str) -> bool:
    """Refused as one order, and not several orders said in a row either (the agent does those)."""
    ctx = DialogueContext(scripts=SCRIPTS.get, last_object=Const("spoon"))
    try:
        default_pipeline().read(text, "fuzz", ctx)      # the whole pipeline: a corrected slip is asked about
    except NotUnderstoodError:
        return orders(U, text, "fuzz", DialogueContext(scripts=SCRIPTS.get, last_object=Const("spoon"))) is None
    return False


@settings(max_examples=examples(60), **FUZZ)
@given(st.one_of(mutated(), word_salad()).filter(refused_locally))
def test_through_the_agent_a_refusal_changes_nothing(agent, text):
    if not REFUSED_SAMPLE:   # first example: give the speaker's context an object, remember the state
        r = agent.hear("describe how to pick up the spoon", "fuzz")
        assert r["ok"] and r["goal"] == "describeAction(self,pickUp(self,spoon))", r
        REFUSED_SAMPLE.append((store_state(agent), agent.beliefs(), agent.world_facts()))
    (store, beliefs, facts) = REFUSED_SAMPLE[0]
    text = text.encode("utf-8", "replace").decode("utf-8")    # a lone surrogate cannot travel as UTF-8
    r = agent.hear(text, "fuzz")
    assert r["status"] == "not-understood" and r["ok"] is False and r["goal"] is None, (text, r)
    assert r["text"].startswith("Sorry, I") and len(r["text"]) > 12, r
    assert agent.beliefs() == beliefs
    assert store_state(agent)[1] == store[1]
    REFUSED_SAMPLE.append(text)


def test_after_the_refusals_store_beliefs_world_and_context_are_as_before(agent):
    if len(REFUSED_SAMPLE) < 2:      # run alone: the refusals first
        test_through_the_agent_a_refusal_changes_nothing(agent=agent)
    store, beliefs, facts = REFUSED_SAMPLE[0]
    assert len(REFUSED_SAMPLE) > 10
    assert store_state(agent) == store
    assert agent.beliefs() == beliefs
    assert agent.world_facts() == facts
    r = agent.hear("describe how to pick it up", "fuzz")        # "it" is still the spoon
    assert r["goal"] == "describeAction(self,pickUp(self,spoon))", r
