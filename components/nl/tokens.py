"""From an utterance to the tokens the utterance grammar reads.

The grammar (``grammars/utterance.lark``) is written over word *categories*, not characters: ``VERB``
(an action verb, any form but the -ing form), ``VING``, ``AGENT``, ``OBJ``, ``DIR``, ``BODY``, ``WORD`` (a
known non-structural word), ``NEW`` (an unknown word), and the structural words (``WHEN``, ``REPLACE``,
``INSTEAD_OF``, ...). This module makes them: contractions are opened, case and punctuation dropped,
fillers ("please", "can you") and determiners removed, multi-word names and keywords joined (longest match
first), pronouns resolved ("me" is the speaker, "it" the object last mentioned), and "do" followed by
unknown words becomes one ``GENERIC`` token naming an action the lexicon has no frame for ("do action 0
with the ball and andy"). Every token remembers where it came from, for error messages.
"""

from __future__ import annotations

import copy
import re
from dataclasses import dataclass, field
from typing import Callable, Iterable

from minidiarc.agent.errors import NotUnderstoodError
from minidiarc.agent.terms import Compound, Const, Term
from minidiarc.agent.vocabulary import SELF

from .lexicon import CATEGORY_OF_TYPE, Learned, Lexicon, words_name

NP_TYPES = frozenset(("AGENT", "OBJ", "DIR", "BODY"))
NOT_SALIENT_AFTER = frozenset(("on",))
"""An object said right after these words (a destination: "put it on the table") does not become "it"."""


@dataclass(slots=True)
class Tok:
    type: str
    value: object            # a term for noun phrases, a lemma for verbs, the word(s) otherwise
    text: str                # the words as said
    pos: int                 # character offset in the utterance
    form: str = ""           # verbs: base / s / ing; pronouns: "pronoun"
    args: tuple = ()         # GENERIC: the argument tokens
    end: int = -1            # character offset just after the words
    arity: int | None = None  # GENERIC: how many arguments the named script takes, when known

    def __post_init__(self):
        if self.end < 0:
            self.end = self.pos + len(self.text)

    def __repr__(self):
        return f"{self.type}({self.text!r})"


# --- structural words ------------------------------------------------------------------------------
# phrase (words after determiners are dropped) -> tokens it becomes; [] drops it

_KEYWORDS: dict[str, list[tuple[str, str]]] = {}


def _kw(token: str | None, *phrases: str, value: str | None = None) -> None:
    for p in phrases:
        _KEYWORDS[p] = [] if token is None else [(token, value or p)]


_kw("WHEN", "when", "whenever", "every time", "each time")
_kw("WHILE", "while", "during")
_kw("BEFORE", "before", "prior to")
_kw("AFTER", "after", "once", "as soon as")
_kw("IF", "if")
_kw("FAIL", "fail", "fails", "failed", "do not manage to", "does not manage to", "fail in")
_kw("CANNOT", "can not", "could not", "are unable to", "is unable to", "am unable to", "are not able to")
_kw("SUCCESSFULLY", "successfully", "with success")
_kw("COMMA", ",")
_kw("AND", "and", "and then")
_kw("WITH", "with", "by")
_kw("AT_ONCE", "at same time", "at once", "simultaneously", "all at once")
_kw("INSTEAD_OF", "instead of", "rather than", "in place of")
_kw("ISLIKE", "is like", "is just like", "is same as", "is exactly like", "is similar to", "is almost like",
    "works like", "is done like")
_kw("WITHOUT", "without", "but without", "except without", "except", "except for")   # "... except release it"
_kw("BUT", "but", "except that", "except you")
_kw("MAKE_SURE", "make sure", "make sure to", "be sure to", "ensure", "remember to", "do not forget to",
    "make certain", "see to it")
_kw("MODAL", "must", "should", "need to", "needs to", "have to", "has to", "got to", "ought to", "will have to",
    "are supposed to", "is supposed to", "are required to", "is required to")
_kw("DONT", "do not", "does not", "did not", "never", "must not", "should not", "must never", "may not",
    "will not", "are not supposed to")
_kw("ASSUME", "assume", "expect", "believe", "think")
_kw("INSERT", "insert", "add", "add step", "include", "put in")
_kw("REMOVE", "remove", "skip", "omit", "leave out", "delete", "get rid of", "forget about", "stop")
_kw("REPLACE", "replace", "exchange")
_kw("START_LOC", "first", "at start", "at beginning", "at first", "in beginning", "to begin with",
    "first of all", "before anything else", "before everything else", "to start with")
_kw("END_LOC", "at end", "finally", "last", "lastly", "in end", "at last", "after everything else",
    "afterwards", "at very end", "in end")
