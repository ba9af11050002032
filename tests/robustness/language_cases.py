"""What the language fuzz tests share: the seed utterances, hypothesis strategies for word salad, mutated
and unicode utterances, and the check every rejection must pass.

The seeds are every utterance of the table-driven understanding tests (tests/nl/test_understanding.py)
and of the shipped transcripts, so the mutations start from sentences that are understood.
"""

from __future__ import annotations

import importlib.util
import os
import re
from pathlib import Path

from hypothesis import strategies as st

from minidiarc.agent import codec, yamlsafe
from minidiarc.agent.errors import NotUnderstoodError
from minidiarc.agent.store import shipped_db_path
from minidiarc.agent.terms import Compound, Const, parse_term
from minidiarc.components.nl import DialogueContext, Understander
from minidiarc.components.nl.lexicon import shipped_lexicon
from minidiarc.components.nl.tokens import _DETERMINERS, _KEYWORDS, _START_FILLERS, words_of
from minidiarc.components.nl.understanding import MAX_REASON

ROOT = Path(__file__).resolve().parents[2]

SCALE = float(os.environ.get("MINIDIARC_FUZZ_EXAMPLES", "1"))
"""Long mode: ``MINIDIARC_FUZZ_EXAMPLES=20`` runs twenty times as many generated cases."""


def examples(n: int) -> int:
    return max(1, int(n * SCALE))


