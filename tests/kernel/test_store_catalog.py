"""The catalog: versions, live versions, resolution for callers and the callers index, one class for the
store, the in-memory catalog and the modifier's snapshot."""

import json

import pytest

from minidiarc.agent import codec
from minidiarc.agent.errors import NotFoundError, ScriptFileError
from minidiarc.agent.store import Catalog, MemoryCatalog, Version, resolve, with_new_version
from minidiarc.agent.types import load_types, shipped_types_path

TYPES = load_types(shipped_types_path())


def script(name: str, *steps: str, post: str | None = None):
    body = "".join(f"  - {s}\n" for s in steps)
    return codec.loads(f"name: {name}\nparams: [{{act: agent}}]\npost: {json.dumps([post] if post else [])}\n"
                       + (f"steps:\n{body}" if steps else "primitive: true\n"))


def test_resolve_takes_the_newest_live_version_no_newer_than_the_caller():
    live = ((1, 3), (2, 8), (4, 12))
    assert [resolve(live, s) for s in (None, 2, 3, 7, 8, 11, 12, 99)] == [4, 4, 1, 1, 2, 2, 4, 4]
    assert resolve((), 5) is None


def test_an_overwrite_stands_where_the_current_version_stood():
    live = with_new_version((), 1, "import", 1)
    assert live == ((1, 1),)
    live = with_new_version(live, 2, "retain", 5)
    assert live == ((1, 1), (2, 5))
    assert with_new_version(live, 3, "overwrite", 9) == ((1, 1), (3, 5))
    assert with_new_version((), 1, "overwrite", 4) == ((1, 4),)


def test_memory_catalog_versions_and_callers_follow_every_put():
    cat = MemoryCatalog(TYPES, [script("raise"), script("squat", "raise(?act)")])
    assert cat.names() == ["raise", "squat"] and len(cat) == 2 and "squat" in cat
    assert cat.callers_of("raise") == {"squat"} and cat.users_of("raise") == ["squat"]
    v2 = cat.put(script("squat", "crouch(?act)"))
    assert (v2.number, v2.event) == (2, "overwrite") and cat.lookup("squat") is v2.script
    assert cat.callers_of("raise") == set() and cat.callers_of("crouch") == {"squat"}
    assert [v.number for v in cat.all_versions("squat")] == [1, 2]
    assert [v.number for v in cat.live_versions("squat")] == [2]
    assert cat.since("squat") == cat.version("squat", 1).seq      # an overwrite keeps the since of the original
    cat.put(script("crouch"))
    assert cat.neighbourhood(["crouch"]) == {"crouch", "squat"} and cat.neighbourhood(["raise"]) == {"raise"}


def test_a_catalog_without_the_index_builds_it_when_first_asked():
    cat = Catalog(TYPES, callers=False)
    for i, s in enumerate([script("raise"), script("squat", "raise(?act)")], 1):
        cat.add_version(Version(s.name, 1, i, "import", script=s))
    assert cat.callers_of("raise") is None                    # not built: a caller must not rely on it
    assert cat.users_of("raise") == ["squat"]                 # built now ...
    cat.add_version(Version("squat", 2, 3, "overwrite", script=script("squat", "jump(?act)")))
    assert cat.callers_of("raise") == set() and cat.callers_of("jump") == {"squat"}   # ... and kept


def test_retained_versions_resolve_for_callers_by_their_since():
    cat = Catalog(TYPES)
    cat.add_version(Version("pick", 1, 1, "import", script=script("pick")))
    cat.add_version(Version("pick", 2, 5, "retain", script=script("pick", post="holding(?act,knife)")))
    assert cat.live_entries("pick") == [(1, 1), (2, 5)]
    assert cat.resolve("pick", 3).post == set() and cat.resolve("pick", 5).post != set()
    assert cat.resolve("pick").post != set()
    assert [(v.number, s) for v, s in cat.preferred("pick", 3)] == [(1, 1), (2, 5)]
    assert [(v.number, s) for v, s in cat.preferred("pick", None)] == [(2, 5), (1, 1)]


def test_set_live_restores_and_forgets():
    cat = Catalog(TYPES)
    for n in (1, 2):
        cat.add_version(Version("pick", n, n, "retain", script=script("pick", post=f"holding(?act,k{n})")))
    cat.set_live("pick", [(1, 1)], 3)
    assert cat.current("pick").number == 1 and cat.seq == 3
    with pytest.raises(NotFoundError, match="pick has no version 7"):
        cat.set_live("pick", [(7, 1)], 4)
    cat.set_live("pick", [], 4)
    assert "pick" not in cat and cat.lookup("pick") is None and cat.known("pick")
    with pytest.raises(NotFoundError, match="no script named 'pick'"):
        cat.current("pick")
    assert cat.since("pick") is None and cat.resolve("pick") is None


def test_versions_are_numbered_in_order():
    cat = Catalog(TYPES)
    with pytest.raises(ValueError, match="version 2 of pick follows version 0"):
        cat.add_version(Version("pick", 2, 1, "import", script=script("pick")))


def test_a_snapshot_holds_current_versions_under_their_own_numbers():
    cat = Catalog(TYPES)
    cat.place(Version("pick", 4, 0, "copy", script=script("pick")), [(2, 3), (4, 9)])
    cat.place(Version("fetch", 1, 0, "copy", script=script("fetch", "pick(?act)")), [])
    assert cat.current("pick").number == 4 and cat.live_entries("pick") == [(2, 3), (4, 9)]
    assert cat.since("pick") == 9 and cat.live_entries("fetch") == [(1, 0)]
    assert cat.users_of("pick") == ["fetch"]


def test_a_version_keeps_its_record_packed_and_decodes_on_first_use():
    rec = {"event": "import", "name": "pick", "seq": 7, "meta": {"file": "pick.yaml"},
           "script": codec.to_dict(script("pick", "grasp(?act)", post="holding(?act,knife)"))}
    v = Version("pick", 1, 7, "import", record=rec)
    assert v.record == rec and v.meta == {"file": "pick.yaml"} and not v.decoded
    assert v.post_texts == ("holding(?act,knife)",) and v.step_names() == {"grasp"} and not v.decoded
    assert v.script == script("pick", "grasp(?act)", post="holding(?act,knife)") and v.decoded
    bad = Version("pick", 2, 8, "retain", record={**rec, "script": {**rec["script"], "steps": ["grasp((x"]}})
    with pytest.raises(ScriptFileError, match=r"version 2 of pick \(journal seq 8\)"):
        bad.script
