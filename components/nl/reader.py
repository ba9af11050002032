"""Stage 3 of understanding, the robust reader: an instruction the grammar does not cover, read by its cues.

The lark grammar reads the sentences it covers exactly (the pipeline tries it first). What it does not cover
is read here into a :class:`Draft`, split at the operator's cue words:

- replace: "instead of", "rather than", "in place of", "replace X with Y", "X, not Y", "not X but Y",
  "don't X, Y" (a negated phrase and a positive one);
- insert: "before", "after", "once", "then", "first", "finally", "at the end", "also", "make sure ... before";
- remove: "don't", "never", "skip", "no longer", "no need to", "stop", "without", "the part where you ...";
- the task: "when you X", "while X-ing", "whenever", "each time you X".

Each piece is a phrase with a role: ``new`` (what to do), ``old`` (what not to do), ``anchor`` (before or
after what), ``when`` (the task, or a step to anchor on). Grounding (:mod:`.ground`) decides what each names.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .segment import Clause

# cue -> (role of the phrase after it, side for anchors)
CUES: dict[tuple[str, ...], tuple[str, str | None]] = {}


def _cue(role: str, side: str | None, *phrases: str) -> None:
    for p in phrases:
        CUES[tuple(p.split())] = (role, side)


_cue("old", None, "instead of", "rather than", "in place of", "as opposed to", "and not", "but not", "not",
     "do not", "never", "no longer", "stop", "skip", "avoid", "without", "no need to", "not to", "dont",
     "should not", "must not", "need not", "shouldnt", "instead of just", "rather than just")
_cue("new", None, "but", "but rather", "but instead", "instead", "with", "by", "and instead", "so", "and")
_cue("anchor", "before", "before", "prior to", "until", "ahead of", "before you", "first before")
_cue("anchor", "after", "after", "once", "as soon as", "following", "when done", "after you",
     "once you", "when you are done", "when you have finished", "when you finish", "after you have")
_cue("when", None, "when", "while", "whenever", "each time", "every time", "if", "during")
_cue("then", None, "then", "and then", "after that", "afterwards", "afterward", "and after that")
_cue("drop", None, "so that", "because", "since", "so i can", "so that i can", "as i", "or else")

#: words that open an instruction and carry no content of its own
OPENERS = tuple(tuple(p.split()) for p in sorted((
    "next time", "from now on", "in future", "in the future", "going forward", "always", "please", "ok", "okay",
    "so", "also", "hey", "robot", "well", "and", "make sure that you", "make sure you", "make sure to",
    "make sure that", "make sure", "be sure to", "try to", "remember to", "you should have", "you should",
    "you need to", "you have to", "you must", "you ought to", "you are supposed to", "you are meant to",
    "it should have", "it should", "it needs to", "it has to", "it must", "it ought to", "the robot should have",
    "the robot should", "the robot needs to", "the robot has to", "the robot must", "the robot ought to",
    "he should", "she should", "i want you to", "i would like you to", "i need you to", "can you",
    "could you", "would you", "will you", "you could", "you can", "you would", "you might", "just", "simply",
    "you", "it", "to", "the robot", "better", "you had better", "please just", "first of all", "actually",
    "rather", "instead", "let us", "you will", "it will", "do", "go", "ought to", "should", "need to",
    "have to", "must", "would be better to", "would be better if you", "it would be better if you",
    "it would be better to", "i think", "i think you should", "maybe", "perhaps", "add a step to",
    "add a step that", "add", "finish by", "end by", "finish with", "end with", "you forgot to", "forgot to",
    "remember to", "please remember to", "fix that", "fix it"), key=len, reverse=True))

#: the positions a new step may be said to take, without an anchor
FIRST = frozenset(("first", "firstly", "beforehand", "start"))
LAST = frozenset(("finally", "lastly", "end", "last", "afterwards", "afterward", "finish"))
ALSO = frozenset(("also", "too", "additionally", "well"))


@dataclass
class Phrase:
    role: str                        # new | old | anchor | when
    words: tuple[str, ...]
    side: str | None = None          # anchors: before | after


@dataclass
class Draft:
    phrases: list[Phrase] = field(default_factory=list)
    evidence: list[tuple[str, ...]] = field(default_factory=list)    # descriptions: what went wrong
    subject: tuple[str, ...] = ()          # "the second fork should ...": what the phrases are about
    first: bool = False
    last: bool = False
    also: bool = False
    replace_cue: bool = False

    def of(self, role: str) -> list[Phrase]:
        return [p for p in self.phrases if p.role == role]


def cue_words() -> set[str]:
    """Every word the reader looks for: the speller's vocabulary includes them ("affter" is "after")."""
    from .segment import INSTRUCTION_CUES
    out = {w for key in CUES for w in key} | {w for op in OPENERS for w in op} | {w for c in INSTRUCTION_CUES for w in c}
    return out | FIRST | LAST | ALSO


