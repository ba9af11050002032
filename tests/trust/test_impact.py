"""Impact on other skills: which scripts will run the new version (an overwrite reaches the users that
called the current one, and their users in turn) and which keep the original (a retain), worked out by
the store's resolution rule, and named in the confirmation."""

from __future__ import annotations

from minidiarc.agent import codec
from minidiarc.agent.decision import Decision, decide
from minidiarc.agent.messages import Message
from minidiarc.agent.modification import parse_modification
from minidiarc.agent.operators import apply_modification
from minidiarc.agent.store import ScriptStore, shipped_db_path
from minidiarc.components.modifier import Snapshot, reach, resolve
from minidiarc.components.nl.generation import impact

from helpers import hear, robot, seed, submit
from zoo import EXERCISE, SERVE

WORKOUT = "name: workout\nparams: [{act: agent}]\nsteps: ['exercise(?act)', 'crouch(?act)']\n"


def snapshot(*extra: str, live: dict | None = None, seq: int = 100) -> Snapshot:
    with ScriptStore.open(shipped_db_path(), writable=False) as s:
        scripts = [s.lookup(n) for n in s.names()] + [codec.loads(t) for t in extra]
        types = s.types.to_dict()
    names = [x.name for x in scripts]
    live = {n: [[1, 1]] for n in names} | (live or {})
    body = {"seq": seq, "types": types, "scripts": [codec.to_dict(x) for x in scripts],
            "versions": {n: v[-1][0] for n, v in live.items()}, "live": live}
    return Snapshot(Message("catalog", body))


def change(cat: Snapshot, predicate: str):
    result = apply_modification(parse_modification(predicate), cat)
    return result, decide(result.original, result.script)


def test_resolve_follows_the_stores_rule():
    live = [(1, 5), (2, 9)]
    assert resolve(live, 7) == 1 and resolve(live, 9) == 2 and resolve(live, 3) == 2 and resolve(live, None) == 2
    assert resolve([], 4) is None


def test_an_overwrite_reaches_users_and_their_users():
    cat = snapshot(EXERCISE, WORKOUT, live={"exercise": [[1, 20]], "workout": [[1, 30]]})
    result, decision = change(cat, "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))")
    assert decision is Decision.OVERWRITE
    assert reach(result, decision, cat) == (["exercise", "workout"], [])


def test_a_retain_leaves_users_on_the_original():
    cat = snapshot(SERVE, live={"serve": [[1, 20]]})
    result, decision = change(cat, "modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))")
    assert decision is Decision.RETAIN
    assert reach(result, decision, cat) == ([], ["serve"])


def test_a_user_written_against_an_older_retained_version_keeps_it_after_an_overwrite():
    # pickUp v1 since 1, v2 (retained beside it) since 50; serve was written at 20, so it calls v1
    cat = snapshot(SERVE, live={"serve": [[1, 20]], "pickUp": [[1, 1], [2, 50]]})
    result, decision = change(cat, "modifyAction(pickUp(self,knife),insert(locate(self,brad)),step())")
    assert decision is Decision.OVERWRITE
    assert reach(result, decision, cat) == ([], ["serve"])
    cat = snapshot(SERVE, live={"serve": [[1, 60]], "pickUp": [[1, 1], [2, 50]]})
    assert reach(*change(cat, "modifyAction(pickUp(self,knife),insert(locate(self,brad)),step())"), cat) == (["serve"], [])


def test_impact_sentences():
    assert impact() == "" and impact([], []) == ""
    assert impact(["exercise"]) == "The script exercise now uses the new version."
    assert impact(["exercise", "workout"]) == "The scripts exercise and workout now use the new version."
    assert impact(kept=["serve"]) == "The script serve still uses the old one."
    assert impact(["a"], ["b", "c"]) == "The script a now uses the new version. The scripts b and c still use the old one."


def test_the_outcome_and_the_reply_name_the_scripts_reached(bus, db_dir):
    seed(db_dir, SERVE)
    with robot(bus, db_dir):
        retain = submit(bus, "modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))")
        assert retain.ok and retain.reply["users"] == ["serve"] and retain.reply["kept"] == ["serve"]
        assert retain.reply["affected"] == []
        over = hear(bus, "When you pass me the knife replace move the knife forward with move the knife toward me.")
        assert over["reply"]["users"] == [] and over["text"].endswith("instead of forward.")
        said = hear(bus, "When you pick up the knife locate me first.")
        assert said["text"] == ("Ok. When I pick up the knife I will now also locate you before I find it. "
                                "The script serve still uses the old one.")
