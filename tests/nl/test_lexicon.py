"""The lexicon agrees with the shipped types, and its morphology and names are what generation relies on."""

from minidiarc.agent.types import load_types, shipped_types_path
from minidiarc.components.nl.lexicon import name_words, shipped_lexicon, words_name


def test_constants_and_predicates_agree_with_the_types_file():
    types = load_types(shipped_types_path())
    lex = shipped_lexicon()
    for name, (typ, _) in lex.constants.items():
        assert types.constants.get(name) == typ, name
    assert set(types.constants) <= set(lex.constants)
    for name, pred in lex.predicates.items():
        assert tuple(types.predicates[name]) == pred.types, name
    assert set(lex.functions) == set(types.functions)


def test_frames_name_parameters_and_the_first_frame_is_said():
    lex = shipped_lexicon()
    assert lex.actions["pass"].frames[0].text() == "pass {recipient} {object}"
    assert lex.actions["squat"].frames[0].spoken == ("do", "a", "squat")
    assert all(a.roles[0] == "actor" for a in lex.actions.values())


def test_morphology():
    lex = shipped_lexicon()
    assert [lex.ing_form(v) for v in ("move", "grab", "pass", "do", "let", "stand")] == \
        ["moving", "grabbing", "passing", "doing", "letting", "standing"]
    assert [lex.s_form(v) for v in ("pass", "crouch", "do", "move")] == ["passes", "crouches", "does", "moves"]


def test_unknown_names_are_said_and_understood_alike():
    for name in ("action_0", "action_12", "jumpingJack", "tidyUp"):
        assert words_name(name_words(name)) == name
    assert name_words("jumpingJack") == ["jumping", "jack"]


# --- a person met: the lexicon and the tables extended in place of being built anew -----------------

from hypothesis import given, settings, strategies as st  # noqa: E402

from minidiarc.components.nl.tokens import WordTables  # noqa: E402
from minidiarc.components.nl.understanding import Understander  # noqa: E402

_PEOPLE = st.lists(st.from_regex(r"[a-z][a-z0-9]{0,7}(_[a-z0-9]{1,4})?", fullmatch=True), min_size=1, max_size=3,
                   unique=True)


def _tables(t: WordTables) -> tuple:
    return ({first: sorted((words, tuple(toks)) for words, toks in lst) for first, lst in t.phrases.items()},
            {first: sorted((n, words, said, tuple(toks)) for n, words, said, toks in lst)
             for first, lst in t.entries.items()},
            t.known, t.constant_first)


@settings(max_examples=60, deadline=None)
@given(_PEOPLE)
def test_meeting_people_gives_what_building_the_lexicon_anew_gives(people):
    """Names never heard, names the lexicon has (andy, knife), names that are words of it (up, arms):
    the quick extension and the full build agree on the lexicon and the tokenizer's tables."""
    base = shipped_lexicon()
    new = {p: "agent" for p in people}
    quick, full = base.with_constants(new), base.extended(actions={}, constants=new)
    full = type(base)({**base.data, "constants": full.data["constants"]})
    assert quick.constants == full.constants
    assert quick.constant_phrases == full.constant_phrases
    assert quick.data == full.data
    names = [p for p in people if p not in base.constants]
    assert _tables(WordTables.build(base).with_constants(quick, names)) == _tables(WordTables.build(full))


def test_an_understander_that_met_a_person_understands_them_as_one_built_anew():
    base = shipped_lexicon()
    before = Understander(base)
    met = base.with_constants({"ravenna": "agent", "s7": "agent"})
    quick, full = before.with_constants(met, ["ravenna", "s7"]), Understander(met)
    for text in ("pass the knife to ravenna", "give ravenna the knife", "hand the knife to s 7", "stand up"):
        assert quick.understand(text, "brad") == full.understand(text, "brad")
    assert base.with_constants({"andy": "agent"}) is base          # a name known already: nothing to add