def strip_openers(words: tuple[str, ...]) -> tuple[str, ...]:
    changed = True
    while changed and words:
        changed = False
        if words[0] == ",":
            words, changed = words[1:], True
            continue
        for op in OPENERS:
            if words[:len(op)] == op and len(words) > len(op):
                words, changed = words[len(op):], True
                break
    return words


#: what went wrong said as what was left out: "you forgot to lower your arms" asks to lower them
MISSED = tuple(tuple(p.split()) for p in ("forgot to", "forget to", "did not", "didnt", "never", "failed to",
                                          "forgot the", "is missing", "was missing", "missed"))


def _imperative(words: tuple[str, ...]) -> bool:
    """A piece that gives an order: it opens (after "please", "so", "then" ...) with a verb."""
    from .wordforms import verb_lemma
    ws = strip_openers(words)
    return bool(ws) and (ws[0] in _VERBISH or verb_lemma(ws[0]) in _VERBISH) \
        and ws[0] not in ("go", "do", "keep", "make", "turn")


def _missed(words: tuple[str, ...]) -> tuple[str, ...]:
    for i in range(len(words)):
        for m in MISSED:
            if tuple(words[i:i + len(m)]) == m:
                rest = words[i + len(m):]
                from .wordforms import verb_lemma
                if rest and m[-1] in ("the",):
                    rest = tuple(w for w in rest if w not in ("part", "step", "bit"))
                if m in (("is", "missing"), ("was", "missing")):
                    rest = tuple(w for w in words[:i] if w not in ("the", "final", "last", "step", "part"))
                if rest:
                    return (verb_lemma(rest[0]),) + tuple(rest[1:])
    return ()


def read(clauses: list[Clause]) -> Draft:
    d = Draft()
    for c in clauses:
        if c.kind == "question":              # "why are your arms still up?": said of what went wrong
            d.evidence.append(c.words)
            continue
        if c.kind == "description":
            missed = _missed(c.words)
            if missed:
                _read_clause(missed, d)
                continue
            pieces = _pieces(c.words)          # "once you are upright again, lower your arms": an order in it
            orders = [p for p in pieces if _imperative(p)]
            if orders and len(pieces) > 1:
                for p in pieces:
                    if p in orders:
                        _read_clause(p, d)
                    else:
                        d.evidence.append(p)
            else:
                d.evidence.append(c.words)
            continue
        if c.kind != "instruction":
            continue
        _read_clause(c.words, d)
    return d


#: words that mark an instruction wherever they stand, and say nothing of what to do
MARKERS = tuple(tuple(p.split()) for p in ("next time", "from now on", "in future", "in the future",
                                           "going forward", "in the next time", "the next time"))


def _without_markers(words: tuple[str, ...]) -> list[str]:
    out: list[str] = []
    i = 0
    while i < len(words):
        for m in MARKERS:
            if tuple(words[i:i + len(m)]) == m:
                i += len(m)
                break
        else:
            out.append(words[i])
            i += 1
    return out


