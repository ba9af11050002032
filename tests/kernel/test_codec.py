import pytest

from minidiarc.agent import codec
from minidiarc.agent.errors import ScriptFileError
from minidiarc.agent.store import ScriptStore, shipped_db_path
from minidiarc.agent.types import load_types, shipped_types_path

SHIPPED = sorted(p for p in shipped_db_path().glob("*.yaml") if p.name != "types.yaml")


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_every_shipped_file_round_trips(path):
    script = codec.load(path)
    assert codec.loads(codec.dumps(script)) == script
    assert codec.from_dict(codec.to_dict(script)) == script
    assert codec.dumps(script) == path.read_text()  # the shipped files are in the canonical layout


def test_shipped_store_type_checks():
    with ScriptStore.open(shipped_db_path(), writable=False) as s:
        assert {"pass", "squat", "pickUp", "handOver"} <= set(s.names())
        assert str(s.lookup("handOver").pre.items[0]) == "holding(?a1,?o1)"
        assert s.lookup("pickUp").post == set()


GOOD = """name: pass
params:
  - act1: agent
  - act2: agent
  - obj: object
steps:
  - findObj(?act1,?obj)
  - moveObj(?act1,?obj,up)
"""


def write(tmp_path, text, name="pass"):
    d = tmp_path / "db"
    d.mkdir(exist_ok=True)
    for p in shipped_db_path().glob("*.yaml"):
        if p.stem not in ("pass", "show"):
            (d / p.name).write_text(p.read_text())
    (d / f"{name}.yaml").write_text(text)
    return d


@pytest.mark.parametrize("text, line, message", [
    (GOOD.replace("steps:", "stepz:"), 6, "unknown key 'stepz' (did you mean 'steps'?)"),
    (GOOD.replace("moveObj(?act1,?obj,up)", "moveObj(?act1,?obj,up"), 8, "cannot parse"),
    (GOOD.replace("- obj: object", "- obj: gadget"), 5, "unknown type 'gadget'"),
    (GOOD.replace("findObj(?act1,?obj)", "fetch(?act1,?obj)"), 7, "unknown action 'fetch'"),
    (GOOD.replace("findObj(?act1,?obj)", "findObj(?act1,?act2)"), 7,
     "argument 2 (?act2) must be of type object, but it is of type agent"),
    (GOOD.replace("findObj(?act1,?obj)", "findObj(?act1)"), 7, "takes 2 argument(s), but 1 were given"),
    (GOOD.replace("findObj(?act1,?obj)", "findObj(?act1,spaceship)"), 7, "unknown constant 'spaceship'"),
    (GOOD.replace("- act1: agent", "- act1: [agent]"), 3, "expected text, found a list"),
    (GOOD + "pre: holding(?act1,?obj)\n", 9, "pre: expected a list"),
    (GOOD + "pre:\n  - holding(?act1)\n", 10, "predicate holding"),
    ("- a\n- b\n", 1, "expected a mapping"),
    ("name: pass\nname: pass\n", 2, "appears twice"),
    ("name: [pass\n", 2, "not valid YAML"),
    ("name: !!python/object:os.system pass\n", 1, "tag"),
])
def test_bad_files_name_file_line_and_problem(tmp_path, text, line, message):
    d = write(tmp_path, text)
    with pytest.raises(ScriptFileError) as e:
        ScriptStore.open(d, writable=False)
    assert e.value.path.endswith("pass.yaml")
    assert e.value.line == line, str(e.value)
    assert message in str(e.value)
    assert str(e.value).startswith(f"{e.value.path}:{line}: ")


def test_file_name_must_match_script_name(tmp_path):
    d = write(tmp_path, GOOD, name="show")
    with pytest.raises(ScriptFileError, match="must be named pass.yaml"):
        ScriptStore.open(d, writable=False)


def test_primitive_with_steps_is_refused():
    with pytest.raises(ScriptFileError, match="a primitive has no steps"):
        codec.loads("name: x\nprimitive: true\nsteps:\n  - x()\n")


def test_types_file_round_trips_and_keeps_on_a_name():
    types = load_types(shipped_types_path())
    assert "on" in types.predicates
    assert types.is_subtype("agent", "thing") and not types.is_subtype("thing", "agent")
    assert types.type_of(codec.parse_formula("toward(brad)")) == "direction"
    from minidiarc.agent.types import types_from_dict
    assert types_from_dict(types.to_dict()).to_dict() == types.to_dict()


def test_description_with_special_characters_round_trips():
    s = codec.loads("name: x\ndescription: 'pass ?obj to ?act2: carefully # really'\nparams: []\n")
    assert codec.loads(codec.dumps(s)).description == "pass ?obj to ?act2: carefully # really"


def test_a_line_break_editors_do_not_show_is_refused_on_its_line():
    # YAML counts NEL (and the Unicode line and paragraph separators) as line breaks; editors do not, so a
    # line number after one would point past the file's end (found by the file fuzzer)
    for odd in ("\x85", "\u2028", "\u2029"):
        with pytest.raises(ScriptFileError) as info:
            codec.loads(f"name: crouch\nprimitive: true\nparams:\n{odd}0", "f.yaml")
        assert info.value.line == 4 and "line break" in str(info.value)