_kw("DESCRIBE", "describe how to", "describe how you", "explain how to", "explain how you", "tell me how to",
    "tell me how you", "show me how to", "show me how you", "how do you", "how would you", "how to",
    "how can you", "how will you", "describe", "explain", "what do you do to", "what steps do you take to",
    "what are steps to", "what are steps of", "explain what you do to", "tell me what you do to",
    "describe what you do to", "what do you do when you")
_kw("CONDKIND", "pre condition", "precondition", "pre conditions", "preconditions", "requirement",
    "condition before", value="pre")
_kw("CONDKIND", "operating condition", "operating conditions", "condition while", "overall condition",
    "overall conditions", "during condition", "maintenance condition", value="operating")
_kw("CONDKIND", "effect", "post condition", "postcondition", "success condition", "success post condition",
    "success effect", "effects", "post conditions", value="post")
_kw("CONDKIND", "failure condition", "failure effect", "failure post condition", "failure postcondition",
    "effect of failure", "failure effects", value="failure")
_kw("WH", "what", "which", "who", "whom")
_kw("WHERE", "where", "where is", "where are", "where am", "where have you put", "where did you leave",
    "where did you put", "where can i find", "do you know where")
_kw("UNDO_TO", "undo last change to", "undo change to", "undo changes to", "undo last change of",
    "undo your last change to", "revert last change to", "revert change to", "take back last change to")
_kw("USE_OLD", "use old way of", "use old way to", "use old version of", "go back to old way of",
    "go back to old version of", "use previous version of", "use previous way of", "revert to old way of",
    "use original version of", "use original way of", "go back to old way to", "use old way for",
    "go back to old", "use old", "use original")
_TEACHERS = ("", "i will", "i will now", "i am going to", "i am gonna", "i want to", "i would like to", "let me",
             "i can", "i shall", "i need to", "we will", "we are going to", "let us", "i will try to",
             "i am about to", "i could")
"""How a person says they are about to teach ("I'm going to", "let me"): with a teaching verb and a way to
name the action (below) they open a lesson, whatever the combination."""
_TEACH_VERBS = {"teach you": ("how to", "to", "how you", "how", ""), "show you": ("how to", "how you", "how")}
_kw("TEACH", *(f"{who} {verb} {how}".strip() for who in _TEACHERS for verb, hows in _TEACH_VERBS.items()
               for how in hows))
_kw("TEACH", "learn how to", "learn to", "here is how to", "here is how you", "you will learn how to",
    "you will learn to", "you are going to learn how to", "you are going to learn to", "watch how to",
    "time to learn how to", "let us learn how to", "now learn how to", "i am teaching you how to",
    "i am teaching you to", "i am showing you how to", "i will explain how to", "i will explain to you how to")
_kw("TAUGHT", "is how you", "is how to", "is how i", "is way you", "is way to", "and is how you", "and is how to",
    "is how you do", "now you know how to", "you know how to", "you now know how to", "is how you can", "are steps to", "are steps of", "were steps to",
    "was how to", "was how you")
_kw("KNOWHOW", "do you know how to", "do you know how", "can you", "are you able to", "do you know to",
    "are you capable of", "is it possible for you to", "do you understand how to", "do you remember how to")
_kw("FORGET_THAT", "forget", "you can forget", "it is no longer true", "it is not true", "it is not the case",
    "do not believe", "no longer believe")      # "that" after them is dropped as a determiner
_kw("FORGET", "forget how to", "forget how you", "forget about how to", "unlearn", "stop knowing how to",
    "forget what you do to", "forget how")
_kw("FROM", "from")
_kw("TO", "to", "so that you can", "in order to")
_kw("YOU", "you")
_kw("HAVE", "have", "has")
_kw("WANT", "want", "would like", "wish")
_kw("NOLONGER", "no longer", "not anymore", "not any more", "no more")
# fillers
_kw(None, "please", "also", "then", "just", "always", "actually", "kindly", "now", "from now on", "again",
    "next time", "in future", "each time you do it")
_kw(None, "both", "both of", "all", "all of", "each", "each of", "every one of")    # "lower both (of your) arms"
_START_FILLERS = ("everyone", "everybody",
                  "can you please", "could you", "would you", "will you", "would you please", "could you please",
                  "can you please", "i want you to", "i would like you to", "i need you to", "robot", "hey",
                  "ok", "okay", "so", "well", "alright", "right so", "oh", "hi", "hello", "ok so", "now then",
                  "next", "after that", "and then", "then", "now", "and", "and now", "let us", "shall we", "let us now",
                  "would you mind", "would you mind please", "do you mind", "how about")
_ASKING_FILLERS = frozenset(tuple(f.split()) for f in (
    "tell me", "please tell me", "can you tell me", "could you tell me", "could you please tell me",
    "would you tell me", "do you know", "i wonder", "i want to know", "i would like to know"))
"""Openers of a question said as a request ("tell me what you see", "I wonder who is holding the knife"):
fillers only before a question word."""
_QUESTION_WORDS = frozenset(("what", "who", "which", "whom", "where"))
_GERUND_FILLERS = frozenset(tuple(f.split()) for f in ("would you mind", "would you mind please", "do you mind",
                                                       "how about"))