SUBJECT_VERBS = frozenset("should must needs need has have ought is are goes go was were belongs belong "
                          "has to shouldnt can could would will".split())


def _subject_taken(ws: list[str], d: Draft) -> list[str]:
    """"The second fork should not be placed on the first fork but beside it": the thing said first is what
    the phrases after it are about (kept in ``d.subject``), not a phrase of its own."""
    if not ws or ws[0] in ("you", "it", "i", "he", "she", "they", "we", "robot", "please", "then", "when"):
        return ws
    if ws[:2] == ["the", "robot"]:
        return ws
    for k in range(1, min(len(ws), 5)):
        if ws[k] in SUBJECT_VERBS:
            head = ws[:k]
            if head and head[0] in ("the", "a", "both", "your", "my", "all") or len(head) <= 3 and k > 0:
                if any(w in _VERBISH for w in head):
                    return ws
                d.subject = tuple(head)
                return ws[k:]
            return ws
    return ws


def _pieces(words: tuple[str, ...]) -> list[tuple[str, ...]]:
    out, cur = [], []
    for w in words:
        if w == ",":
            if cur:
                out.append(tuple(cur))
            cur = []
        else:
            cur.append(w)
    if cur:
        out.append(tuple(cur))
    return out


def _read_clause(words: tuple[str, ...], d: Draft) -> None:
    from .segment import kind_of
    kept = []
    for piece in _pieces(words):          # "the robot moved the knife forward, it should have ...": evidence first
        if kind_of(piece, False, _VERBISH) == "description" and not set(piece) & _INSTRUCTING:
            missed = _missed(piece)
            if missed:
                kept.extend(missed + (",",))
            else:
                d.evidence.append(piece)
        else:
            kept.extend(piece + (",",))
    ws = _without_markers(tuple(kept[:-1]))
    ws = _subject_taken(ws, d)
    lower = set(ws)
    d.first |= bool(lower & FIRST) or _has(ws, ("at", "the", "start")) or _has(ws, ("at", "the", "beginning"))
    d.last |= bool(lower & LAST) or _has(ws, ("at", "the", "end"))
    d.also |= bool(lower & ALSO)
    # "replace X with Y" / "swap X for Y" / "change X to Y"
    from .wordforms import verb_lemma
    lemmas = [verb_lemma(w) for w in ws]
    for verb, joint in (("replace", ("with", "by", "for")), ("swap", ("for", "with")), ("substitute", ("for",)),
                        ("change", ("to", "into"))):
        if verb in lemmas:
            i = lemmas.index(verb)
            j = next((k for k in range(i + 1, len(ws)) if ws[k] in joint), None)
            if j is not None:
                head = tuple(ws[:i])
                old = _clean(tuple(w for w in ws[i + 1:j] if w not in ("that", "it", "this")))
                if not old and head:                # "the part where you move it forward, change that to ...",
                    old, head = _clean(tuple(w for w in head if w not in _PART)), ()   # "... should be replaced"
                    while old and old[-1] in ("should", "be", "must", "needs", "to", "has", "is"):
                        old = old[:-1]
                if head:
                    _split(head, d)
                d.phrases.append(Phrase("old", old))
                d.phrases.append(Phrase("new", _clean(tuple(ws[j + 1:]))))
                d.replace_cue = True
                return
    _split(tuple(ws), d)


