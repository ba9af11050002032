"""English word forms come from lemminflect, on both sides: understanding's lemmas, generation's -s and -ing."""

import subprocess
import sys

from minidiarc.components.nl import wordforms
from minidiarc.components.nl.lexicon import Lexicon, shipped_lexicon


def test_the_shipped_table_is_lemminflects_forms_of_every_lexicon_verb():
    data = shipped_lexicon().data
    assert wordforms.shipped_forms() == wordforms.forms_table(wordforms.lexicon_verbs(data)), \
        "grammars/wordforms.yaml is stale: python -m minidiarc.components.nl.wordforms writes it again"


def test_lemmas_of_what_people_write():
    assert [wordforms.verb_lemma(w) for w in ("stacked", "dumped", "threw", "taken", "placed", "piled")] == \
        ["stack", "dump", "throw", "take", "place", "pile"]
    assert wordforms.lemma("forks") == "fork" and wordforms.lemma("knives") == "knife"
    assert wordforms.is_past("pushed") and not wordforms.is_past("push")


def test_generation_says_the_forms_lemminflect_gives_and_the_lexicons_own_where_it_has_them():
    lex = shipped_lexicon()
    assert lex.ing_form("get") == "getting" and lex.s_form("pass") == "passes"   # the old rules said "geting"
    assert lex.ing_form("squat") == "squatting"                                 # the lexicon's own form
    taught = Lexicon({**lex.data, "verbs": {}})
    assert taught.ing_form("nod") == "nodding" and taught.s_form("wave") == "waves"   # a verb taught later


def test_building_the_lexicon_does_not_load_lemminflects_tables():
    code = ("from minidiarc.components.nl.lexicon import shipped_lexicon; from minidiarc.components.nl import "
            "wordforms; lex = shipped_lexicon(); lex.ing_form('pass'); print(wordforms._LIB is None)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.stdout.strip() == "True", out.stderr[-2000:]
