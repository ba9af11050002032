"""Bus and Component in one process: real zenoh sessions (a loopback peer listening nowhere)."""

from __future__ import annotations

import json
import queue
import threading
import time

import pytest

from minidiarc.agent.bus import Bus
from minidiarc.agent.component import Component, State, event_key, rpc_key
from minidiarc.agent.errors import BusError, BusTimeoutError, RemoteError
from minidiarc.agent.messages import MAX_MESSAGE_BYTES
from minidiarc.agent.terms import parse_term


class Store(Component):
    name = "store"

    def requests(self):
        return {"put": self.put, "get": self.get, "boom": self.boom, "goal": self.goal, "slow": self.slow,
                "bad-reply": lambda m: ["not", "a", "dict"]}

    def setup(self):
        self.data = {}
        self.slept = threading.Event()

    def put(self, msg):
        self.data[msg.text("k")] = msg.body.get("v")
        return {}

    def get(self, msg):
        return {"v": self.data.get(msg.text("k"))}

    def boom(self, msg):
        raise ValueError("the handler failed on purpose")

    def goal(self, msg):
        return {"echo": msg.formula("goal")}

    def slow(self, msg):
        time.sleep(msg.field("s", float))
        self.slept.set()
        return {}


@pytest.fixture
def store(bus):
    c = Store()
    c.start(bus)
    yield c
    c.stop()


def ask(bus, kind, body=None, **kw):
    return bus.request(rpc_key("store"), kind, body, **kw)


def still_serving(bus):
    ask(bus, "put", {"k": "a", "v": 42})
    assert ask(bus, "get", {"k": "a"}).body["v"] == 42


def test_request_reply(bus, store):
    reply = ask(bus, "put", {"k": "x", "v": [1, 2]})
    assert reply.kind == "reply" and reply.sender == "robot/store"
    assert ask(bus, "get", {"k": "x"}).body["v"] == [1, 2]
    assert ask(bus, "ping").body == {"component": "store",
                                     "kinds": ["bad-reply", "boom", "get", "goal", "ping", "put", "slow"]}
    assert store.state is State.RUNNING


def test_goal_predicates_travel_as_canonical_text(bus, store):
    assert ask(bus, "goal", {"goal": parse_term("pass(self,brad,knife)")}).body["echo"] == "pass(self,brad,knife)"


@pytest.mark.parametrize("send, kind, match", [
    (lambda b: ask(b, "boom"), "ValueError", "the handler failed on purpose"),
    (lambda b: ask(b, "fly"), "MessageError", "does not accept 'fly' requests; it accepts: bad-reply, boom"),
    (lambda b: ask(b, "get", {}), "MessageError", "missing field 'k'"),
    (lambda b: ask(b, "goal", {"goal": "pass(self,"}), "MessageError", "field 'goal' is not a canonical formula"),
    (lambda b: ask(b, "bad-reply"), "MessageError", "returned list, expected a reply body"),
    (lambda b: b.request_bytes(rpc_key("store"), b"{oops"), "MessageError", "not JSON"),
    (lambda b: b.request_bytes(rpc_key("store"), b""), "MessageError", "empty message"),
    (lambda b: b.request_bytes(rpc_key("store"), json.dumps(
        {"v": 9, "kind": "get", "id": "1", "sender": "t", "body": {}}).encode()), "MessageError",
     "unsupported message version 9"),
    (lambda b: b.request_bytes(rpc_key("store"), b" " * (MAX_MESSAGE_BYTES + 10)), "MessageError",
     "exceeds the limit"),
])
def test_error_replies_and_the_service_keeps_serving(bus, store, send, kind, match):
    with pytest.raises(RemoteError, match=match) as info:
        send(bus)
    assert info.value.kind == kind and info.value.key == "minidiarc/robot/store/rpc"
    still_serving(bus)


def test_nobody_serving_fails_without_waiting_for_the_deadline(bus):
    with pytest.raises(BusTimeoutError, match="nothing serves it"):     # not "no reply ... within 60 s"
        bus.request("nobody/rpc", "get", timeout=60)


