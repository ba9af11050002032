"""Helpers of the component tests: starting components on a bus, asking them, and a physics-free body.

Nothing here is a stand-in for one of our components; :class:`FakeBody` is a real Component on the real
bus, used only where a test is about the sequencer's or goal manager's logic and not about physics.
"""

from __future__ import annotations

import threading
from contextlib import contextmanager

from minidiarc.agent.component import Component, rpc_key


@contextmanager
def started(bus, *components):
    """Start components on ``bus`` (in order), stop them (in reverse) afterwards."""
    done = []
    try:
        for c in components:
            c.start(bus)
            done.append(c)
        yield components
    finally:
        for c in reversed(done):
            c.stop()


def ask(bus, component, kind, body=None, timeout=10.0):
    return bus.request(rpc_key(component), kind, body, timeout=timeout, require_alive=component)


class FakeBody(Component):
    """A body without physics: performs every step it is told, except the ones in ``fail`` (step text ->
    reason text); ``hold`` makes a perform wait until released; records what it was asked."""

    name = "body"
    workers = 4

    def __init__(self, fail=None, predicates=("holding", "see", "on")):
        super().__init__()
        self.fail = dict(fail or {})
        self.predicates = list(predicates)
        self.performed: list[str] = []
        self.watched: list[list[str]] = []
        self.gate = threading.Event()
        self.gate.set()
        self.entered = threading.Event()

    def requests(self):
        return {"info": self.info, "perform": self.perform, "cancel": lambda m: {"cancelled": True}}

    def info(self, msg):
        return {"robot": "fake", "predicates": self.predicates,
                "primitives": [{"name": n, "params": t} for n, t in (
                    ("findObj", ["agent", "object"]), ("graspObj", ["agent", "object"]),
                    ("moveObj", ["agent", "object", "direction"]), ("releaseObj", ["agent", "object"]),
                    ("locate", ["agent", "agent"]))]}

    def perform(self, msg):
        step = msg.text("step")
        self.performed.append(step)
        self.watched.append(list(msg.field("watch", list, [])))
        self.entered.set()
        self.gate.wait(10)
        if step in self.fail:
            return {"ok": False, "reason": self.fail[step], "message": "told to fail", "violated": None,
                    "cancelled": False}
        return {"ok": True, "reason": None, "message": "done", "violated": None, "cancelled": False}
