"""The action database on the bus: lookup by name, types and effect; versions; commits; primitives."""

from __future__ import annotations

import threading

import pytest

from minidiarc.agent import codec
from minidiarc.agent.errors import RemoteError
from minidiarc.agent.store import ScriptStore
from minidiarc.components.actiondb import ActionDB

from helpers import Background, ask, started
from held_fsync import HeldFsync
from minidiarc.sim.scripted import ScriptedBody


@pytest.fixture
def actiondb(bus, db_dir):
    with started(bus, ActionDB(db_dir)) as (c,):
        yield c


def commit(bus, script, base, meta=None):
    return ask(bus, "actiondb", "commit", {"script": codec.to_dict(script), "base": base, "meta": meta or {}}).body


def test_lookup_by_name_gives_the_script_as_a_codec_dict(bus, actiondb):
    r = ask(bus, "actiondb", "lookup", {"name": "pass"}).body
    assert r["found"] and not r["primitive"] and r["version"] == 1
    s = codec.from_dict(r["script"])
    assert s.name == "pass" and [str(x) for x in s.steps][3] == "moveObj(?act1,?obj,forward)"


def test_lookup_by_goal_checks_the_argument_types_and_binds(bus, actiondb):
    r = ask(bus, "actiondb", "lookup", {"goal": "pass(self,brad,knife)"}).body
    assert r["found"] and r["binding"] == {"?act1": "self", "?act2": "brad", "?obj": "knife"}
    wrong = ask(bus, "actiondb", "lookup", {"goal": "pass(self,knife,brad)"}).body
    assert not wrong["found"] and wrong["known"] and "agent" in wrong["why"]
    arity = ask(bus, "actiondb", "lookup", {"goal": "pass(self,brad)"}).body
    assert not arity["found"] and "3 argument" in arity["why"]
    unknown = ask(bus, "actiondb", "lookup", {"goal": "show(self,brad,knife)"}).body
    assert not unknown["found"] and not unknown["known"]


def test_partial_goal_binds_by_type(bus, actiondb):
    r = ask(bus, "actiondb", "lookup", {"goal": "pass(knife)", "partial": True}).body
    assert r["found"] and r["binding"] == {"?obj": "knife"}


def test_by_effect_unifies_with_success_post_conditions(bus, actiondb):
    r = ask(bus, "actiondb", "by_effect", {"goal": "holding(brad,knife)"}).body
    assert [m["script"]["name"] for m in r["matches"]] == ["handOver"]
    assert r["matches"][0]["binding"] == {"?a2": "brad", "?o1": "knife"}
    assert ask(bus, "actiondb", "by_effect", {"goal": "on(knife,table)"}).body["matches"] == []


def test_a_retained_change_keeps_both_versions_and_the_newest_is_found(bus, actiondb, db_dir):
    before = ask(bus, "actiondb", "lookup", {"name": "pickUp"}).body
    new = codec.from_dict(before["script"]).with_conditions(
        "post", codec.from_dict(before["script"]).post.add(codec.parse_formula("holding(?act1,?obj)")))
    out = commit(bus, new, before["version"], {"predicate": "test"})
    assert out["committed"] and out["decision"] == "retain" and out["version"] == 2
    now = ask(bus, "actiondb", "lookup", {"name": "pickUp"}).body
    assert now["version"] == 2 and now["script"]["post"] == ["holding(?act1,?obj)"] and now["versions"] == 2
    old = ask(bus, "actiondb", "lookup", {"name": "pickUp", "as_of": before["since"]}).body
    assert old["version"] == 1  # a script written before the change keeps calling the original
    vs = ask(bus, "actiondb", "versions", {"name": "pickUp"}).body
    assert vs["current"] == 2 and [v["number"] for v in vs["versions"]] == [1, 2]
    assert ask(bus, "actiondb", "history", {"name": "pickUp"}).body["records"][-1]["event"] == "retain"
    actiondb.stop()
    with ScriptStore.open(db_dir, writable=False) as store:  # persisted
        assert str(next(iter(store.lookup("pickUp").post))) == "holding(?act1,?obj)"


def test_a_commit_against_a_stale_version_is_a_conflict(bus, actiondb):
    cur = ask(bus, "actiondb", "lookup", {"name": "pass"}).body
    s = codec.from_dict(cur["script"])
    a = s.with_steps(s.steps[:-1])
    b = s.with_steps(s.steps[1:])
    assert commit(bus, a, 1)["committed"]
    stale = commit(bus, b, 1)
    assert not stale["committed"] and stale["conflict"] and stale["current"] == 2
    assert ask(bus, "actiondb", "lookup", {"name": "pass"}).body["script"]["steps"] == [str(x) for x in a.steps]


def test_undo_and_use_version(bus, actiondb):
    cur = ask(bus, "actiondb", "lookup", {"name": "pass"}).body
    s = codec.from_dict(cur["script"])
    commit(bus, s.with_steps(s.steps[:-1]), 1)
    assert len(ask(bus, "actiondb", "lookup", {"name": "pass"}).body["script"]["steps"]) == 4
    undone = ask(bus, "actiondb", "undo", {}).body
    assert undone["name"] == "pass" and undone["version"] == 1
    assert len(ask(bus, "actiondb", "lookup", {"name": "pass"}).body["script"]["steps"]) == 5
    back = ask(bus, "actiondb", "use_version", {"name": "pass", "number": 2}).body
    assert back["version"] == 2 and len(back["script"]["steps"]) == 4
    with pytest.raises(RemoteError, match="NotFoundError"):
        ask(bus, "actiondb", "use_version", {"name": "pass", "number": 9})