def test_a_slow_service_times_out_at_its_deadline_then_serves_again(bus, store):
    with pytest.raises(BusTimeoutError, match="the service did not answer within 0.2 s"):
        ask(bus, "slow", {"s": 0.6}, timeout=0.2)
    assert store.slept.wait(10)  # the one worker finishes the slow request
    still_serving(bus)


def test_require_alive_fails_fast_when_the_token_is_missing(bus):
    bus.serve("ghost/rpc", lambda m: {})  # served, but nobody declared "ghost" alive
    with pytest.raises(BusTimeoutError, match="ghost is not alive"):
        bus.request("ghost/rpc", "x", timeout=60, require_alive="ghost")
    with bus.declare_alive("ghost"):
        assert bus.request("ghost/rpc", "x", require_alive="ghost").kind == "reply"


def test_request_fails_fast_when_the_token_goes_during_the_request(bus):
    release = threading.Event()
    bus.serve("hang/rpc", lambda m: release.wait(3) and {})
    token = bus.declare_alive("hang")
    threading.Timer(0.2, token.close).start()
    try:
        with pytest.raises(BusTimeoutError, match="hang is gone"):
            bus.request("hang/rpc", "x", timeout=60, require_alive="hang")
    finally:
        release.set()


def test_liveliness_watch_and_query(bus):
    changes: queue.SimpleQueue = queue.SimpleQueue()
    before = bus.declare_alive("early")
    bus.watch_alive("*", lambda name, alive: changes.put((name, alive)))
    assert changes.get(timeout=1) == ("early", True)  # history: tokens already alive are seen
    later = bus.declare_alive("late")
    assert changes.get(timeout=1) == ("late", True)
    assert bus.alive("late") and not bus.alive("nobody")
    assert bus.alive_names() == {"early", "late"}
    later.close()
    assert changes.get(timeout=1) == ("late", False)
    assert not bus.alive("late") and bus.alive_names() == {"early"}
    before.close()


def test_publish_subscribe_in_one_process(bus):
    got: queue.SimpleQueue = queue.SimpleQueue()

    def on_event(key, msg):
        if msg.kind == "raise":
            raise RuntimeError("callbacks' exceptions are logged, not propagated")
        got.put((key, msg.kind, dict(msg.body)))

    sub = bus.subscribe("*/events/**", on_event)
    bus.publish(event_key("goals", "result"), "raise")
    bus.publish(event_key("goals", "result"), "done", {"goal": parse_term("pass(self,brad,knife)")})
    bus._session.put(bus.key("goals/events/junk"), b"not json")  # a malformed event is dropped
    bus.publish("elsewhere", "ignored")
    bus.publish(event_key("goals", "result"), "last")           # delivered in order: after it, nothing is due
    assert got.get(timeout=1) == ("goals/events/result", "done", {"goal": "pass(self,brad,knife)"})
    assert got.get(timeout=1)[1] == "last"
    assert got.empty() and sub.dropped == 1 and sub.received == 3


def test_component_events_and_lifecycle(bus):
    heard: queue.SimpleQueue = queue.SimpleQueue()

    class Listener(Component):
        name = "listener"

        def subscriptions(self):
            return {event_key("store", "changed"): lambda key, msg: heard.put(msg.body["k"])}

    listener, store = Listener(), Store()
    listener.start(bus)
    store.start(bus)
    assert bus.alive("store") and bus.alive("listener")
    store.emit("changed", "changed", {"k": "a"})
    assert heard.get(timeout=1) == "a"
    assert listener.call("store", "ping").body["component"] == "store"
    store.stop()
    store.stop()  # idempotent
    assert store.state is State.STOPPED and not bus.alive("store")
    with pytest.raises(BusTimeoutError):
        listener.call("store", "ping", timeout=1)
    with pytest.raises(BusError, match="not running"):
        store.emit("changed", "changed")
    store.start(bus)  # may be started again
    assert ask(bus, "ping").body["component"] == "store"
    store.stop()
    listener.stop()


def test_reserved_and_missing_names():
    class Bad(Component):
        name = "bad"

        def requests(self):
            return {"ping": lambda m: {}}

    with Bus("robot") as b, pytest.raises(BusError, match="'ping' is reserved"):
        Bad().start(b)
    with pytest.raises(BusError, match="no component name"):
        Component()


