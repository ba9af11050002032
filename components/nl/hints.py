"""Hints for an utterance the grammar does not accept: labelled examples, matched by lark.

Each hint is a label with a few utterances that go wrong the same way; lark's ``match_examples`` finds
the label whose examples stop the parser in the same state as the utterance at hand, and the reply adds
the label's advice. A new hint is a new entry here, and its examples are its test
(``tests/nl/test_hints.py`` checks that each example gets its own hint) — no cascade of special cases.
"""

from __future__ import annotations

from dataclasses import dataclass

HINTS: dict[str, tuple[str, tuple[str, ...]]] = {
    "an action": (
        "I expected an action such as 'pick up the knife'",
        ("when you pass me the knife", "when you stand up", "when you do a squat,", "whenever you pick up the cup",
         "when you hand me the knife,", "when you crouch", "when you pass the cup to andy,",
         "when you pass me the knife, after you grab the knife,", "when you raise your arms")),
    "how is it different": (
        "how is it different? Say 'without ...' or 'but ... instead of ...'",
        ("show me the knife is like pass me the knife but", "hand me the cup is like pass me the cup but",
         "do a squat is like stand up but", "give me the cup is like pass me the cup, but")),
    "replace with what": (
        "replace it with what? Say 'replace ... with ...'",
        ("when you pass me the knife replace move it forward", "when you pass me the knife, replace move it up",
         "when you do a squat, replace crouch down", "when you pass me the cup, replace grab the cup",
         "when you stand up replace raise your arms")),
    "a condition": (
        "to add a condition, say 'before you ...', 'while you ...' or 'after you ...'",
        ("when you pass me the knife, you are holding it", "when you stand up, you are standing",
         "when you pick up the cup you are holding it", "when you hand me the knife you see it")),
    "a step needs its action": (
        "to add a step, say which action it belongs to: 'when you ..., ...'",
        ("after you stand up, lower your arms", "before you pass me the knife, grab it",
         "after you pick up the knife, move it up", "before you crouch, raise your arms",
         "after you stand up lower your arms")),
    "a state": (
        "I expected a state such as 'you are holding the knife'",
        ("after you pick up the knife", "before you pass me the knife", "while you stand up",
         "before you hand me the cup,", "after you grab the cup successfully", "if you fail to pick up the cup",
         "while you crouch", "after you raise your arms")),
}
"""label -> (advice, example utterances that go wrong that way)."""


@dataclass(frozen=True)
class Hint:
    label: str
    advice: str


def hint(label: str | None) -> Hint | None:
    if label is None or label not in HINTS:
        return None
    return Hint(label, HINTS[label][0])


def examples() -> dict[str, tuple[str, ...]]:
    """label -> examples, in the form ``match_examples`` takes."""
    return {label: exs for label, (_, exs) in HINTS.items()}
