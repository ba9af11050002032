"""Helpers of the trust tests: the components on a real loopback bus with a physics-free body.

:class:`ScriptedBody` is a real Component on the real bus (not a stand-in for one of ours): it performs
every primitive it is told and records the order, so a test can see what the robot did, and nothing else.
"""

from __future__ import annotations

import time
from contextlib import contextmanager
from pathlib import Path

from minidiarc.agent import codec
from minidiarc.agent.component import Component, rpc_key
from minidiarc.agent.app.launcher import GoalResult
from minidiarc.agent.store import ScriptStore
from minidiarc.components.actiondb import ActionDB
from minidiarc.components.goals import GoalManager
from minidiarc.components.goals.roles import Roles
from minidiarc.components.modifier import Modifier
from minidiarc.components.nl.component import Language
from minidiarc.components.sequencer import Sequencer
from zoo import EXERCISE

PRIMITIVES = {"findObj": ["agent", "object"], "graspObj": ["agent", "object"],
              "moveObj": ["agent", "object", "direction"], "releaseObj": ["agent", "object"],
              "locate": ["agent", "agent"], "raise": ["agent", "bodypart"], "lower": ["agent", "bodypart"],
              "crouch": ["agent"], "standUp": ["agent"], "placeOn": ["agent", "object", "object"]}


SERVE = """name: serve
params: [{act1: agent}, {act2: agent}, {obj: object}]
steps: ["pickUp(?act1,?obj)", "handOver(?act1,?act2,?obj)"]
"""

PICKUP_WITH_EFFECT = """name: pickUp
params: [{act1: agent}, {obj: object}]
post: ["holding(?act1,?obj)"]
steps: ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)"]
"""


class ScriptedBody(Component):
    name = "body"
    workers = 4

    def __init__(self, extra: dict | None = None):
        super().__init__()
        self.primitives = {**PRIMITIVES, **(extra or {})}
        self.performed: list[str] = []

    def requests(self):
        return {"info": self.info, "perform": self.perform, "cancel": lambda m: {"cancelled": True}}

    def info(self, msg):
        return {"robot": "scripted", "predicates": [],
                "primitives": [{"name": n, "params": t} for n, t in self.primitives.items()]}

    def perform(self, msg):
        self.performed.append(msg.text("step"))
        return {"ok": True, "reason": None, "message": "done", "violated": None, "cancelled": False}


def seed(db: Path, *texts: str) -> None:
    """Add scripts (script-file text) to the store in ``db`` the way a transcript brings them along."""
    with ScriptStore.open(db) as store:
        for t in texts:
            store.add(codec.loads(t), {"source": "test"})


@contextmanager
def robot(bus, db: Path, roles: Roles | None = None, facts=(), body: ScriptedBody | None = None):
    """Every component but the simulator on ``bus``; yields the body."""
    body = body or ScriptedBody()
    parts = [ActionDB(db), Modifier(), GoalManager(facts=list(facts), roles=roles), Sequencer(), body, Language()]
    done = []
    try:
        for c in parts:
            c.start(bus)
            done.append(c)
        for _ in range(500):
            if ask(bus, "actiondb", "primitives").body["performable"]:
                break
            time.sleep(0.01)
        yield body
    finally:
        for c in reversed(done):
            c.stop()


def ask(bus, component, kind, body=None, timeout=30.0):
    return bus.request(rpc_key(component), kind, body, timeout=timeout, require_alive=component)


def submit(bus, goal: str, speaker: str = "brad", **kw) -> GoalResult:
    return GoalResult.from_body(ask(bus, "goals", "submit", {"goal": goal, "speaker": speaker, **kw}).body)


def hear(bus, text: str, speaker: str = "brad") -> dict:
    return dict(ask(bus, "nl", "hear", {"text": text, "speaker": speaker}).body)


def current(bus, name: str):
    found = ask(bus, "actiondb", "lookup", {"name": name}).body
    return codec.from_dict(found["script"]) if found.get("found") else None


def history(bus, name: str | None = None) -> list[dict]:
    return ask(bus, "actiondb", "history", {"name": name} if name else {}).body["records"]
