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
