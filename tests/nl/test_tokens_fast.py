"""The tokenizer's fast paths give what the general rules give, on many generated words and utterances.

Each fast path (words without an apostrophe, fillers looked up by their first word, the fixed-phrase
lookup skipped for long utterances) is compared here with the plain rule it shortcuts, written out as
the code was before the shortcut.
"""

from __future__ import annotations

import re

from hypothesis import HealthCheck, given, settings, strategies as st

from minidiarc.agent.errors import NotUnderstoodError
from minidiarc.agent.terms import Const
from minidiarc.components.nl import Understander
from minidiarc.components.nl.lexicon import normalise_phrase
from minidiarc.components.nl.tokens import (_START_FILLERS, _split_apostrophe, _split_word, spans_of,
                                            words_of)

SETTINGS = dict(max_examples=600, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])

U = Understander()
TOKENIZER = U.tokenizer

PIECES = ["can", "not", "cannot", "CanNot", "n't", "'s", "'re", "'m", "'ll", "'ve", "'d", "'", "''", "it", "what",
          "let", "won", "shan", "x", "A", "0", "007", "_", "-", ",", " ", "  ", ".", "Ünï", "please", "ok", "so",
          "can you", "could you", "would you please", "i want you to", "see", "hold", "why", "undo that"]
word_text = st.text(alphabet="abcnotsAZ019_'-", min_size=1, max_size=12)
utterance = st.lists(st.one_of(st.sampled_from(PIECES), word_text), max_size=14).map("".join) | \
    st.lists(st.one_of(st.sampled_from(PIECES), word_text), max_size=14).map(" ".join)


def general_words_of(text: str) -> list[tuple[str, int, int]]:
    """Words, offsets and ends by the general rule alone (the end by matching again at the offset)."""
    out = []
    for m in re.finditer(r"[A-Za-z0-9_']+|,", text):
        for w in _split_apostrophe(m.group(0)) if m.group(0) != "," else [","]:
            if w:
                out.append((w, m.start(), re.compile(r"[A-Za-z0-9_']+|,").match(text, m.start()).end()))
    return out


def general_strip_fillers(words: list[tuple]) -> list[tuple]:
    """Every filler tried at every step, longest first."""
    fillers = sorted((tuple(f.split()) for f in _START_FILLERS), key=lambda t: -len(t))
    start, total, changed = 0, len(words), True
    while changed and start < total:
        changed = False
        if words[start][0] == ",":
            start += 1
            changed = True
            continue
        for f in fillers:
            n = len(f)
            if total - start > n and tuple(w[0] for w in words[start:start + n]) == f and \
                    not (f[-1] == "you" and words[start + n][0] in ("see", "hold")):
                start += n
                changed = True
                break
    return words[start:]


@settings(**SETTINGS)
@given(word_text)
def test_split_word_fast_path_is_the_general_rule(w):
    assert _split_word(w) == _split_apostrophe(w)
    assert _split_word(w.upper()) == _split_apostrophe(w.upper())


def test_split_word_on_the_words_that_open():
    for w in ["cannot", "CANNOT", "can't", "won't", "it's", "It'S", "x'y're", "''n't", "a'b's", "'", "''", "n't",
              "let's", "o'clock", "rock'n'roll", "knife", "Knife", "007", "a_b", ""]:
        assert _split_word(w) == _split_apostrophe(w), w


@settings(**SETTINGS)
@given(utterance)
def test_spans_are_the_general_words_with_their_ends(text):
    assert spans_of(text) == general_words_of(text)
    assert words_of(text) == [(w, p) for w, p, _ in general_words_of(text)]


@settings(**SETTINGS)
@given(utterance)
def test_fillers_by_first_word_strip_what_every_filler_strips(text):
    words = words_of(text)
    assert TOKENIZER.strip_fillers(words) == general_strip_fillers(words)


@settings(**SETTINGS)
@given(st.one_of(utterance, st.sampled_from(sorted(U.lexicon.phrases)).map(lambda p: "ok so, please " + p)))
def test_the_phrase_lookup_skipped_for_long_utterances_finds_what_the_full_lookup_finds(text):
    full = U.lexicon.phrases.get(normalise_phrase(" ".join(
        w for w, _ in general_strip_fillers([s for s in words_of(text) if s[0] != "please"]))))
    assert U._phrase(spans_of(text)) == full


# --- lark's parse over the tokenizer's categories ---------------------------------------------------------

from pathlib import Path  # noqa: E402

from minidiarc.agent import yamlsafe  # noqa: E402

from minidiarc.components.nl.understanding import _lark_parse, _SyntaxError  # noqa: E402
from minidiarc.components.nl.tokens import Tok  # noqa: E402

TRANSCRIPTS = Path(__file__).resolve().parents[2] / "transcripts"
SAID = sorted({t["say"] for p in TRANSCRIPTS.glob("*.yaml") for t in yamlsafe.load(p.read_text(encoding="utf-8"), str(p))["turns"]
               if isinstance(t, dict) and isinstance(t.get("say"), str)})


def test_every_transcript_utterance_that_tokenizes_parses_or_fails_with_a_place():
    parsed = 0
    for text in SAID:
        try:
            toks = TOKENIZER.tokenize(text, "brad", last_object=Const("cup"), last_agent=Const("andy"))[0]
        except NotUnderstoodError:
            continue
        try:
            tree = _lark_parse(toks)
        except _SyntaxError as e:
            assert e.index is None or 0 <= e.index < len(toks)
            assert e.expected, text
            continue
        parsed += 1
        assert all(isinstance(leaf, Tok) for leaf in tree.scan_values(lambda v: True)), text
    assert parsed > 10
