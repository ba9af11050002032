"""An agent with one process per component: two people changing the same script at once, and components
SIGKILLed in the middle of a goal.

- **Concurrent changes**: two client processes (each its own zenoh client session on the agent's router)
  send the modifier ``modify`` requests on the same script at the same instant, round after round. Both
  changes are applied, in some order: the second was made against the version the first produced (the
  modifier retries on the actiondb's conflict), and the script afterwards holds both.
- **Dying components**: the body, or the action database, SIGKILLed mid-goal: the goal fails (within a
  second: the ``perf`` test) with ``notResponding(body)`` / ``notResponding(actiondb)`` and an English
  reply saying so; restarted (only that component), the agent serves again, and the store lost nothing.

tests/components/test_robustness.py kills the body mid-grasp through ``submit``; here it is through
``hear`` (the English), and the action database too.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from minidiarc.agent import codec
from minidiarc.app.launcher import Robot
from minidiarc.agent.store import ScriptStore, copy_store, shipped_db_path
from minidiarc.agent.terms import parse_term

# on one worker: one agent in processes for the module
pytestmark = pytest.mark.xdist_group("processes-dying")

CLIENT = Path(__file__).with_name("modify_client.py")
ROUNDS = int(os.environ.get("MINIDIARC_CONCURRENT_ROUNDS", "12"))

P = parse_term


@pytest.fixture(scope="module")
def agent(tmp_path_factory):
    db = copy_store(shipped_db_path(), tmp_path_factory.mktemp("procs") / "db")
    a = Robot.start(db=db, processes=True)
    try:
        yield a
    finally:
        a.stop()


def steps_of(agent, name: str) -> list[str]:
    return agent.script(name)["steps"]


def current_version(agent, name: str) -> int:
    return agent.call("actiondb", "versions", {"name": name}).body["current"]


# --- two people at once -----------------------------------------------------------------------------------

class Client:
    def __init__(self, agent):
        self.proc = subprocess.Popen([sys.executable, str(CLIENT), agent.bus.agent, str(agent.config["router"])],
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)

    def ready(self):
        line = self.proc.stdout.readline()
        assert json.loads(line or "{}").get("ready"), self.proc.stderr.read()

    def go(self, at: float, predicate: str):
        self.proc.stdin.write(f"go {at} {predicate}\n")
        self.proc.stdin.flush()

    def outcome(self) -> dict:
        line = self.proc.stdout.readline()
        assert line, self.proc.stderr.read()
        return json.loads(line)

    def close(self):
        try:
            if self.proc.poll() is None:
                self.proc.stdin.write("quit\n")
                self.proc.stdin.flush()
                self.proc.wait(10)
        except (OSError, subprocess.TimeoutExpired):
            pass
        finally:
            if self.proc.poll() is None:
                self.proc.kill()
                self.proc.wait()


def toggle(who: str, round_: int) -> tuple[str, str]:
    """Client ``who``'s change in a round: even rounds insert its own step into pass, odd rounds remove it."""
    step = f"locate(self,{who})"
    if round_ % 2 == 0:
        return step, f"modifyAction(pass(self,brad,knife),insert({step}),step())"
    return step, f"modifyAction(pass(self,brad,knife),remove({step}),step())"


def test_two_clients_changing_the_same_script_at_once_lose_nothing(agent):
    clients = [Client(agent), Client(agent)]
    names = ["andy", "laura"]
    overlapped = 0
    try:
        for c in clients:
            c.ready()
        for r in range(ROUNDS):
            before = current_version(agent, "pass")
            at = time.time() + 0.05
            for c, who in zip(clients, names):
                c.go(at, toggle(who, r)[1])
            outcomes = [c.outcome() for c in clients]
            for o in outcomes:
                assert "error" not in o, (r, o)
                assert o["name"] == "pass" and o["decision"] in ("overwrite", "retain"), (r, o)
            first, second = sorted(outcomes, key=lambda o: o["version"])
            # both applied, in some order: the first against the version before the round, the second
            # against the first's -- neither was made against a stale version
            assert first["replaced"] == before, (r, before, outcomes)
            assert second["replaced"] == first["version"], (r, outcomes)
            assert current_version(agent, "pass") == second["version"]
            steps = steps_of(agent, "pass")
            for who in names:
                lifted = f"locate(?act1,{who})"
                assert (lifted in steps) == (r % 2 == 0), (r, who, steps)
            a, b = outcomes
            overlapped += a["t0"] < b["t1"] and b["t0"] < a["t1"]
    finally:
        for c in clients:
            c.close()
    print(f"\nconcurrent changes: {ROUNDS} rounds, the two requests overlapped in {overlapped}")
    assert overlapped >= ROUNDS // 2, "the two clients' requests hardly ever overlapped: no concurrency tested"
    # every change is in the store's history, in order, and persisted
    with ScriptStore.open(agent.config["db"], writable=False) as store:
        records = [rec for rec in store.history("pass") if rec["event"] != "import"]
        assert len(records) >= 2 * ROUNDS
        assert store.lookup("pass") == codec.from_dict(agent.script("pass"))


