"""Stage 1 of understanding: what was typed becomes plain, lower-case, correctly spelled words.

Case and punctuation are folded, contractions opened ("can't" -> "can not"), text-speak said out ("u" ->
"you", "pls" -> "please", "2nd" -> "second"), and each word neither the robot nor English knows is
corrected: first against the robot's own vocabulary (the lexicon's words and the names it knows, by edit
distance with rapidfuzz), then against a general English word list (pyspellchecker's word frequencies).
A correction is a guess: it is kept in :attr:`Normalized.corrections`, so that a reading that rests on one
is asked about before anything is changed. Text-speak and contractions are no guesses.

Later stages never look at the raw text again: data flows one way, from here to segmentation.
"""

from __future__ import annotations

import re
import threading
from dataclasses import dataclass
from typing import Iterable

_TOKEN = re.compile(r"[a-z0-9]+(?:'[a-z]+)*|[.!?;,:]")
_CAMEL = re.compile(r"(?<=[a-z])([a-z])([A-Z])")
_CASED = re.compile(r"[A-Za-z0-9]+(?:'[A-Za-z]+)*|[.!?;,:]")


def _named(cased: list[str], k: int) -> bool:
    """The word at ``k`` is said as a name: capitalized inside a sentence, or called out at either end of
    one ("Kasper, ...", "..., kasper")."""
    w = cased[k]
    if not w[:1].isalpha():
        return False
    first = k == 0 or cased[k - 1] in (".", "!", "?", ";")
    if w[:1].isupper() and not first and w.lower() not in ("i",):
        return True
    after = cased[k + 1] if k + 1 < len(cased) else None
    before = cased[k - 1] if k > 0 else None
    return (first and after == ",") or (before == "," and (after is None or after in (".", "!", "?")))
_APOSTROPHES = str.maketrans({"\u2019": "'", "\u2018": "'", "`": "'", "\u201c": '"', "\u201d": '"'})

#: contractions and their missing apostrophes, opened (no guesses: each has one reading)
CONTRACTIONS = {
    "can't": "can not", "cant": "can not", "cannot": "can not", "won't": "will not", "wont": "will not",
    "don't": "do not", "dont": "do not", "doesn't": "does not", "doesnt": "does not", "didn't": "did not",
    "didnt": "did not", "isn't": "is not", "isnt": "is not", "aren't": "are not", "arent": "are not",
    "wasn't": "was not", "wasnt": "was not", "weren't": "were not", "werent": "were not",
    "shouldn't": "should not", "shouldnt": "should not", "couldn't": "could not", "couldnt": "could not",
    "wouldn't": "would not", "wouldnt": "would not", "mustn't": "must not", "haven't": "have not",
    "havent": "have not", "hasn't": "has not", "hasnt": "has not", "hadn't": "had not",
    "i'm": "i am", "im": "i am", "i've": "i have", "ive": "i have", "i'll": "i will", "i'd": "i would",
    "you're": "you are", "youre": "you are", "you've": "you have", "you'll": "you will", "you'd": "you would",
    "it's": "it is", "its": "its", "that's": "that is", "thats": "that is", "what's": "what is",
    "whats": "what is", "where's": "where is", "there's": "there is", "here's": "here is",
    "let's": "let us", "he's": "he is", "she's": "she is", "they're": "they are", "we're": "we are",
    "gonna": "going to", "wanna": "want to", "gotta": "have to", "hafta": "have to", "shoulda": "should have",
    "should've": "should have", "could've": "could have", "would've": "would have", "coulda": "could have",
    "oughta": "ought to", "kinda": "kind of", "lemme": "let me", "gimme": "give me", "dunno": "do not know",
}

