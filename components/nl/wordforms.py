"""English word forms from lemminflect: the lemma of what was said, the inflection of what is said.

lemminflect looks forms up in tables made from English corpora, with rules for words they do not hold, so
"stacked", "threw", "taken" and "forks" come back as "stack", "throw", "take" and "fork" with no model to
load and no rule of ours. Both sides of the language use it: understanding reads lemmas
(:func:`lemma`), generation says ``-s`` and ``-ing`` forms (:func:`inflect`). Its tables cost about a second
to load, so they load on first use, once per process (:func:`warm` loads them ahead, off the path of a
person's first sentence); every answer is cached.
"""

from __future__ import annotations

import threading
from functools import lru_cache

_LOCK = threading.Lock()
_LIB = None


def _lib():
    global _LIB
    if _LIB is None:
        with _LOCK:
            if _LIB is None:
                import lemminflect
                _LIB = lemminflect
    return _LIB


#: parts of speech tried for a lemma, in order: a correction is mostly verbs and the things they move
_UPOS = ("VERB", "NOUN", "ADJ", "ADV")

#: Penn tags of the forms generation needs
_TAGS = {"s": "VBZ", "ing": "VBG", "past": "VBD", "participle": "VBN", "plural": "NNS"}


@lru_cache(maxsize=65536)
def lemma(word: str, upos: str | None = None) -> str:
    """The dictionary form of ``word`` ("stacked" -> "stack", "forks" -> "fork"); the word itself when
    it is no inflected form lemminflect knows."""
    if not word.isalpha():
        return word
    lib = _lib()
    found = lib.getAllLemmas(word, upos) if upos else lib.getAllLemmas(word)
    for pos in ((upos,) if upos else _UPOS):
        forms = found.get(pos)
        if forms:
            return forms[0]
    if upos:
        oov = lib.getAllLemmasOOV(word, upos).get(upos)
        if oov:
            return oov[0]
    return word


@lru_cache(maxsize=65536)
def verb_lemma(word: str) -> str:
    """``word`` read as a verb ("piled" -> "pile", "setting" -> "set", "threw" -> "throw")."""
    return lemma(word, "VERB")


@lru_cache(maxsize=16384)
def inflect(verb: str, form: str) -> str:
    """``verb`` in ``form`` ("s", "ing", "past", "participle", or "plural" for a noun): lemminflect's
    table, or its rules for a verb it has never seen ("nod" -> "nodding")."""
    tag = _TAGS[form]
    lib = _lib()
    out = lib.getInflection(verb, tag=tag)
    if not out:
        out = lib.getInflection(verb, tag=tag, inflect_oov=True)
    return out[0] if out else verb


@lru_cache(maxsize=65536)
def is_past(word: str) -> bool:
    """``word`` is a past form of a verb ("pushed", "threw", "put" is ambiguous and counts)."""
    if not word.isalpha():
        return False
    base = verb_lemma(word)
    lib = _lib()
    return word in (lib.getInflection(base, tag="VBD") or ()) or word in (lib.getInflection(base, tag="VBN") or ())


def warm() -> None:
    """Load the tables now (a component calls it on start, in the background)."""
    lemma("stacked")
    inflect("pass", "ing")