"""Fillers after which an order is said with its verb's -ing form ("would you mind standing up")."""
_DETERMINERS = frozenset(("the", "a", "an", "your", "my", "his", "their", "its", "this", "that", "these",
                          "those", "some", "our"))
AUX_WORDS = frozenset(("be", "is", "are", "am", "being", "been", "will", "would", "can", "could", "shall",
                        "may", "might", "still", "necessarily", "definitely", "really", "do", "does", "did",
                        "not", "was", "were", "keep", "stay", "remain", "end", "up", "there", "true", "it",
                        "longer", "anymore", "need", "needs", "no", "mean", "means", "sure"))
_OBJ_PRONOUNS = frozenset(("it", "them", "object", "thing", "one", "objects", "things"))
_SPEAKER = frozenset(("me", "i", "myself"))
_THIRD = frozenset(("him", "her"))
_REQUESTS = frozenset(("DESCRIBE", "FORGET", "UNDO_TO", "USE_OLD", "REMOVE", "REPLACE", "INSERT", "WHEN", "CAUSE",
                       "MAKE_SURE", "START_LOC", "END_LOC", "AT_ONCE", "TEACH"))
"""What may follow "can you" in a request that is no question of know-how ("can you describe how to ...")."""
_PERCEIVING = frozenset(("see", "hear", "feel", "smell"))
"""Verbs of perception: "can you see the knife?" asks whether the robot does, not whether it knows how."""
_RELAY = frozenset(("tell", "ask", "get"))
"""Verbs that pass a request on to someone: "tell shafer to stand up" is having shafer stand up."""
_WITH_AFTER = frozenset(("VERB", "VING", "NEW", "WORD", "OBJ", "BODY", "DIR"))
"""What "with" may follow inside a verb phrase when a person or robot comes after it ("dance with shafer")."""

_CONTRACTIONS = {"can't": ["can", "not"], "cannot": ["can", "not"], "won't": ["will", "not"],
                 "shan't": ["shall", "not"], "let's": ["let", "us"]}
_UNMARKED = {"cannot": ("can", "not"), "thats": ("that", "is"), "whats": ("what", "is"), "dont": ("do", "not"),
             "doesnt": ("does", "not"), "didnt": ("did", "not"), "cant": ("can", "not"), "wont": ("will", "not"),
             "isnt": ("is", "not"), "arent": ("are", "not"), "im": ("i", "am"), "youre": ("you", "are"),
             "ive": ("i", "have"), "lets": ("let", "us"), "theres": ("there", "is"), "heres": ("here", "is"),
             "wasnt": ("was", "not"), "shouldnt": ("should", "not"), "couldnt": ("could", "not"),
             "wouldnt": ("would", "not"), "havent": ("have", "not"), "youll": ("you", "will")}
"""Words that open without an apostrophe, as people type them ("thats it", "dont"): none is a word itself."""
_IS_S = frozenset(("it's", "what's", "that's", "there's", "he's", "she's", "who's", "where's", "here's"))


def _split_word(w: str) -> list[str]:
    """One matched word (letters, digits, '_' and apostrophes) as the words it stands for, lower case."""
    if w and "'" not in w:                  # the common case: only the unmarked contractions open
        w = w.lower()
        return list(_UNMARKED[w]) if w in _UNMARKED else [w]
    return _split_apostrophe(w)


def _split_apostrophe(w: str) -> list[str]:
    """The general rule of :func:`_split_word` (tests compare the fast path with it on every word)."""
    w = w.lower().strip("'")
    if w in _CONTRACTIONS:
        return list(_CONTRACTIONS[w])
    if w.endswith("n't"):
        return [w[:-3], "not"]
    for suffix, word in (("'re", "are"), ("'m", "am"), ("'ll", "will"), ("'ve", "have"), ("'d", "would")):
        if w.endswith(suffix):
            return [w[: -len(suffix)], word]
    if w.endswith("'s"):
        return [w[:-2], "is"] if w in _IS_S else [w[:-2]]
    w = w.replace("'", "")
    if w in _UNMARKED:
        return list(_UNMARKED[w])
    return [w] if w else []


_WORD_RE = re.compile(r"[A-Za-z0-9_']+|,")


def words_of(text: str) -> list[tuple[str, int]]:
    """The words of ``text`` (lower case, contractions opened, punctuation but commas dropped) and offsets."""
    return [(w, p) for w, p, _ in spans_of(text)]


