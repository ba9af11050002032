"""Each hint of components/nl/hints.py is a label with examples: every example gets that label's advice,
and an utterance nothing like them gets none."""

import re

import pytest

from minidiarc.agent.errors import NotUnderstoodError
from minidiarc.components.nl import DialogueContext, Understander
from minidiarc.components.nl.hints import HINTS

U = Understander()
CASES = [(label, text) for label, (_, examples) in HINTS.items() for text in examples]


def reply_to(text: str) -> str:
    with pytest.raises(NotUnderstoodError) as info:
        U.understand(text, "brad", DialogueContext())
    return str(info.value)


@pytest.mark.parametrize("label,text", CASES)
def test_each_example_gets_its_own_labels_advice(label, text):
    said = reply_to(text)
    assert said.endswith(f"; {HINTS[label][0]}."), said
    others = [advice for other, (advice, _) in HINTS.items() if other != label]
    assert not any(advice in said for advice in others)


@pytest.mark.parametrize("text", ["pick up the knife and and", "knife the pass me", "pass me the knife the fork"])
def test_a_mistake_like_none_of_the_examples_gets_no_advice(text):
    said = reply_to(text)
    assert not re.search("; (which action|I expected|replace it with|to add a)", said), said


def test_every_label_has_examples_and_advice_in_plain_words():
    for label, (advice, examples) in HINTS.items():
        assert examples and advice and "_" not in advice and not re.search(r"[a-z][A-Z]", advice), label