#: text-speak and phonetic spellings people type, said out (no guesses)
TEXT_SPEAK = {
    "u": "you", "ur": "your", "yr": "your", "r": "are", "y": "why", "n": "and", "pls": "please",
    "plz": "please", "plse": "please", "pl": "please", "thx": "thanks", "thnx": "thanks", "thanx": "thanks",
    "ty": "thank you", "tnx": "thanks", "k": "ok", "kk": "ok", "okey": "okay", "b4": "before",
    "bc": "because", "bcuz": "because", "cuz": "because", "coz": "because", "cos": "because",
    "w": "with", "abt": "about", "nxt": "next", "tho": "though", "thru": "through", "wat": "what",
    "wut": "what", "wen": "when", "wher": "where", "sumthing": "something", "smth": "something",
    "sth": "something", "idk": "i do not know", "rn": "right now", "pic": "picture", "luv": "love",
    "1st": "first", "2nd": "second", "3rd": "third", "2": "to", "4": "for", "nd": "and", "lol": "",
    "lmao": "", "omg": "", "ugh": "", "hmm": "", "hmmm": "", "um": "", "uh": "", "pls.": "please",
    "da": "the", "teh": "the", "hte": "the", "nite": "night", "alright": "all right", "aight": "all right",
    "yeh": "yeah", "ya": "you", "ye": "yes",
}

_NUMBER_WORDS = {"1": "one", "3": "three"}


@dataclass(frozen=True)
class Normalized:
    """An utterance as plain words (and the punctuation marks that end or split clauses)."""
    words: tuple[str, ...]
    corrections: tuple[tuple[str, str], ...] = ()
    """(as typed, as read) for each word corrected by guess."""
    names: tuple[str, ...] = ()
    """Words said as names that neither the robot nor English knows ("Kasper, ..."): left as they are."""

    @property
    def text(self) -> str:
        out = ""
        for w in self.words:
            out += w if (w in ".,!?;:" or not out) else " " + w
        return out


class Speller:
    """Corrects a word unknown to the robot and to English: to the robot's own word when one is close, else
    to the general word list's most frequent near word. Built once per vocabulary; the general list loads
    on first need (about half a second), once per process."""

    _GENERAL = None
    _LOCK = threading.Lock()

    def __init__(self, vocabulary: Iterable[str], content: Iterable[str] = ()):
        self.domain = frozenset(w for w in vocabulary if w.isalpha())
        self.content = frozenset(content)
        """Words that name things and actions: a typo as near to one of them as to a little word ("frok":
        "fork" or "from") is the content word."""
        self._by_length: dict[int, list[str]] = {}
        for w in self.domain:
            self._by_length.setdefault(len(w), []).append(w)
        self._cache: dict[str, str | None] = {}

    @classmethod
    def general(cls):
        if cls._GENERAL is None:
            with cls._LOCK:
                if cls._GENERAL is None:
                    from spellchecker import SpellChecker
                    cls._GENERAL = SpellChecker(distance=2)
        return cls._GENERAL

    def known(self, word: str) -> bool:
        return word in self.domain or not word.isalpha() or bool(self.general().known([word]))

    def correct(self, word: str) -> str | None:
        """The word meant, or None when ``word`` is known (or nothing near it is).

        A word the robot knows, in any form ("forks"), stays. A word English knows stays too, unless one of
        the robot's words one letter off is far more common ("pas" -> "pass"). A word nobody knows goes to
        the robot's nearest word (two edits from five letters on: "twords" -> "towards", though "words" is
        one edit away), unless English has a word two edits nearer; else to English's most frequent near
        word."""
        if word in self._cache:
            return self._cache[word]
        out = None
        if word.isalpha() and word not in self.domain and self._lemma(word) not in self.domain:
            freq = self.general().word_frequency
            if word in freq:
                near = self._domain_near(word, 1) if freq[word] < 5000 else None
                if near is not None and freq[near] >= 20 * freq[word]:
                    out = near
            else:
                mine = self._domain_near(word, 2 if len(word) >= 5 else 1)
                fix = self.general().correction(word)
                fix = fix if fix and fix != word else None
                if mine is not None and fix is not None and fix != mine:
                    from rapidfuzz.distance import OSA
                    # the robot's own word wins unless English has one two edits nearer
                    out = fix if OSA.distance(word, fix) + 1 < OSA.distance(word, mine) else mine
                else:
                    out = mine or fix
        self._cache[word] = out
        return out

    @staticmethod
    def _lemma(word: str) -> str:
        from .wordforms import lemma
        return lemma(word)

    def _domain_near(self, word: str, limit: int) -> str | None:
        """The robot's word closest to ``word`` within ``limit`` edits (a swap of two letters is one), for
        words of four letters or more; a tie is no guess (None)."""
        if len(word) < 3:
            return None
        from rapidfuzz.distance import OSA
        found: dict[int, list[str]] = {}
        for n in range(len(word) - limit, len(word) + limit + 1):
            for cand in self._by_length.get(n, ()):
                d = OSA.distance(word, cand, score_cutoff=limit)
                if d <= limit:
                    found.setdefault(d, []).append(cand)
        if not found:
            return None
        best = found[min(found)]
        if len(best) > 1:
            best = [c for c in best if c in self.content]
        return best[0] if len(best) == 1 else None