def spans_of(text: str) -> list[tuple[str, int, int]]:
    """:func:`words_of` with each word's end offset too (the end of what was said, so a token's end needs
    no second regex match). Understanding computes these once per utterance, for the fixed-phrase lookup
    and the tokenizer both."""
    out = []
    append = out.append
    for m in _WORD_RE.finditer(text):
        g = m.group()
        if "'" not in g:                    # the fast path of _split_word, inlined
            w = g.lower()
            if w in _UNMARKED:
                for part in _UNMARKED[w]:
                    append((part, m.start(), m.end()))
            else:
                append((w, m.start(), m.end()))
        else:
            start, end = m.start(), m.end()
            for w in _split_apostrophe(g):
                if w:
                    append((w, start, end))
    return out


@dataclass
class WordTables:
    """The tables the tokenizer matches against, built once per lexicon."""
    lexicon: Lexicon
    phrases: dict = field(default_factory=dict)        # first word -> [(tuple of words, [(type, value)])]
    known: frozenset = frozenset()
    entries: dict = field(default_factory=dict)        # first word -> [(length, words, said, [(type, term, lazy)])]
    constant_first: frozenset = frozenset()            # the first words of the constants' phrases

    @classmethod
    def build(cls, lexicon: Lexicon) -> "WordTables":
        v = cls(lexicon)
        table: dict[tuple, list] = {}
        for p, toks in _KEYWORDS.items():
            table[tuple(p.split()) if p != "," else (",",)] = toks
        for words, name in lexicon.constant_phrases.items():
            typ = lexicon.type_of(name)
            table[words] = [(CATEGORY_OF_TYPE.get(typ, "OBJ"), name)]
        for fname, fwords in lexicon.functions.items():
            for w in fwords:
                table[tuple(w.split())] = [("TOWARD", fname)]
        for words, toks in table.items():
            v.phrases.setdefault(words[0], []).append((words, toks))
        for lst in v.phrases.values():
            lst.sort(key=lambda e: -len(e[0]))
        # the same, ready to emit: (length, words, as said, [(type, value, make a Const when said)]) with
        # noun phrases' constants made once here (terms are immutable, so every token may share them); a
        # name no Const accepts is left to fail when said, as it always has
        v.entries = {first: [(len(words), words, " ".join(words), [_emitted(typ, value) for typ, value in toks])
                             for words, toks in lst]
                     for first, lst in v.phrases.items()}
        v.constant_first = frozenset(words[0] for words in lexicon.constant_phrases)
        known = set(lexicon.words) | set(lexicon.verb_forms) | set(AUX_WORDS) | set(_DETERMINERS)
        known |= {w for p in _KEYWORDS for w in p.split()} | _OBJ_PRONOUNS | _SPEAKER | _THIRD
        known |= {w for words in lexicon.constant_phrases for w in words}
        v.known = frozenset(known)
        return v

    def with_constants(self, lexicon: Lexicon, names: Iterable[str]) -> "WordTables":
        """The tables of ``lexicon``, which is this one's lexicon with the constants ``names`` added,
        without building them anew: only the lists of the new phrases' first words change. Built anew
        after all when a new phrase is one the tables hold already (the full build settles which wins)."""
        phrases, entries = dict(self.phrases), dict(self.entries)
        added: set[str] = set()
        firsts: set[str] = set()
        for name in names:
            typ = lexicon.type_of(name)
            for words in (tuple(ph.split()) for ph in lexicon.constants[name][1]):
                if not words or any(w == words for w, _ in phrases.get(words[0], ())):
                    return WordTables.build(lexicon)
                lst = sorted([*phrases.get(words[0], ()), (words, [(CATEGORY_OF_TYPE.get(typ, "OBJ"), name)])],
                             key=lambda e: -len(e[0]))
                phrases[words[0]] = lst
                entries[words[0]] = [(len(w), w, " ".join(w), [_emitted(t, v) for t, v in toks]) for w, toks in lst]
                added.update(words)
                firsts.add(words[0])
        return WordTables(lexicon, phrases, self.known | added, entries, self.constant_first | firsts)


_ANYTHING = frozenset(("anything", "something"))
_ASKING = frozenset(("are", "is", "am", "do", "does"))


def _anything_asked(toks: list[Tok]) -> list[Tok]:
    """A yes-or-no question about anything ("are you holding anything?", "do you see something?", "is
    anything on the table?") asks what: the tokens of "what are you holding" (the robot names it, or says
    there is none)."""
    if len(toks) < 3 or toks[0].type not in ("WORD", "VERB") or toks[0].value not in _ASKING:
        return toks
    at = [i for i, t in enumerate(toks) if t.type in ("WORD", "NEW") and t.value in _ANYTHING]
    if len(at) != 1 or at[0] == 0:
        return toks
    t = toks[at[0]]
    return [Tok("WH", "what", t.text, t.pos, end=t.end), *toks[:at[0]], *toks[at[0] + 1:]]


def _there_dropped(toks: list[Tok]) -> list[Tok]:
    """"Is there a knife on the table?", "what is there on the table?": the same questions without "there"
    ("is a knife on the table?", "what is on the table?")."""
    start = 1 if toks and toks[0].type == "WH" else 0
    if len(toks) > start + 2 and toks[start].value in ("is", "are") and toks[start + 1].value == "there" \
            and toks[start + 1].type in ("WORD", "NEW"):
        return toks[:start + 1] + toks[start + 2:]
    return toks