def _table_utterances() -> list[str]:
    spec = importlib.util.spec_from_file_location("_nl_understanding_table",
                                                  ROOT / "tests" / "nl" / "test_understanding.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    out = []
    for value in vars(module).values():
        if isinstance(value, list):
            for row in value:
                if isinstance(row, tuple) and len(row) == 3 and isinstance(row[1], str):
                    out += [*row[0], row[1]]
    return out


def _transcript_utterances() -> list[str]:
    out = []
    for p in sorted((ROOT / "transcripts").glob("*.yaml")):
        data = yamlsafe.load(p.read_text(encoding="utf-8"), str(p))
        out += [t["say"] for t in data.get("turns", []) if isinstance(t, dict) and isinstance(t.get("say"), str)]
    return out


SEEDS: list[str] = sorted(set(_table_utterances() + _transcript_utterances()))
assert len(SEEDS) > 100, len(SEEDS)

_lex = shipped_lexicon()
LEXICON_WORDS: list[str] = sorted(
    set(_lex.words) | set(_lex.verb_forms) | {w for p in _KEYWORDS for w in p.split()}
    | {w for phrase in _lex.constant_phrases for w in phrase} | set(_DETERMINERS)
    | {"it", "me", "i", "him", "her", "them", "you", "myself", "please", "why", "yes", "no"})
"""Every word the understander knows (actions, objects, agents, directions, structural words, fillers)."""

ODD_WORDS = ["florp", "blorp", "knfe", "sideways", "ünïcödé", "日本語", "🤖", "\u202e", "\x00", "\u0301",
             "\u200b", "ß", "İ", "ﬁ", "ǅ", "Ⅻ", "\ud800", "\udfff", "'", "''", "n't", "'s", "'re", "0", "007",
             "-1", "3.14", "_", "__init__", "a_b", "x" * 40, "?!", "...", "--", "()", "${x}", "%s", "{0}", "\\n",
             "<b>", "NULL", "null", "None", "true", "DROP TABLE", "pass(self,brad,knife)", "?x", "!!python"]
"""Words outside the lexicon: typos, unknown words, unicode of every sort, markup, canonical terms."""

SEPARATORS = [" ", " ", " ", ", ", " , ", "  ", "\n", "\t", " - ", "! ", "? ", ". ", "; "]

WORD_POOL = LEXICON_WORDS * 3 + ODD_WORDS
lexicon_word = st.sampled_from(LEXICON_WORDS)
word = st.sampled_from(WORD_POOL)
"""A word: three times in four from the lexicon, else from outside it."""


@st.composite
def word_salad(draw):
    """Random words, mostly from the lexicon, joined by one random separator (commas, newlines, ...)."""
    words = draw(st.lists(word, max_size=16))
    return draw(st.sampled_from(SEPARATORS)).join(words)


_MUTATIONS = ("truncate", "drop", "repeat_word", "repeat_all", "swap", "insert_char", "insert_word", "case",
              "splice", "punctuate")


@st.composite
def mutated(draw):
    """A seed utterance after one to four mutations: truncated (at any character), words dropped,
    repeated, swapped or replaced, unicode inserted, the case changed, other seeds spliced in."""
    text = draw(st.sampled_from(SEEDS))
    for op in draw(st.lists(st.sampled_from(_MUTATIONS), min_size=1, max_size=4)):
        words = text.split(" ")
        if op == "truncate":
            text = text[:draw(st.integers(0, len(text)))]
        elif op == "drop" and words:
            del words[draw(st.integers(0, len(words) - 1))]
            text = " ".join(words)
        elif op == "repeat_word" and words:
            i = draw(st.integers(0, len(words) - 1))
            words[i:i] = [words[i]] * draw(st.integers(1, 3))
            text = " ".join(words)
        elif op == "repeat_all":
            text = draw(st.sampled_from(SEPARATORS)).join([text] * draw(st.integers(2, 5)))
        elif op == "swap" and len(words) > 1:
            i, j = draw(st.integers(0, len(words) - 1)), draw(st.integers(0, len(words) - 1))
            words[i], words[j] = words[j], words[i]
            text = " ".join(words)
        elif op == "insert_char":
            i = draw(st.integers(0, len(text)))
            text = text[:i] + draw(st.one_of(st.characters(), st.sampled_from(ODD_WORDS))) + text[i:]
        elif op == "insert_word":
            i = draw(st.integers(0, len(words)))
            words.insert(i, draw(word))
            text = " ".join(words)
        elif op == "case":
            text = draw(st.sampled_from([str.upper, str.lower, str.swapcase, str.title]))(text)
        elif op == "splice":
            other = draw(st.sampled_from(SEEDS))
            text = text[:draw(st.integers(0, len(text)))] + other[draw(st.integers(0, len(other))):]
        elif op == "punctuate":
            i = draw(st.integers(0, len(text)))
            text = text[:i] + draw(st.sampled_from([",", " and ", "'", "n't", "'s", " the ", " it ", " me ",
                                                    " you ", " not ", " when ", " instead of "])) + text[i:]
    return text


utterances = st.one_of(word_salad(), mutated(), mutated(), st.text(max_size=60))


# --- the context, and the check every answer must pass ---------------------------------------------

SCRIPTS = {p.stem: codec.load(p) for p in shipped_db_path().glob("*.yaml") if p.stem != "types"}


def primed_context(u: Understander) -> DialogueContext:
    """A context with something in every part: an object and a person mentioned, a learned action and a
    failure to explain."""
    ctx = DialogueContext(scripts=SCRIPTS.get)
    for said in ("to do a wave, raise your right arm and lower your right arm", "hand the spoon to andy",
                 "find the cup"):
        u.understand(said, "brad", ctx)
    ctx.note_failure(parse_term("cannot(handOver(self,brad,knife),because(not(holding(self,knife))))"))
    return ctx


def copy_context(ctx: DialogueContext) -> DialogueContext:
    return DialogueContext(ctx.last_object, ctx.last_agent, ctx.last_failure, ctx.learned.copy(), ctx.scripts,
                           last_part=ctx.last_part, last_order=ctx.last_order)


def context_state(ctx: DialogueContext):
    return (ctx.last_object, ctx.last_agent, ctx.last_failure, sorted(ctx.learned.actions.items()), ctx.last_part,
            ctx.last_order)


_FILLER_WORDS = ({w for p, toks in _KEYWORDS.items() if not toks for w in p.split()}
                 | {w for f in _START_FILLERS for w in f.split()} | set(_DETERMINERS) | {","})
_OPENED = (("n't", " not"), ("'re", " are"), ("'m", " am"), ("'ll", " will"), ("'ve", " have"), ("'d", " would"),
           ("'s", " is"))
_STOP = frozenset("sorry i don t didn understand the a an to of in it is what which how you me say".split())


def _quoted(reason: str) -> list[str]:
    """The fragments a reason quotes: '...' (apostrophes inside words are not quotes)."""
    plain = re.sub(r"(?<=\w)'(?=\w)", "\u2019", reason)
    return re.findall(r"'([^']+)'", plain)


def names_a_word_or_place(e: NotUnderstoodError, text: str) -> bool:
    """The reason points at what went wrong: it quotes words of the utterance (as said, or as the
    tokenizer opened them: "can't" -> "can not"), or names the word where understanding stopped, or
    -- for an utterance of nothing but fillers -- says nothing was heard; a reason about the whole
    utterance ("an action cannot be like itself") shares a content word with it."""
    low = text.lower()
    for short, long in _OPENED:
        low = low.replace(short, long)
    said = {w for w, _ in words_of(text)} | set(re.findall(r"\w+", low))
    reason = e.reason
    for fragment in _quoted(reason):
        for w in re.findall(r"\w+", fragment.lower().replace("\u2019", "'")):
            if w in low or w in said:
                return True
    if e.word is not None and e.word[:20].lower() in reason.lower():
        return True
    if reason.startswith("Sorry, I didn't hear anything"):
        return all(w in _FILLER_WORDS for w, _ in words_of(text))
    return bool((set(re.findall(r"\w+", reason.lower())) - _STOP) & said)


def check_understanding(u: Understander, text: str, ctx: DialogueContext, speaker: str = "brad") -> Compound | None:
    """Understand ``text``: a canonical goal predicate, or a NotUnderstoodError that says why, names a
    word or place, stays short and leaves ``ctx`` as it was. Any other exception propagates (a failure)."""
    before = context_state(ctx)
    try:
        goal = u.understand(text, speaker, ctx)
    except NotUnderstoodError as e:
        msg = str(e)
        assert msg.startswith("Sorry, I"), (text, msg)
        assert len(e.reason) > len("Sorry, I") + 5, (text, msg)
        assert len(e.reason) <= MAX_REASON, (text[:200], len(e.reason))
        assert e.text == text
        assert e.position is None or 0 <= e.position <= len(text), (text, e.position)
        assert names_a_word_or_place(e, text), (text, msg)
        assert context_state(ctx) == before, f"a rejection changed the context: {text!r}"
        return None
    assert type(goal) is Compound, (text, goal)
    assert parse_term(str(goal)) == goal, (text, str(goal))
    return goal


__all__ = ["SEEDS", "LEXICON_WORDS", "ODD_WORDS", "utterances", "word_salad", "mutated", "examples",
           "primed_context", "copy_context", "context_state", "check_understanding", "names_a_word_or_place",
           "SCRIPTS", "Const"]
