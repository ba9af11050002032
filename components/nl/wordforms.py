"""English word forms from lemminflect: the lemma of what was said, the inflection of what is said.

lemminflect looks forms up in tables made from English corpora, with rules for words they do not hold, so
"stacked", "threw", "taken" and "forks" come back as "stack", "throw", "take" and "fork" with no model to
load and no rule of ours. Both sides of the language use it: understanding reads lemmas
(:func:`lemma`), generation says ``-s`` and ``-ing`` forms (:func:`inflect`).

Its tables cost about a second to load, so they load on first use, once per process (:func:`warm` loads
them ahead, off the path of a person's first sentence). The forms of the lexicon's own verbs, which every
lexicon needs when it is built, are lemminflect's answers written out once in ``grammars/wordforms.yaml``
(``python -m minidiarc.components.nl.wordforms`` writes it again; a test holds it to lemminflect), so
building a lexicon never waits for the tables; a verb taught later asks lemminflect itself.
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


_SHIPPED: dict | None = None


def shipped_forms() -> dict:
    """``grammars/wordforms.yaml``: verb -> {s, ing}, lemminflect's forms of the lexicon's verbs."""
    global _SHIPPED
    if _SHIPPED is None:
        from importlib import resources
        from minidiarc.agent import yamlsafe
        path = resources.files("minidiarc.grammars").joinpath("wordforms.yaml")
        text = path.read_text(encoding="utf-8") if path.is_file() else ""   # not written yet: ask lemminflect
        _SHIPPED = (yamlsafe.load(text, "grammars/wordforms.yaml") if text else None) or {}
    return _SHIPPED


@lru_cache(maxsize=16384)
def inflect(verb: str, form: str) -> str:
    """``verb`` in ``form`` ("s", "ing", "past", "participle", or "plural" for a noun): lemminflect's
    table, or its rules for a verb it has never seen ("nod" -> "nodding")."""
    known = shipped_forms().get(verb)
    if known is not None and form in known:
        return known[form]
    return _inflected(verb, form)


def _inflected(verb: str, form: str) -> str:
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


def lexicon_verbs(data: dict) -> list[str]:
    """Every verb a lexicon's data says: its frames' first words, its states' verbs ("see {1}"), its ``verbs``
    and its synonyms."""
    out = {f.split()[0] for a in (data.get("actions") or {}).values() for f in a.get("frames", ())}
    out |= set(data.get("verbs") or {})
    out |= {t.split()[0] for p in (data.get("predicates") or {}).values() for t in p.get("verb", ())}
    syn = (data.get("synonyms") or {}).get("verbs") or {}
    out |= set(syn) | {v.split()[0] for v in syn.values()}
    return sorted(w for w in out if w.isalpha())


def forms_table(verbs) -> dict:
    """lemminflect's -s and -ing forms of ``verbs``, as ``grammars/wordforms.yaml`` holds them."""
    return {v: {"s": _inflected(v, "s"), "ing": _inflected(v, "ing")} for v in verbs}


if __name__ == "__main__":          # write grammars/wordforms.yaml again from the lexicon
    from pathlib import Path
    import yaml
    from minidiarc.components.nl.lexicon import shipped_lexicon
    path = Path(__file__).resolve().parents[2] / "grammars" / "wordforms.yaml"
    table = forms_table(lexicon_verbs(shipped_lexicon().data))
    path.write_text("# lemminflect's -s and -ing forms of the lexicon's verbs, written by\n"
                    "# python -m minidiarc.components.nl.wordforms (tests/nl/test_wordforms.py holds it to lemminflect)\n"
                    + yaml.safe_dump(table, sort_keys=True, default_flow_style=True, width=110), encoding="utf-8")
    print(f"{path}: {len(table)} verbs")