_LESSON_KINDS = frozenset(("trick", "skill", "action", "task", "behavior", "behaviour", "move", "thing",
                           "game", "exercise", "routine", "dance", "gesture"))
_NAMING = frozenset(("called", "named", "known"))


def _condition_to(toks: list[Tok]) -> list[Tok]:
    """"To pick up the knife(,) you must see it": what must hold before the action, said as "before you pick
    up the knife you must see it" (a step said after "to X," is still a lesson: "to wave, raise your arms")."""
    if len(toks) < 5 or toks[0].type != "TO" or toks[1].type not in ("VERB", "GENERIC"):
        return toks
    for i in range(2, len(toks) - 2):
        t = toks[i]
        if t.type in ("WHEN", "BEFORE", "AFTER", "IF", "WHILE"):
            return toks
        if t.type == "YOU" and toks[i + 1].type == "MODAL" and toks[i + 2].value in ("be", "see", "have", "hold"):
            first = toks[0]
            return [Tok("BEFORE", "before", first.text, first.pos, end=first.end),
                    Tok("YOU", "you", first.text, first.pos, end=first.end), *toks[1:]]
    return toks


def _not_instead(toks: list[Tok]) -> list[Tok]:
    """"Move it toward me, not forward": ", not" after an order is "instead of"."""
    for i in range(1, len(toks) - 2):
        if toks[i].type == "COMMA" and toks[i + 1].type in ("WORD", "NEW") and toks[i + 1].value == "not" \
                and any(t.type in ("VERB", "GENERIC") for t in toks[:i]):
            t = toks[i + 1]
            return toks[:i] + [Tok("INSTEAD_OF", "instead of", t.text, t.pos, end=t.end)] + toks[i + 2:]
    return toks


def _lesson_named(toks: list[Tok]) -> list[Tok]:
    """"Let me teach you a new trick called wave", "I will show you a skill named bow": the lesson is
    on what the name names ("how to wave"); the words that say it is a trick go."""
    for i, t in enumerate(toks[:-2]):
        if t.type != "TEACH":
            continue
        j = i + 1
        while j < len(toks) and toks[j].value in ("new", "another", "little", "simple", "cool", "nice"):
            j += 1
        if j + 1 < len(toks) and toks[j].value in _LESSON_KINDS:
            k = j + 1
            if toks[k].value in _NAMING:
                k += 1 + (k + 1 < len(toks) and toks[k + 1].value == "as")
            elif toks[k].type == "COMMA":
                k += 1
            else:
                return toks
            if k < len(toks):
                return toks[:i + 1] + toks[k:]
        return toks
    return toks


_REWRITES = (_there_dropped, _anything_asked, _lesson_named, _condition_to, _not_instead)
"""The sentences said another way, in turn, before the context rules: each a function of the tokens."""


def _emitted(typ: str, value: str) -> tuple[str, object, bool]:
    if typ not in NP_TYPES:
        return typ, value, False
    try:
        return typ, Const(value), False
    except ValueError:
        return typ, value, True


_DROPPED = _DETERMINERS - {"that"}
"""Determiners the tokenizer drops always ("that" only when the utterance is more than that word)."""