class Normalizer:
    def __init__(self, vocabulary: Iterable[str], content: Iterable[str] = ()):
        self.speller = Speller(vocabulary, content)

    def __call__(self, text: str) -> Normalized:
        text = _CAMEL.sub(lambda m: m.group(1) + " " + m.group(2).lower(), text)   # "standUp": stand up
        cased = _CASED.findall(text.translate(_APOSTROPHES))
        raw = [w.lower() for w in cased]
        words: list[str] = []
        corrections: list[tuple[str, str]] = []
        names: list[str] = []
        for k, w in enumerate(raw):
            w = w.strip("'")
            if not w:
                continue
            opened = CONTRACTIONS.get(w) or TEXT_SPEAK.get(w)
            if opened is None and w.endswith("'s") and w[:-2].isalpha():
                opened = w[:-2] + " 's"
            if opened is not None:
                words.extend(opened.split())
                continue
            if _named(cased, k):                 # "Kasper, lower your arms": a name, never a typo
                words.append(w)
                if not self.speller.known(w):
                    names.append(w)
                continue
            fix = self.speller.correct(w)
            if fix is not None:
                corrections.append((w, fix))
                words.extend(fix.split())
            else:
                words.append(w)
        return Normalized(_joined(words), tuple(corrections), tuple(names))


#: two words typed for one, or a word typed for another after a modal ("should of" is "should have")
_JOINS = {("in", "stead"): ("instead",), ("some", "thing"): ("something",), ("any", "more"): ("anymore",),
          ("should", "of"): ("should", "have"), ("could", "of"): ("could", "have"),
          ("would", "of"): ("would", "have"), ("must", "of"): ("must", "have"), ("to", "wards"): ("towards",),
          ("take", "of"): ("take", "off"), ("taking", "of"): ("taking", "off")}


def _joined(words: list[str]) -> tuple[str, ...]:
    out: list[str] = []
    i = 0
    while i < len(words):
        pair = tuple(words[i:i + 2])
        if pair in _JOINS:
            out.extend(_JOINS[pair])
            i += 2
        else:
            out.append(words[i])
            i += 1
    return tuple(out)


def lexicon_vocabulary(lexicon, extra: Iterable[str] = ()) -> tuple[set[str], set[str]]:
    """Every word the lexicon holds (frames, names, states, phrases, synonyms) and ``extra``; and of those,
    the content words (names of things, verbs of actions)."""
    out: set[str] = set(extra)

    def words(x) -> set[str]:
        found: set[str] = set()
        if isinstance(x, str):
            found.update(re.findall(r"[a-z]+", x.lower()))
        elif isinstance(x, dict):
            for v in x.values():
                found |= words(v)
        elif isinstance(x, (list, tuple)):
            for v in x:
                found |= words(v)
        return found
    data = lexicon.data
    for section in ("actions", "constants", "functions", "predicates", "synonyms", "verbs"):
        out |= words(data.get(section, {}))
    out |= words(list((data.get("phrases") or {}).keys()))
    out |= words(list((data.get("synonyms") or {}).get("verbs", {}).keys()))
    content = words(data.get("constants", {})) | {f.split()[0] for a in data.get("actions", {}).values()
                                                  for f in a.get("frames", ())}
    out -= {"type", "words", "members", "args", "params", "frames", "bare", "be", "verb", "subject", "s", "ing"}
    return out, content
