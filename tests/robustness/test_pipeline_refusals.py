"""The understanding pipeline refuses like a person: every refusal, after each of the study's tasks, is
plain English (no parser talk: no "'you' after 'did'", no "stops too early", no predicate or token name),
and nothing it cannot read is ever done at once on a guess.

Hypothesis draws utterances from the language fuzzers' corpus (mutated seeds, word salad) and reads each
after a task was just done, as a correction of it would be.
"""

from __future__ import annotations

import re

from hypothesis import HealthCheck, given, settings, strategies as st

from minidiarc.agent.errors import NotUnderstoodError
from minidiarc.components.nl.pipeline import default_pipeline, robot_scripts
from minidiarc.components.nl.understanding import DialogueContext

from language_cases import examples, utterances
from test_plain_english import assert_plain

TASKS = [("pr2", "Pass me the knife."), ("nao", "Do a squat."), ("kinova", "Set the table."),
         ("kinova", "Clear the plate.")]
PARSER_TALK = re.compile(r"' after '|stops too early|' at the start|' before '|\bNEW\b|\bVERB\b|\bOBJ\b")


def read_after(task: tuple[str, str], text: str):
    robot, before = task
    ctx = DialogueContext(scripts=robot_scripts(robot))
    p = default_pipeline()
    p.read(before, "brad", ctx)
    return p.read(text, "brad", ctx)


@settings(max_examples=examples(300), deadline=None, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(utterances, st.sampled_from(TASKS))
def test_every_refusal_after_a_task_is_plain_and_no_guess_is_done_at_once(text, task):
    try:
        reading = read_after(task, text)
    except NotUnderstoodError as e:
        reply = str(e)
        assert not PARSER_TALK.search(reply), reply
        assert_plain(reply, text)
        return
    if any(g.functor == "modifyAction" for g in reading.goals) and reading.guesses:
        assert reading.confirm, (text, reading)      # a change read on a guess is always asked about


def test_the_issues_examples_are_refused_plainly_or_asked():
    for task, text in [(TASKS[0], "did you give it to me?"), (TASKS[2], "That's not right."),
                       (TASKS[1], "no no no"), (TASKS[3], "do better next time")]:
        try:
            reading = read_after(task, text)
        except NotUnderstoodError as e:
            assert not PARSER_TALK.search(str(e)) and str(e).startswith("Sorry"), str(e)
        else:
            assert reading.confirm or not any(g.functor == "modifyAction" for g in reading.goals), reading