class Tokenizer:
    def __init__(self, lexicon: Lexicon):
        self.lexicon = lexicon
        self.vocab = WordTables.build(lexicon)
        self._start_fillers = sorted((tuple(f.split()) for f in _START_FILLERS), key=lambda t: -len(t))
        self._fillers_by_first: dict[str, list[tuple[str, ...]]] = {}
        for f in self._start_fillers:                 # longest first within each first word, as above
            self._fillers_by_first.setdefault(f[0], []).append(f)

    def with_constants(self, lexicon: Lexicon, names: Iterable[str]) -> "Tokenizer":
        """This tokenizer for ``lexicon``: its own lexicon with the constants ``names`` added."""
        out = copy.copy(self)
        out.lexicon, out.vocab = lexicon, self.vocab.with_constants(lexicon, names)
        return out

    # --- the steps --------------------------------------------------------------------------------

    def strip_fillers(self, words: list[tuple]) -> list[tuple]:
        """``words`` without the fillers and commas at the start ("ok so, can you ..."). One pass with an
        index (never re-slicing the list), so a long run of fillers costs linear time; only the fillers
        that start with the word at hand are tried. ``words`` are (word, ...) tuples: pairs or spans."""
        start, total = 0, len(words)
        by_first = self._fillers_by_first
        while start < total:
            w = words[start][0]
            if w == ",":
                start += 1
                continue
            for f in by_first.get(w, ()):
                n = len(f)
                if total - start > n and tuple(x[0] for x in words[start:start + n]) == f and \
                        not (f[-1] == "you" and words[start + n][0] in ("see", "hold")):
                    start += n
                    break
            else:
                break
        return words[start:]

    @staticmethod
    def _asking_stripped(words: list[tuple]) -> list[tuple]:
        """``words`` without an opener of a question said as a request ("tell me", "I wonder") when a
        question word follows it."""
        for n in (5, 4, 3, 2):
            if len(words) > n and words[n][0] in _QUESTION_WORDS and \
                    tuple(w[0] for w in words[:n]) in _ASKING_FILLERS:
                return words[n:]
        return words

    def tokenize(self, text: str, speaker: str, *, last_object: Term | None = None,
                 last_agent: Term | None = None, last_part: Term | None = None, learned: Learned | None = None,
                 arity: Callable[[str], int | None] | None = None,
                 spans: list[tuple[str, int, int]] | None = None) -> tuple[list[Tok], Term | None, Term | None, Term | None]:
        """The tokens, and the object and the person last mentioned once they are said (for the context).
        ``spans`` are ``spans_of(text)`` when the caller has them already (so they are made once)."""
        if spans is None:
            spans = spans_of(text)
        kept = self.strip_fillers(spans)
        start = len(spans) - len(kept)
        kept = self._asking_stripped(kept)
        gerund = any(0 < len(f) <= start and tuple(x[0] for x in spans[start - len(f):start]) == f
                     for f in _GERUND_FILLERS)
        words = [s for s in kept if s[0] not in _DROPPED]
        if len(words) > 1:
            words = [s for s in words if s[0] != "that"]
        lex = self.lexicon
        vocab = self.vocab
        entries, known, verb_forms = vocab.entries, vocab.known, lex.verb_forms
        if learned is not None and learned.actions:
            learned_verbs, learned_words = learned.verbs(), learned.words()
        else:
            learned_verbs = learned_words = frozenset()
        me = None                                     # Const(speaker), made when first needed
        ws = [s[0] for s in words]
        toks: list[Tok] = []
        append = toks.append
        i, n = 0, len(words)
        while i < n:
            w, pos, end = words[i]
            hit = None
            for k, phrase, said, emit in entries.get(w, ()):
                if k == 1 or tuple(ws[i:i + k]) == phrase:
                    hit = (k, said, emit)
                    break
            if hit is not None:
                k, said, emit = hit
                end = words[i + k - 1][2]
                for typ, value, when_said in emit:
                    append(Tok(typ, Const(value) if when_said else value, said, pos, end=end))
                i += k
                continue
            i += 1
            if w in _OBJ_PRONOUNS:
                append(Tok("OBJ", None, w, pos, "pronoun", end=end))
            elif w == "i":
                me = me or Const(speaker)
                append(Tok("I", me, w, pos, "speaker", end=end))
            elif w in _SPEAKER:
                me = me or Const(speaker)
                append(Tok("AGENT", me, w, pos, "speaker", end=end))
            elif w in _THIRD:
                if w == "her" and i < n and (ws[i] in known and ws[i] not in AUX_WORDS):
                    nxt = ws[i]
                    if nxt in vocab.constant_first or nxt in _OBJ_PRONOUNS:
                        continue      # "her arms": a determiner
                append(Tok("AGENT", None, w, pos, "pronoun", end=end))
            elif w in verb_forms:
                lemma, form = verb_forms[w]
                if form == "ing" and gerund and not toks:      # "would you mind standing up"
                    form = "base"
                append(Tok("VING" if form == "ing" else "VERB", lemma, w, pos, form, end=end))
            elif w in learned_verbs:
                append(Tok("VERB", w, w, pos, "base", end=end))
            elif (w in known or w in learned_words) and not w.isdigit():
                append(Tok("WORD", w, w, pos, end=end))
            else:
                append(Tok("NEW", w, w, pos, end=end))
        for rewrite in _REWRITES:
            toks = rewrite(toks)
        toks = self._context_rules(toks, arity)
        if self.lexicon.groups:
            toks = self._groups(toks)
        last_object, last_agent, last_part = self._resolve(toks, text, last_object, last_agent, last_part)
        return toks, last_object, last_agent, last_part

    def _context_rules(self, toks: list[Tok], arity) -> list[Tok]:
        out: list[Tok] = []
        i, n = 0, len(toks)
        while i < n:
            t = toks[i]
            nxt = toks[i + 1] if i + 1 < n else None
            # "do you", "does andy": an auxiliary, not the action verb
            if t.type == "VERB" and t.value == "do" and nxt is not None and (
                    nxt.type == "YOU" or (nxt.type == "AGENT" and nxt.form != "pronoun") or nxt.form == "speaker"):
                t = Tok("WORD", "do", t.text, t.pos, end=t.end)
            # a question: "are you holding the knife", "is the mug on the table"
            if not out and t.type == "WORD" and t.value in ("are", "is", "am", "do", "does") and nxt is not None \
                    and (nxt.type in ("YOU", "OBJ", "AGENT")):
                t = Tok("QAUX", t.value, t.text, t.pos, end=t.end)
            # "toward you": the robot
            if t.type == "YOU" and out and out[-1].type == "TOWARD":
                t = Tok("AGENT", SELF, t.text, t.pos, end=t.end)
            # "dance with shafer": "with" before a person or robot inside a verb phrase is one of its words
            if t.type == "WITH" and t.text.lower() == "with" and nxt is not None and nxt.type == "AGENT" and out \
                    and out[-1].type in _WITH_AFTER:
                t = Tok("WORD", "with", t.text, t.pos, end=t.end)
            # "have andy pick up the ball": a causative
            if t.type == "HAVE" and nxt is not None and nxt.type == "AGENT" and i + 2 < n and toks[i + 2].type == "VERB":
                t = Tok("CAUSE", "have", t.text, t.pos, end=t.end)
            # "tell andy to pick up the ball", "ask shafer to stand up": the same, said as a request to pass on
            if t.text in _RELAY and nxt is not None and nxt.type == "AGENT" and nxt.form != "speaker" and i + 3 < n \
                    and toks[i + 2].type == "TO" and toks[i + 3].type == "VERB":
                out.extend((Tok("CAUSE", "have", t.text, t.pos, end=t.end), nxt))
                i += 3
                continue
            out.append(t)
            i += 1
            # after "do": verbs are nouns ("do a squat"), unknown words name an action ("do action 0")
            if t.type in ("VERB", "VING") and t.value == "do":
                verbs = i
                while i < n and toks[i].type == "VERB" and (i == verbs or self._do_prefix(toks[verbs:i + 1])):
                    v = toks[i]
                    out.append(Tok("WORD", v.text, v.text, v.pos, end=v.end))
                    i += 1
                j = i
                while j < n and toks[j].type == "NEW":
                    j += 1
                if j == i > verbs and i + 1 < n and toks[i].type == "WITH" and _starts_np(toks, i + 1) \
                        and arity and (arity(words_name(x.text for x in toks[verbs:i])) or 0) > 1:
                    del out[len(out) - (i - verbs):]      # "do the dance with shafer", dance taught: named
                    i = verbs
                if j > i:
                    name_toks = toks[i:j]
                    name = words_name(x.text for x in name_toks)
                    i = j
                    args: list = []
                    want = arity(name) if arity else None
                    if i + 1 < n and toks[i].type == "WITH" and _starts_np(toks, i + 1) and want != 0:
                        i += 1
                        while True:
                            i, arg = _np(toks, i)
                            args.append(arg)
                            if want is not None and len(args) >= want:
                                break
                            if i + 1 < n and toks[i].type in ("COMMA", "AND") and _starts_np(toks, i + 1):
                                i += 1
                                continue
                            if i + 2 < n and toks[i].type == "COMMA" and toks[i + 1].type == "AND" \
                                    and _starts_np(toks, i + 2):
                                i += 2
                                continue
                            break
                    out.pop()
                    said = " ".join(x.text for x in name_toks)
                    last = args[-1] if args else name_toks[-1]
                    out.append(Tok("GENERICING" if t.type == "VING" else "GENERIC", name,
                                   f"{t.text} {said}", t.pos, t.form, tuple(args), last.end, want))
        # "can you describe how to ...", "can you have andy ...": a polite request, not a question
        if len(out) > 1 and out[0].type == "KNOWHOW" and out[0].value == "can you" and out[1].type in _REQUESTS:
            out = out[1:]
        # "can you see the knife": with a verb of perception "can" asks what is, as "do" does
        elif len(out) > 1 and out[0].type == "KNOWHOW" and out[0].value == "can you" and out[1].type == "WORD" \
                and out[1].value in _PERCEIVING and self._states_said_with(out[1].value):
            k = out[0]
            out = [Tok("QAUX", "do", "can", k.pos), Tok("YOU", "you", "you", k.end - 3, end=k.end), *out[1:]]
        # commas: none at the ends, no doubles
        cleaned: list[Tok] = []
        for t in out:
            if t.type == "COMMA" and (not cleaned or cleaned[-1].type == "COMMA"):
                continue
            cleaned.append(t)
        while cleaned and cleaned[-1].type == "COMMA":
            cleaned.pop()
        # "... the knife for me": a filler
        if len(cleaned) >= 3 and cleaned[-1].form == "speaker" and cleaned[-2].type == "WORD" \
                and cleaned[-2].value == "for" and cleaned[-3].type in NP_TYPES:
            cleaned = cleaned[:-2]
        return cleaned

    def _states_said_with(self, verb: str) -> bool:
        """Whether a predicate of the lexicon is said with ``verb`` ("see {1}")."""
        return any(t.kind == "verb" and t.items[:1] == (verb,)
                   for p in self.lexicon.predicates.values() for t in p.templates)

    def _do_prefix(self, words: list[Tok]) -> bool:
        """Whether "do" and ``words`` begin a frame said with "do" ("do a squat"): a verb after them that
        does not ("when you do a squat lower your arms") is the next step's."""
        said = tuple(w.text for w in words)
        return any(f.items[:1] == ("do",) and f.literals[1:1 + len(said)] == said
                   for a in self.lexicon.actions.values() for f in a.frames)

    def _groups(self, toks: list[Tok]) -> list[Tok]:
        """Different objects said together ("the fork and the knife", "the knife, the fork and the spoon")
        are one object: the smallest group of the lexicon that holds them all. A list ends with "and"; a
        comma alone ("..., the knife must ...") ends a clause, not a list."""
        out: list[Tok] = []
        i, n = 0, len(toks)
        while i < n:
            ends = _list_end(toks, i)
            names = [t.value.name for t in toks[i:ends + 1] if t.type == "OBJ"] if ends > i else []
            holders = [g for g, members in self.lexicon.groups.items()
                       if len(set(names)) == len(names) > 1 and set(names) <= members]
            if holders:
                group = min(holders, key=lambda g: (len(self.lexicon.groups[g]), g))
                said = " ".join(t.text for t in toks[i:ends + 1])
                out.append(Tok("OBJ", Const(group), said, toks[i].pos, end=toks[ends].end))
                i = ends + 1
                continue
            out.append(toks[i])
            i += 1
        return out

    def _resolve(self, toks: list[Tok], text: str, last_object, last_agent, last_part):
        """Pronouns, left to right: "it" is the object mentioned last (in this utterance or before), or
        the body part mentioned last after a verb that moves only body parts ("raise your arm; now lower
        it")."""
        obj, agent, part = last_object, last_agent, last_part
        part_verbs = self.lexicon.part_verbs

        def visit(t: Tok):
            nonlocal obj, agent, part
            if t.type == "BODY":
                part = t.value
            elif t.type == "OBJ":
                if t.form == "pronoun" and part is not None and prev is not None and prev.type == "VERB" \
                        and prev.value in part_verbs:
                    t.type, t.value = "BODY", part
                elif t.form == "pronoun":
                    if obj is None:
                        raise NotUnderstoodError(
                            text, f"Sorry, I don't understand: I don't know what '{t.text}' refers to.",
                            t.text, t.pos)
                    t.value = obj
                elif not prev_on:
                    obj = t.value
            elif t.type == "AGENT":
                if t.form == "pronoun":
                    if agent is None:
                        raise NotUnderstoodError(
                            text, f"Sorry, I don't understand: I don't know who '{t.text}' is.", t.text, t.pos)
                    t.value = agent
                elif t.value != SELF and t.form != "speaker":
                    agent = t.value
            elif t.type == "TOWARDX":
                for a in t.args:
                    visit(a)
            for a in t.args:
                visit(a)

        prev_on, prev = False, None
        for t in toks:
            visit(t)
            prev_on = t.type == "WORD" and t.value in NOT_SALIENT_AFTER
            prev = t
        return obj, agent, part


