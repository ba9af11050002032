"""Across OS processes: a router (hub) in this process on 127.0.0.1, components in children started
with subprocess (never fork), connected as zenoh clients."""

from __future__ import annotations

import os
import queue
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from minidiarc.agent.bus import Bus, client_config, free_port, open_router, tcp_endpoint
from minidiarc.agent.component import event_key, rpc_key, run_component_process
from minidiarc.agent.errors import BusError, BusTimeoutError, RemoteError

from bus_child import ticks_heard

HERE = Path(__file__).parent
CHILD_ENV = {**os.environ, "PYTHONPATH": os.pathsep.join([str(HERE), os.environ.get("PYTHONPATH", "")])}


@pytest.fixture
def port():
    return free_port()


@pytest.fixture
def hub(port):
    with open_router(port, agent="robot") as bus:
        yield bus


@pytest.fixture
def echo(hub, port):
    proc = run_component_process("bus_child:Echo", "robot", tcp_endpoint(port), env=CHILD_ENV)
    try:
        proc.wait_ready(hub, timeout=10)
        yield proc
    finally:
        proc.stop()


def test_request_reply_across_processes(hub, echo):
    reply = hub.request(rpc_key("echo"), "echo", {"x": [1, "two"]}, require_alive="echo")
    assert dict(reply.body) == {"x": [1, "two"]} and reply.sender == "robot/echo"
    with pytest.raises(RemoteError, match="field 'goal' is not a canonical formula") as info:
        hub.request(rpc_key("echo"), "goal", {"goal": "pass(self"})
    assert info.value.kind == "MessageError"
    assert hub.request(rpc_key("echo"), "goal", {"goal": "on(a,b)"}).body["goal"] == "on(a,b)"


def test_a_client_in_this_process_reaches_the_child_through_the_hub(hub, echo, port):
    with Bus("robot", client_config(port)) as client:
        assert client.wait_alive("echo", timeout=2)
        assert client.request(rpc_key("echo"), "echo", {"n": 1}).body["n"] == 1


def test_a_sigkilled_component_is_seen_gone_and_fails_the_request_it_was_serving(hub, echo):
    gone, asleep = threading.Event(), threading.Event()
    hub.watch_alive("echo", lambda name, alive: None if alive else gone.set())
    sub = hub.subscribe(event_key("echo", "sleeping"), lambda key, msg: asleep.set())
    result: queue.SimpleQueue = queue.SimpleQueue()

    def stuck_request():  # in flight when the child dies
        try:
            hub.request(rpc_key("echo"), "sleep", {"seconds": 60, "announce": True}, timeout=120,
                        require_alive="echo")
            result.put("replied")
        except BusTimeoutError as e:
            result.put(e.reason)

    t = threading.Thread(target=stuck_request)
    t.start()
    try:
        assert asleep.wait(10)                   # the child is serving it
        echo.kill()
        assert gone.wait(10)
        outcome = result.get(timeout=30)         # long before its 120 s: it fails with the death
    finally:
        sub.close()
        t.join(30)
    # the death, seen as the token gone or as the replier gone; never "did not answer within 120 s"
    assert outcome in ("echo is gone", "nothing serves it, or it did not answer"), outcome
    assert not hub.alive("echo")


def test_events_to_and_from_a_child_are_delivered(hub, echo):
    n = 500
    assert ticks_heard(hub, n) == n

    got: queue.SimpleQueue = queue.SimpleQueue()
    hub.subscribe(event_key("echo", "out"), lambda key, msg: got.put(msg.body["i"]))
    assert hub.request(rpc_key("echo"), "emit", {"n": 50}).body == {"sent": 50}
    assert [got.get(timeout=2) for _ in range(50)] == list(range(50))


def test_a_client_may_start_before_the_hub(port):
    proc = run_component_process("bus_child:Echo", "robot", port, env=CHILD_ENV, wait=10)
    try:
        time.sleep(0.5)
        assert proc.running()
        with open_router(port, agent="robot") as hub:
            proc.wait_ready(hub, timeout=5)
            assert hub.request(rpc_key("echo"), "echo", {"late": True}).body["late"] is True
    finally:
        proc.stop()


def test_a_child_that_cannot_start_says_why(hub, port):
    proc = run_component_process("bus_child:Nope", "robot", port, env=CHILD_ENV,
                                 stderr=subprocess.PIPE)
    with pytest.raises(BusError, match="exited with code 1"):
        proc.wait_ready(hub, timeout=10)
    assert b"error: component factory 'bus_child:Nope': bus_child has no 'Nope'" in proc.popen.stderr.read()
    proc.popen.stderr.close()


CLOSING = r"""
import sys, threading
from minidiarc.agent.bus import Bus, client_config
from minidiarc.agent.component import rpc_key
sys.path.insert(0, sys.argv[2])
from bus_child import Echo
bus = Bus("robot", client_config(int(sys.argv[1])))
try:
    echo = Echo(); echo.start(bus)
    bus.subscribe("**", lambda k, m: None)
    bus.watch_alive("*", lambda n, a: None)
    assert bus.request(rpc_key("echo"), "echo", {"a": 1}, require_alive="echo").body["a"] == 1
    bus.publish("x", "y")
finally:
    bus.close()
print(sorted(t.name for t in threading.enumerate()))
"""


def test_close_leaves_no_threads_and_the_process_exits(hub, port):
    done = subprocess.run([sys.executable, "-c", CLOSING, str(port), str(HERE)], capture_output=True,
                          timeout=15, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "['MainThread']"
