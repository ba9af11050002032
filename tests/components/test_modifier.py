"""The modifier on the bus: fetch, copy, apply, compare, store -- and the reasons when it cannot."""

from __future__ import annotations

import threading

import pytest

from minidiarc.agent.errors import RemoteError
from minidiarc.components.actiondb import ActionDB
from minidiarc.components.modifier import Modifier

from helpers import ask, started
from zoo import PAPER_MODS


@pytest.fixture
def parts(bus, db_dir):
    with started(bus, ActionDB(db_dir), Modifier()) as cs:
        yield cs


def modify(bus, predicate, **extra):
    return ask(bus, "modifier", "modify", {"predicate": predicate, **extra}).body


def steps(bus, name):
    return ask(bus, "actiondb", "lookup", {"name": name}).body["script"]["steps"]


def test_replace_a_step_overwrites_and_is_visible_at_once(bus, parts):
    out = modify(bus, PAPER_MODS["pass"])
    assert out["decision"] == "overwrite" and out["version"] == 2 and out["replaced"] == 1
    assert out["changes"] == [{"op": "replace", "part": "steps", "script": "pass", "index": 3,
                               "old": "moveObj(?act1,?obj,forward)", "new": "moveObj(?act1,?obj,toward(?act2))",
                               "anchor": None, "side": None}]
    assert out["binding"] == {"?act1": "self", "?act2": "brad", "?obj": "knife"}
    assert out["path"] == ["pass"] and out["before"]["steps"][3] == "moveObj(?act1,?obj,forward)"
    assert steps(bus, "pass")[3] == "moveObj(?act1,?obj,toward(?act2))"


def test_adding_an_effect_retains_and_names_who_uses_it(bus, parts):
    out = modify(bus, PAPER_MODS["pickUp"])
    assert out["decision"] == "retain" and out["after"]["post"] == ["holding(?act1,?obj)"]
    vs = ask(bus, "actiondb", "versions", {"name": "pickUp"}).body
    assert [v["live"] for v in vs["versions"]] == [True, True]
    out2 = modify(bus, "modifyAction(findObj(self,knife),insert(see(?act,?obj)),pre-condition())")
    assert "pass" in out2["users"] and "pickUp" in out2["users"]


def test_like_makes_a_new_script_and_leaves_the_base(bus, parts):
    out = modify(bus, PAPER_MODS["show"])
    assert out["decision"] == "create" and out["based_on"] == "pass" and out["before"] is None
    assert steps(bus, "show") == ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)",
                                  "moveObj(?act1,?obj,forward)"]
    assert len(steps(bus, "pass")) == 5


def test_a_change_that_changes_nothing_says_so(bus, parts):
    modify(bus, PAPER_MODS["pickUp"])
    again = modify(bus, PAPER_MODS["pickUp"])
    assert again["decision"] == "unchanged" and not again["changed"]
    assert ask(bus, "actiondb", "versions", {"name": "pickUp"}).body["current"] == 2


@pytest.mark.parametrize("predicate, error", [
    ("modifyAction(pass(self,brad,knife),remove(moveObj(self,knife,left)),step())", "NoMatchError"),
    ("modifyAction(fly(self),insert(crouch(self)),step())", "UnknownActionError"),
    ("modifyAction(pass(self,brad,knife),insert(moveObj(self,brad,up)),step())", "ArgumentTypeError"),
    ("modifyAction(pass(self,brad,knife),insert(x),step())", "MalformedModificationError"),
    ("holding(self,knife)", "MalformedModificationError"),
])
def test_a_modification_that_cannot_be_made_changes_nothing(bus, parts, predicate, error):
    before = ask(bus, "actiondb", "catalog").body
    with pytest.raises(RemoteError) as e:
        modify(bus, predicate)
    assert e.value.kind == error
    assert ask(bus, "actiondb", "catalog").body == before


def test_dry_run_stores_nothing(bus, parts):
    out = modify(bus, PAPER_MODS["pass"], dry_run=True)
    assert out["dry_run"] and out["after"]["steps"][3] == "moveObj(?act1,?obj,toward(?act2))"
    assert steps(bus, "pass")[3] == "moveObj(?act1,?obj,forward)"


def test_concurrent_changes_to_one_script_are_all_applied(bus, parts):
    mods = [f"modifyAction(pass(self,brad,knife),insert(moveObj(self,knife,{d})),step())"
            for d in ("left", "right", "down", "up")]
    errors = []

    def go(m):
        try:
            modify(bus, m)
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)
    threads = [threading.Thread(target=go, args=(m,)) for m in mods]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []
    got = steps(bus, "pass")[5:]
    assert sorted(got) == sorted(f"moveObj(?act1,?obj,{d})" for d in ("left", "right", "down", "up"))


def test_learn_a_script_from_ground_steps(bus, parts):
    out = ask(bus, "modifier", "learn", {"predicate":
              "learnAction(self,present(self,brad,knife),steps(findObj(self,knife),graspObj(self,knife),"
              "moveObj(self,knife,toward(brad))))"}).body
    assert out["decision"] == "create"
    s = ask(bus, "actiondb", "lookup", {"goal": "present(self,brad,knife)"}).body
    assert s["found"] and s["script"]["params"] == [{"act": "agent"}, {"act2": "agent"}, {"obj": "object"}]
    assert s["script"]["steps"] == ["findObj(?act,?obj)", "graspObj(?act,?obj)", "moveObj(?act,?obj,toward(?act2))"]
    with pytest.raises(RemoteError, match="UnknownNameError"):
        ask(bus, "modifier", "learn", {"predicate": "learnAction(self,x(self),steps(fly(self)))"})


def test_the_modifier_says_when_the_actiondb_is_gone(bus, db_dir):
    with started(bus, Modifier()):
        with pytest.raises(RemoteError, match="actiondb"):
            modify(bus, PAPER_MODS["pass"])


def test_a_catalog_without_types_needs_a_digest_the_modifier_holds():
    from minidiarc.agent.errors import MessageError
    from minidiarc.agent.messages import Message
    from minidiarc.components.modifier import Snapshot
    body = {"seq": 1, "scripts": [], "versions": {}, "live": {}, "types_digest": "f" * 32}
    with pytest.raises(MessageError, match="not one the modifier holds"):
        Snapshot(Message("catalog", body))