def _list_end(toks: list[Tok], i: int) -> int:
    """The index of the last object of a list "A, B and C" starting at ``i``; ``i`` when none starts there."""
    def named(k: int) -> bool:
        return k < len(toks) and toks[k].type == "OBJ" and toks[k].form != "pronoun" and toks[k].value is not None
    if not named(i):
        return i
    k = i
    while named(k + 2) and toks[k + 1].type == "COMMA":
        k += 2
    if named(k + 2) and toks[k + 1].type == "AND":
        return k + 2
    if named(k + 3) and toks[k + 1].type == "COMMA" and toks[k + 2].type == "AND":
        return k + 3
    return i


def _starts_np(toks: list[Tok], i: int) -> bool:
    return i < len(toks) and (toks[i].type in NP_TYPES or toks[i].type == "TOWARD" or toks[i].type == "YOU")


def _np(toks: list[Tok], i: int) -> tuple[int, Tok]:
    t = toks[i]
    if t.type == "TOWARD" and i + 1 < len(toks) and toks[i + 1].type in ("AGENT", "YOU"):
        who = toks[i + 1]
        if who.type == "YOU":
            who = Tok("AGENT", SELF, who.text, who.pos, end=who.end)
        return i + 2, Tok("TOWARDX", t.value, f"{t.text} {who.text}", t.pos, "", (who,), who.end)
    if t.type == "YOU":
        return i + 1, Tok("AGENT", SELF, t.text, t.pos, end=t.end)
    return i + 1, t


def np_term(t: Tok) -> Term:
    """The term a noun-phrase token stands for (after pronouns are resolved)."""
    if t.type == "TOWARDX":
        return Compound(t.value, tuple(np_term(a) for a in t.args))
    return t.value