def test_the_body_announces_what_it_can_perform(bus, actiondb):
    assert ask(bus, "actiondb", "primitives").body["performable"] == []
    with started(bus, ScriptedBody.of_robot("pr2")):
        for _ in range(200):
            if ask(bus, "actiondb", "primitives").body["performable"]:
                break
            threading.Event().wait(0.01)
        prims = ask(bus, "actiondb", "primitives").body
        assert "findObj" in prims["performable"] and "crouch" not in prims["performable"]
        assert ask(bus, "actiondb", "lookup", {"goal": "findObj(self,knife)"}).body["performable"] is True
        assert ask(bus, "actiondb", "lookup", {"goal": "crouch(self)"}).body["performable"] is False
    for _ in range(200):  # gone: nothing is performable any more
        if not ask(bus, "actiondb", "primitives").body["performable"]:
            break
        threading.Event().wait(0.01)
    assert ask(bus, "actiondb", "primitives").body["performable"] == []


def test_an_announced_primitive_without_a_declaration_is_known(bus, actiondb):
    ask(bus, "actiondb", "announce", {"primitives": [{"name": "wave", "params": ["agent"]}]})
    r = ask(bus, "actiondb", "lookup", {"goal": "wave(self)"}).body
    assert r["found"] and r["primitive"] and r["performable"]
    assert "wave" in [s["name"] for s in ask(bus, "actiondb", "list").body["scripts"]]


def test_list_and_catalog(bus, actiondb):
    names = [s["name"] for s in ask(bus, "actiondb", "list").body["scripts"]]
    assert {"pass", "squat", "pickUp", "handOver", "findObj"} <= set(names)
    cat = ask(bus, "actiondb", "catalog").body
    assert cat["versions"]["pass"] == 1 and "agent" in cat["types"]["types"]
    assert len(cat["scripts"]) == len(names)


def test_catalog_around_names_is_the_neighbourhood_only(tmp_path):
    """A modification's copy holds what the change can touch, not the whole store."""
    from minidiarc.agent.bus import Bus, loopback_config
    from minidiarc.agent.store import copy_store, shipped_db_path
    from minidiarc.components.actiondb import ActionDB
    db = copy_store(shipped_db_path(), tmp_path / "db")
    bus = Bus("scoped", loopback_config())
    adb = ActionDB(str(db))
    try:
        adb.start(bus)
        full = bus.request("actiondb/rpc", "catalog", {}).body
        scoped = bus.request("actiondb/rpc", "catalog", {"around": ["pass"]}).body
        names = {d["name"] for d in scoped["scripts"]}
        assert names == {"pass", "findObj", "graspObj", "moveObj", "releaseObj"}
        assert len(full["scripts"]) > len(scoped["scripts"]) and full["complete"] and not scoped["complete"]
        assert set(scoped["versions"]) == names
        # the types travel once: a request naming the digest it holds gets none, any other digest gets them
        digest = scoped["types_digest"]
        again = bus.request("actiondb/rpc", "catalog", {"around": ["pass"], "types_digest": digest}).body
        assert "types" not in again and again["types_digest"] == digest and again["scripts"] == scoped["scripts"]
        other = bus.request("actiondb/rpc", "catalog", {"around": ["pass"], "types_digest": "0" * 32}).body
        assert other["types"] == scoped["types"] and "agent" in other["types"]["types"]
    finally:
        adb.stop()
        bus.close()


def test_lookups_are_answered_while_commits_wait_for_the_disk_and_share_its_fsync(bus, db_dir, monkeypatch):
    fsync = HeldFsync(hold=1)
    with started(bus, ActionDB(db_dir)) as (db,):
        fsync.install(monkeypatch)
        old = {n: ask(bus, "actiondb", "lookup", {"name": n}).body for n in ("pass", "squat", "pickUp")}
        changed = {n: codec.from_dict(r["script"]) for n, r in old.items()}
        changed = {n: s.with_steps(s.steps[:-1]) for n, s in changed.items()}
        first = Background(commit, bus, changed["pass"], 1)
        assert fsync.entered.wait(10)
        seen = ask(bus, "actiondb", "lookup", {"name": "pass"}).body        # answered: the lock is not held
        assert seen["version"] == 2 and not first.done                      # visible, not yet acknowledged
        assert (db_dir / "pass.yaml").read_text() != codec.dumps(changed["pass"])
        more = [Background(commit, bus, changed[n], 1) for n in ("squat", "pickUp")]   # two more workers
        for n in ("squat", "pickUp"):
            for _ in range(1000):
                if ask(bus, "actiondb", "lookup", {"name": n}).body["version"] == 2:
                    break
                threading.Event().wait(0.01)
        assert not any(b.done for b in more)
        fsync.release.set()
        assert all(b.result()["committed"] for b in [first, *more])
        assert fsync.calls == 2                # the held fsync, and one for the two commits made meanwhile
    with ScriptStore.open(db_dir) as store:
        assert all(store.current(n).number == 2 and store.lookup(n) == s for n, s in changed.items())