def _split(ws: tuple[str, ...], d: Draft) -> None:
    role, side = "new", None
    cur: list[str] = []
    pieces: list[Phrase] = []
    i = 0
    while i < len(ws):
        hit = None
        for n in (5, 4, 3, 2, 1):
            key = tuple(ws[i:i + n])
            if len(key) == n and key in CUES:
                hit = (key, CUES[key])
                break
        if ws[i] == ",":
            if cur:
                pieces.append(Phrase(role, tuple(cur), side))
            cur = []
            role, side = ("new" if role in ("old", "anchor", "when", "drop") else role), None
            i += 1
            continue
        if hit is not None and not _inside_name(ws, i, hit[0]):
            key, (new_role, new_side) = hit
            if key == ("and",) and not _starts_vp(ws, i + 1):
                cur.append(ws[i])
                i += 1
                continue
            if key in (("with",), ("by",)) and role != "old":
                cur.append(ws[i])
                i += 1
                continue
            if key == ("not",) and cur and cur[-1] in ("do", "does", "did", "should", "must", "can", "will", "would"):
                cur.pop()
            if cur:
                pieces.append(Phrase(role, tuple(cur), side))
            cur = []
            if new_role == "then":
                if pieces:
                    prev = pieces[-1]
                    pieces[-1] = Phrase(prev.role if prev.role != "new" else "then_first", prev.words, prev.side)
                role, side = "then_second", None
            else:
                role, side = new_role, new_side
                if key in (("instead",), ("rather",)) or new_role == "old" and key in (("instead", "of"), ("rather", "than")):
                    d.replace_cue = True
            i += len(key)
            continue
        cur.append(ws[i])
        i += 1
    if cur:
        pieces.append(Phrase(role, tuple(cur), side))
    for k, p in enumerate(pieces):
        words = _clean(p.words)
        if p.role == "anchor" and words in (("that",), ("this",), ("it",), ("then",)) and k > 0:
            prev = d.phrases.pop() if d.phrases and d.phrases[-1].words == _clean(pieces[k - 1].words) else None
            if prev is not None:                # "the part where you dump the plate - before that, ..."
                d.phrases.append(Phrase("anchor", tuple(w for w in prev.words if w not in _PART) or prev.words,
                                        p.side))
            continue
        if not words or p.role == "drop":
            continue
        d.phrases.append(Phrase(p.role, words, p.side))


def _inside_name(ws, i, key) -> bool:
    """"left of", "next to", "in front of": cue-looking words that belong to a place ("by the plate")."""
    return key == ("by",) and i + 1 < len(ws) and ws[i + 1] in ("the", "a")


def _starts_vp(ws, i) -> bool:
    from .wordforms import verb_lemma
    if i >= len(ws):
        return False
    w = ws[i]
    if w in ("the", "a", "an", "my", "your", "his", "her", "it", "then", "me"):
        return w == "then"
    return w in _VERBISH or verb_lemma(w) in _VERBISH


_PART = frozenset(("the", "part", "where", "bit", "step", "in", "which", "that", "you", "when"))
"""Words that point at a step ("the step where you ..."), dropped from the step's phrase."""

_INSTRUCTING = frozenset(("should", "must", "need", "needs", "have", "has", "ought", "instead", "rather",
                         "not", "never", "please", "sure", "always", "better", "supposed"))

_VERBISH = frozenset("put place set lay move bring push take pick lower raise lift drop hold grab stand crouch "
                     "squat tip dump empty throw pull remove leave give hand pass carry slide release let find "
                     "locate get clear turn go keep make do".split())


def _clean(words: tuple[str, ...]) -> tuple[str, ...]:
    words = strip_openers(tuple(w for w in words if w != ","))
    while words and words[-1] in ("please", "thanks", "too", "also", "instead", "again", "then", "first",
                                  "finally", "next", "time", "as", "well", "ok", "okay", "and", "just",
                                  "lol", "now", "on"):
        if words[-1] == "on" and len(words) >= 3 and words[-3:] != ("from", "now", "on"):
            break
        if words[-1] in ("first", "next", "other") and len(words) >= 2 and words[-2] in ("the", "a", "to"):
            break                                  # "next to the first": a thing, not a time
        if words[-3:] == ("from", "now", "on"):
            words = words[:-3]
            continue
        if words[-2:] == ("next", "time"):
            words = words[:-2]
            continue
        words = words[:-1]
    return words


def _has(ws, cue) -> bool:
    n = len(cue)
    return any(tuple(ws[i:i + n]) == cue for i in range(len(ws) - n + 1))