# --- dying components ----------------------------------------------------------------------------------

def hear_in_background(agent, text: str):
    box: dict = {}
    thread = threading.Thread(target=lambda: box.setdefault("r", agent.hear(text, "brad")))
    thread.start()
    return thread, box


def wait_for_step(agent, step: str):
    started = threading.Event()
    sub = agent.bus.subscribe("sequencer/events/step", lambda k, m: started.set()
                              if m.body["step"] == step and m.body["status"] == "started" else None)
    return started, sub


def pids(agent) -> dict[str, int]:
    return {name: child.pid for name, child in agent.children.items()}


def kill_during(agent, step: str, victim: str):
    """Say "pass me the knife", SIGKILL ``victim`` once ``step`` has started, and
    return the robot's reply, the seconds from the kill to the reply, and the other components' pids."""
    started, sub = wait_for_step(agent, step)
    try:
        thread, box = hear_in_background(agent, "pass me the knife")
        assert started.wait(20)
        others = {n: p for n, p in pids(agent).items() if n != victim}
        killed = time.monotonic()
        agent.kill(victim)
        thread.join(10)
        took = time.monotonic() - killed
    finally:
        sub.close()
    return box["r"], took, others


def test_the_body_killed_mid_goal_fails_it_in_words_and_the_agent_serves_again(agent):
    agent.call("body", "configure", {"pace": 1.0})            # real time: the grasp takes about two seconds
    r, took, others = kill_during(agent, "graspObj(self,knife)", "body")
    print(f"\nbody SIGKILLed mid-grasp: the goal failed {took * 1e3:.0f} ms later: {r['text']!r}")
    assert r["status"] == "failed" and not r["ok"]
    assert P(r["justification"]) == P("cannot(pass(self,brad,knife),because(notResponding(body)))")
    assert r["text"].startswith("Sorry, I cannot pass you the knife") and "body is not responding" in r["text"], r
    agent.restart("body")
    assert {n: p for n, p in pids(agent).items() if n != "body"} == others     # nothing else restarted
    again = agent.hear("pass me the knife", "brad")
    assert again["ok"], again
    assert agent.world("not(within_reach(knife,brad))")


def test_the_action_database_killed_mid_goal_fails_it_and_loses_nothing(agent):
    agent.call("body", "configure", {"pace": None})          # as fast as it goes: each step a few 10 ms
    agent.call("body", "reset", {})
    agent.call("goals", "believe", {"formulas": ["not(holding(self,knife))"]})
    version, script = current_version(agent, "pass"), agent.script("pass")
    r, took, others = kill_during(agent, "graspObj(self,knife)", "actiondb")
    print(f"\nactiondb SIGKILLed mid-goal: the goal failed {took * 1e3:.0f} ms later: {r['text']!r}")
    assert P(r["justification"]) == P("cannot(pass(self,brad,knife),because(notResponding(actiondb)))"), r
    assert r["text"].startswith("Sorry, I cannot pass you the knife") and "not responding" in r["text"], r
    assert r["reply"]["failed_step"] == "graspObj(self,knife)"     # stopped in the grasp, not after it
    agent.restart("actiondb")
    assert {n: p for n, p in pids(agent).items() if n != "actiondb"} == others
    assert current_version(agent, "pass") == version and agent.script("pass") == script   # nothing lost
    agent.call("body", "reset", {})
    agent.call("goals", "believe", {"formulas": ["not(holding(self,knife))"]})
    again = agent.hear("pass me the knife", "brad")
    assert again["ok"], again


@pytest.mark.perf
@pytest.mark.parametrize("victim", ["body", "actiondb"])
def test_a_component_killed_during_a_long_primitive_fails_the_goal_within_a_second(agent, victim):
    agent.call("body", "configure", {"pace": 1.0})
    agent.call("body", "reset", {})
    agent.call("goals", "believe", {"formulas": ["not(holding(self,knife))"]})
    try:
        r, took, _ = kill_during(agent, "graspObj(self,knife)", victim)
    finally:
        agent.restart(victim)
        agent.call("body", "configure", {"pace": None})
    assert P(r["justification"]) == P(f"cannot(pass(self,brad,knife),because(notResponding({victim})))")
    assert took < 1.0, f"failed {took:.2f} s after the kill"


def test_a_dead_component_is_named_in_words_a_person_knows():
    from minidiarc.components.nl import explain
    text = explain(P("cannot(pass(self,brad,knife),because(notResponding(actiondb)))"), "brad")
    assert "actiondb" not in text and "action database" in text, text
