"""Understanding alone: the paper's utterances (the four cases' transcripts) to goal predicates.

Each transcript is understood in order with one fresh :class:`DialogueContext` (pronouns and "it" refer
back, as in the dialogue); every utterance is timed on its own. The baseline is the kernel's parser
reading the canonical goal predicate the utterance becomes — the cost of the formal language alone, so
the ratio is what English costs on top of it. The understander is built once, untimed (its build time
is in the note).
"""

from __future__ import annotations

import time
from pathlib import Path

from minidiarc.agent.terms import parse_term

from .figures import Measurement, Spec, at_most
from .runner import Context, Family
from .stats import Summary

SPECS = (
    Spec("nl.understand.us", "µs", "Understander.understand per utterance, the four cases' utterances in "
         "dialogue order", "parse_term of the goal predicate each becomes (parser cache cleared)",
         (at_most(500.0),)),
)


def transcripts_dir() -> Path | None:
    """The repository's ``transcripts/`` (the paper's four cases), if this is a checkout."""
    here = Path(__file__).resolve().parents[1] / "transcripts"
    return here if here.is_dir() else None


def paper_dialogues() -> list[tuple[str, list[tuple[str, str]]]]:
    """(transcript name, [(speaker, utterance)]) for the transcripts numbered 01-04."""
    from minidiarc.app.transcript import load_transcript
    d = transcripts_dir()
    if d is None:
        raise FileNotFoundError("no transcripts/ directory next to the package")
    out = []
    for path in sorted(d.glob("0[1-4]-*.yaml")):
        t = load_transcript(path)
        out.append((path.stem, [(turn.speaker or t.speaker, turn.say) for turn in t.turns]))
    if not out:
        raise FileNotFoundError(f"no transcripts 01-04 in {d}")
    return out


def measure(ctx: Context) -> dict:
    try:
        from minidiarc.components.nl import DialogueContext, Understander
    except ImportError as e:
        return {"nl.understand.us": f"not available yet: the language library does not import ({e})"}
    t0 = time.perf_counter()
    u = Understander()
    built = time.perf_counter() - t0
    dialogues = paper_dialogues()
    clock = time.perf_counter
    ours, formal = [], []
    goals: list[str] = []
    for r in range(ctx.reps(200, 40) + 1):
        for _, turns in dialogues:
            c = DialogueContext()
            for speaker, text in turns:
                t0 = clock()
                g = u.understand(text, speaker, c)
                dt = clock() - t0
                if r:                    # the first round warms up
                    ours.append(dt)
                elif len(goals) < sum(len(t) for _, t in dialogues):
                    goals.append(str(g))
    for _ in range(ctx.reps(200, 40)):
        for g in goals:
            parse_term.cache_clear()
            t0 = clock()
            parse_term(g)
            formal.append(clock() - t0)
    n = len(goals)
    return {"nl.understand.us": Measurement.of(Summary.of(ours), Summary.of(formal), scale=1e6,
                                               note=f"{n} utterances of {len(dialogues)} transcripts; "
                                                    f"Understander() built in {built * 1e3:.0f} ms")}


FAMILY = Family("nl", "Understanding", SPECS, measure)
