"""Stage 2 of understanding: sentences, and what each one is.

A person's correction is often several sentences: a description of what went wrong, the instruction,
some politeness ("You piled the forks up! The second fork goes next to the plate. Thanks."). Each sentence
is one :class:`Clause` of one kind:

- ``instruction``: an imperative, or "you should / need to / have to / must / ought to", "the robot (or it)
  should ...", "make sure", "next time", "from now on", "in future", a "when you ..." clause, a "not X but Y";
- ``description``: what happened, said in the past or as a state ("you piled the forks up", "it was too far
  away for me"): evidence of which step went wrong, never an order;
- ``question``: asked ("?"), read by the grammar as a whole;
- ``filler``: politeness and noise ("thanks", "oops", "good try"), dropped.
"""

from __future__ import annotations

from dataclasses import dataclass

from .normalize import Normalized
from .wordforms import is_past

INSTRUCTION_CUES = (
    ("should",), ("need", "to"), ("needs", "to"), ("have", "to"), ("has", "to"), ("must",), ("ought",),
    ("make", "sure"), ("be", "sure"), ("next", "time"), ("from", "now", "on"), ("in", "future"),
    ("in", "the", "future"), ("instead",), ("rather", "than"), ("do", "not"), ("never",), ("always",),
    ("please",), ("try", "to"), ("remember", "to"), ("want", "you", "to"), ("would", "like", "you", "to"),
    ("can", "you"), ("could", "you"), ("would", "you"), ("when",), ("while",), ("whenever",), ("replace",),
    ("no", "longer"), ("going", "forward"), ("let", "us"), ("better",), ("supposed", "to"), ("meant", "to"),
)
FILLER = frozenset("ok okay thanks thank you please oops oh hey hi hello robot well so sorry good great nice "
                   "job try wow yes no hmm alright all right again cool sweet buddy dude almost close but "
                   "not quite bad wrong whoops uh um hmm lol".split())
MODALS = frozenset("should must need needs has have ought can could would will shall might may better "
                   "gotta want wanted".split())
QUESTION_START = frozenset("what which how why where who whom whose is are do does did can could would will "
                           "have has was were shall".split())


@dataclass(frozen=True)
class Clause:
    words: tuple[str, ...]
    kind: str                 # instruction | description | question | filler
    asked: bool = False       # ended with "?"


def _has(words: tuple[str, ...], cue: tuple[str, ...]) -> bool:
    if len(cue) == 1:
        return cue[0] in words
    return f" {' '.join(cue)} " in f" {' '.join(words)} "


def sentences(norm: Normalized) -> list[tuple[tuple[str, ...], bool]]:
    out, cur = [], []
    for w in norm.words:
        if w in ".!?;":
            if cur:
                out.append((tuple(cur), w == "?"))
            cur = []
        else:
            cur.append(w)
    if cur:
        out.append((tuple(cur), False))
    return out


def kind_of(words: tuple[str, ...], asked: bool, verbs: frozenset[str]) -> str:
    content = [w for w in words if w != ","]
    if not content or all(w in FILLER for w in content):
        return "filler"
    if any(_has(words, cue) for cue in INSTRUCTION_CUES):
        if asked and content[0] in QUESTION_START and not _has(words, ("can", "you")) \
                and not _has(words, ("could", "you")) and not _has(words, ("would", "you")) \
                and not any(_has(words, c) for c in (("instead",), ("rather", "than"), ("next", "time"))):
            return "question"
        return "instruction"
    if asked:
        return "question"
    first = content[0]
    subject = 1 if first in ("you", "it", "he", "she", "robot", "they", "i") else \
        2 if content[:2] in (("the", "robot"), ("this", "robot")) else 0
    if subject and len(content) > subject and content[subject] not in MODALS:
        return "description"                     # "you put the fork on the fork", "the robot put ..."
    if first == "i" and not any(_has(words, c) for c in (("want", "you"), ("would", "like", "you"), ("need", "you"),
                                                          ("think", "you"), ("think", "it"), ("think", "the"),
                                                          ("want", "the"), ("want", "it"), ("want", "both"),
                                                          ("would", "prefer"), ("prefer",), ("want", "my"))):
        return "description"                     # "I have to get up to reach it": the person, not the robot
    if first in verbs:                         # an imperative: "put the second fork ..."
        return "instruction"
    past = any(is_past(w) for w in content[:6] if w not in ("put", "set", "let", "cut", "read", "left", "right"))
    state = any(w in ("was", "were", "is", "are", "got", "ended", "went", "stayed", "kept", "looks", "look",
                      "seems", "seem", "sits", "sitting", "lies", "lying", "stays") for w in content)
    if past or state:
        return "description"
    return "instruction"


def segment(norm: Normalized, verbs: frozenset[str]) -> list[Clause]:
    return [Clause(ws, kind_of(ws, asked, verbs), asked) for ws, asked in sentences(norm)]
