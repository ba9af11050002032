"""Components run in child processes by the multi-process bus tests (``bus_child:Echo``), and what the tests
ask of them."""

from __future__ import annotations

import threading
import time

from minidiarc.agent.component import Component, event_key, rpc_key


class Echo(Component):
    """Echoes, sleeps on request, counts the ticks it hears, emits events when asked."""

    name = "echo"

    def setup(self):
        self.ticks = 0
        self._lock = threading.Lock()

    def requests(self):
        return {"echo": self.echo, "sleep": self.sleep, "count": self.count, "emit": self.emit_some,
                "goal": self.goal}

    def subscriptions(self):
        return {event_key("tester", "tick"): self.on_tick}

    def echo(self, msg):
        return dict(msg.body)

    def goal(self, msg):
        return {"goal": msg.formula("goal")}

    def sleep(self, msg):
        if msg.field("announce", bool, False):      # says "sleeping" first, for a test that acts meanwhile
            with self.bus.publisher(event_key(self.name, "sleeping")) as pub:
                if not pub.wait_for_subscribers(2.0):
                    raise TimeoutError("nobody subscribes to echo/events/sleeping")
                pub.publish("sleeping", {})
        time.sleep(msg.field("seconds", (int, float)))
        return {}

    def count(self, msg):
        with self._lock:
            return {"ticks": self.ticks}

    def on_tick(self, key, msg):
        with self._lock:
            self.ticks += 1

    def emit_some(self, msg):
        n = msg.field("n", int)
        with self.bus.publisher(event_key(self.name, "out")) as pub:
            if not pub.wait_for_subscribers(2.0):
                raise TimeoutError("nobody subscribes to echo/events/out")
            for i in range(n):
                pub.publish("out", {"i": i})
        return {"sent": n}


class Configured(Component):
    """Says the configuration it was built from, and whether any of it leaked into the environment."""

    def __init__(self, name: str, config: dict):
        super().__init__(name)
        self.config = config

    def requests(self):
        return {"config": self.says}

    def says(self, msg):
        import os
        return {"config": self.config, "in_env": sorted(k for k in os.environ if k.startswith("MINIDIARC_COMPONENT"))}


def configured(name: str, config: dict) -> Configured:
    return Configured(name, config)


def ticks_heard(hub, n: int) -> int:
    """Publish ``n`` ticks to the echo component and return how many it has heard in all (once it has
    heard ``n``, or after 3 s)."""
    with hub.publisher(event_key("tester", "tick")) as pub:
        assert pub.wait_for_subscribers(2.0)
        for i in range(n):
            pub.publish("tick", {"i": i})
    deadline = time.monotonic() + 3
    while hub.request(rpc_key("echo"), "count").body["ticks"] < n and time.monotonic() < deadline:
        time.sleep(0.02)
    return hub.request(rpc_key("echo"), "count").body["ticks"]