def test_keys_are_checked(bus):
    for key in ("", "a//b", "a/*/b", "a b", "/a"):
        with pytest.raises(BusError, match="must be"):
            bus.serve(key, lambda m: {})
    with pytest.raises(BusError, match="agent name"):
        Bus("two words")


def test_close_is_idempotent_and_joins_workers():
    before = set(threading.enumerate())
    b = Bus("robot")
    c = Store()
    c.start(b)
    b.subscribe("x", lambda k, m: None)
    b.watch_alive("*", lambda n, a: None)
    b.request(rpc_key("store"), "get", {"k": "a"}, require_alive="store")
    assert len(set(threading.enumerate()) - before) >= 3
    b.close()
    b.close()
    assert set(threading.enumerate()) - before == set()
    with pytest.raises(BusError, match="closed"):
        b.request("store/rpc", "get")
    with pytest.raises(BusError, match="closed"):
        b.publish("x", "y")
    c.stop()  # stopping a component whose bus is gone is harmless


def test_a_request_queued_when_its_service_closes_is_refused_not_left_waiting(bus):
    started = threading.Event()

    def handler(msg):
        started.set()
        time.sleep(0.3)
        return {"done": True}

    service = bus.serve("slow/rpc", handler)            # one worker: the second request waits in the queue
    results: dict = {}

    def ask_it(label):
        try:
            results[label] = bus.request("slow/rpc", "go", timeout=5).body["done"]
        except Exception as e:           # the refusal is an error reply
            results[label] = e

    first = threading.Thread(target=ask_it, args=("first",))
    first.start()
    assert started.wait(2)
    second = threading.Thread(target=ask_it, args=("second",))
    second.start()
    time.sleep(0.05)                                      # queued behind the first
    service.close()
    first.join(3)
    second.join(3)
    assert results["first"] is True                       # the one being handled finishes
    assert isinstance(results["second"], RemoteError) and "closing" in str(results["second"])


def test_a_service_with_many_workers_closes_and_joins_them_all(caplog):
    before = set(threading.enumerate())
    with Bus("robot") as b:
        service = b.serve("many/rpc", lambda m: {"ok": True}, workers=8)
        assert b.request("many/rpc", "go").body["ok"] is True
        assert len(set(threading.enumerate()) - before) >= 8
        service.close()                 # every worker is waiting in zenoh's channel: all must wake and stop
    assert set(threading.enumerate()) - before == set()
    assert "did not finish" not in caplog.text


def test_requests_are_handled_at_once_by_as_many_workers_and_one_waits_in_zenoh():
    """Eight requests that each wait for all eight are answered: the workers handle them together. Of
    the idle workers only one waits in zenoh's channel (a thread waiting there wakes every few ms to
    check for signals, taking the GIL; hundreds did in a team's process), the others on a Python lock."""
    import inspect
    import sys
    from minidiarc.agent.bus import Service
    together = threading.Barrier(8, timeout=10)

    def handler(msg):
        together.wait()
        return {"ok": True}

    with Bus("robot") as b:
        service = b.serve("together/rpc", handler, workers=8)
        replies: list = []
        callers = [threading.Thread(target=lambda: replies.append(b.request("together/rpc", "go", timeout=15)))
                   for _ in range(8)]
        for t in callers:
            t.start()
        for t in callers:
            t.join(20)
        assert len(replies) == 8 and all(r.body["ok"] for r in replies)
        source, first = inspect.getsourcelines(Service._run)
        recv_line = first + next(i for i, line in enumerate(source) if "self._channel.recv()" in line)
        deadline = time.monotonic() + 5
        while True:                      # the workers go back to waiting after their replies
            waiting = [f.f_lineno for tid, f in sys._current_frames().items()
                       if f.f_code is Service._run.__code__ and any(t.ident == tid for t in service._threads)]
            if len(waiting) == 8 or time.monotonic() > deadline:
                break
            time.sleep(0.01)
        assert len(waiting) == 8
        assert waiting.count(recv_line) == 1
