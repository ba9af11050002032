"""Several orders said in one breath: "raise your arms and then crouch", "crouch and stand up".

An utterance the understander refuses as one order may be a few said in a row. It is cut where "and",
"then", "next" or "after that" begins another (the tokenizer drops those words at the start of an
order), with the fewest cuts whose parts are all understood, in order, on a copy of the dialogue context
(so "pick up the knife and hand it to me" finds "it"). A change of a skill is never one of them: in
"when you do a squat, raise your arms and then crouch" the clause is about the squat's steps, and doing
the crouch at once would be wrong. Nothing is cut otherwise: the utterance stays refused.
"""

from __future__ import annotations

import re
from dataclasses import replace
from itertools import combinations

from minidiarc.agent import vocabulary as V
from minidiarc.agent.errors import NotUnderstoodError

from .understanding import DialogueContext, Understander

ORDER_START = re.compile(r"(?:\s*,\s*|\s+)(?=(?:and then|then|and|after that|afterwards|next)\b)", re.IGNORECASE)
"""Where another order may begin."""

INTERRUPTION = re.compile(r"\s*(stop|wait|hold on|hang on)\s*[,.!;]\s*(.+?)(?:\s*,?\s+(?:instead|first|now))?"
                          r"\s*[.!]*\s*\Z", re.IGNORECASE | re.S)
""""Stop, I want the mug on the plate instead", "wait, pick up the cup first": what is being done stops,
then the new order."""

MAX_CUTS = 6
"""The most places an utterance is tried cut at (every choice of them is tried: 2**6 at most)."""

MAX_TEXT = 240
"""The longest utterance tried as several orders (a person says a few in one breath, not a page)."""


def orders(understander: Understander, text: str, speaker: str, ctx: DialogueContext) -> list[str] | None:
    """The orders ``text`` says one after another, or None when it cannot be read as several."""
    if len(text) > MAX_TEXT:
        return None
    interrupted = INTERRUPTION.match(text)
    if interrupted:
        trial = replace(ctx, learned=ctx.learned.copy(), guesses=dict(ctx.guesses))
        try:
            goal = understander.understand(interrupted.group(2), speaker, trial)
        except NotUnderstoodError:
            goal = None
        if goal is not None and goal.functor != V.MODIFY:
            return [interrupted.group(1), interrupted.group(2)]
    cuts = [m.start() for m in ORDER_START.finditer(text)][:MAX_CUTS]
    for k in range(1, len(cuts) + 1):
        for chosen in combinations(cuts, k):
            parts = [text[a:b].strip(" ,") for a, b in zip((0, *chosen), (*chosen, len(text)))]
            trial = replace(ctx, learned=ctx.learned.copy(), guesses=dict(ctx.guesses))
            try:
                goals = [understander.understand(part, speaker, trial) for part in parts]
            except NotUnderstoodError:
                continue
            if any(g.functor == V.MODIFY for g in goals):
                continue          # "when you do a squat, raise your arms and then crouch" changes one script
            return parts
    return None
