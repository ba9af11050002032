"""The bus's request/reply round trip: the baseline of every path that crosses the bus.

The three topologies an agent's requests take: one process (a loopback peer listening nowhere,
requester and service on the same session); *remote* — this process is the hub, a router on
``tcp/127.0.0.1:PORT``, and the service is a zenoh client in a child process (the launcher asking a
component); and *relay* — requester and service are clients in two child processes and the request
crosses the router in this one (a component asking another, when each has its own process). On
each, two levels: *raw* zenoh — a ``get`` answered by a bare callback queryable that echoes the
payload — and the :class:`~minidiarc.agent.bus.Bus` API a component uses (``request``/``serve``: the
JSON envelope, the worker thread; liveliness-checked requests are not used here). The raw figure is
the Bus figure's baseline, and the raw round trips are the baseline of the utterance → stored path
(:mod:`minidiarc.bench.dialogue`).

Sessions are opened only through the kernel's builders (loopback, multicast scouting off); the raw
level reaches the session a :class:`Bus` opened, so zenoh is still imported by the bus module only.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from contextlib import contextmanager

from minidiarc.agent.bus import Bus, client_config, free_port, open_router

from .figures import Measurement, Spec
from .runner import PYTHON, Context, Family, child_env
from .stats import Summary

SPECS = (
    Spec("bus.local.raw.us", "µs", "raw zenoh get → callback queryable → reply, one process",
         None),
    Spec("bus.local.us", "µs", "Bus.request → Bus.serve → reply (the envelope, a worker thread), one process",
         "raw zenoh, one process"),
    Spec("bus.remote.raw.us", "µs", "raw zenoh get/reply across two processes (hub = router here, "
         "service = client child)", None),
    Spec("bus.remote.us", "µs", "Bus.request/serve across two processes, same topology",
         "raw zenoh, two processes"),
    Spec("bus.relay.raw.us", "µs", "raw zenoh get/reply between two client processes through the router "
         "(hub) in a third", None),
    Spec("bus.relay.us", "µs", "Bus.request/serve between two client processes through the router",
         "raw zenoh, the same topology"),
)

AGENT = "bench"
ECHO, RAW, READY = "bench/echo", "bench/raw", "bench-echo"


def _session(bus: Bus):
    """The zenoh session of ``bus`` (the raw level; configured by the kernel's builders)."""
    return bus._session


def serve_echo(bus: Bus):
    """An echo service at both levels on ``bus``; returns what to undeclare."""
    service = bus.serve(ECHO, lambda message: {})

    def on_query(query):
        with query:
            payload = query.payload
            query.reply(query.key_expr, payload.to_bytes() if payload is not None else b"")

    raw = _session(bus).declare_queryable(bus.key(RAW), on_query)
    return service, raw


def raw_request(bus: Bus, payload: bytes = b'{"kind":"ping"}') -> bytes:
    key = bus.key(RAW)
    replies = _session(bus).get(key, payload=payload, timeout=5.0)
    reply = replies.recv()
    if reply.ok is None:
        raise RuntimeError(f"raw request on {key} failed: {reply.err.payload.to_bytes()!r}")
    return reply.ok.payload.to_bytes()


def _rtts(bus: Bus, n: int) -> tuple[list[float], list[float]]:
    for _ in range(max(n // 10, 20)):          # warm-up: connections, routes, caches
        raw_request(bus)
        bus.request(ECHO, "ping", {})
    return interleaved_rtts(bus, n)


def interleaved_rtts(bus: Bus, n: int) -> tuple[list[float], list[float]]:
    """``n`` raw round trips and ``n`` Bus round trips to the echo :func:`serve_echo` declared on
    ``bus``, alternating (no warm-up)."""
    clock = time.perf_counter
    raw, api = [], []
    for _ in range(n):                          # interleaved, so drift falls on both
        t0 = clock()
        raw_request(bus)
        t1 = clock()
        bus.request(ECHO, "ping", {})
        t2 = clock()
        raw.append(t1 - t0)
        api.append(t2 - t1)
    return raw, api


def local_rtts(n: int) -> tuple[list[float], list[float]]:
    bus = Bus(AGENT)
    try:
        service, raw = serve_echo(bus)
        try:
            return _rtts(bus, n)
        finally:
            raw.undeclare()
    finally:
        bus.close()


@contextmanager
def _hub_with_echo():
    """A router here and the echo service in a client child, alive: yields (the router's bus, its port)."""
    port = free_port()
    router = open_router(port, agent=AGENT)
    echo = None
    try:
        echo = _echo_child(port)
        if not router.wait_alive(READY, timeout=20.0):
            raise RuntimeError("the echo child was not alive within 20 s: "
                               + (echo.stderr.read().decode(errors="replace")[-2000:] if echo.poll() is not None else ""))
        yield router, port
    finally:
        try:
            _stop_child(echo)
        finally:
            router.close()


def remote_rtts(n: int) -> tuple[list[float], list[float]]:
    """Round trips from the router here to the echo client child."""
    with _hub_with_echo() as (router, _):
        return _rtts(router, n)


def _echo_child(port: int):
    return subprocess.Popen([PYTHON, "-m", "minidiarc.bench.bus_rtt", "--serve", str(port)],
                            stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            env=child_env())


def _stop_child(child) -> None:
    if child is None:
        return
    try:
        child.stdin.close()            # the child's signal to close its session and exit
    except OSError:
        pass
    try:
        child.wait(10)
    except subprocess.TimeoutExpired:
        child.kill()
        child.wait()


def relay_rtts(n: int) -> tuple[list[float], list[float]]:
    """Round trips from a client child to the echo client child through the router here: the pinger
    child measures and prints its samples as JSON."""
    with _hub_with_echo() as (_, port):
        proc = subprocess.run([PYTHON, "-m", "minidiarc.bench.bus_rtt", "--ping", str(port), "--n", str(n)],
                              capture_output=True, text=True, env=child_env(), timeout=300)
        if proc.returncode != 0:
            raise RuntimeError(f"the relay pinger failed ({proc.returncode}): {proc.stderr.strip()[-2000:]}")
        data = json.loads(proc.stdout)
        return data["raw"], data["api"]


def measure(ctx: Context) -> dict:
    n = ctx.reps(3000, 400)
    us = 1e6
    raw, api = local_rtts(n)
    out = {"bus.local.raw.us": Measurement.of(Summary.of(raw), scale=us),
           "bus.local.us": Measurement.of(Summary.of(api), Summary.of(raw), scale=us)}
    raw, api = remote_rtts(n)
    out["bus.remote.raw.us"] = Measurement.of(Summary.of(raw), scale=us)
    out["bus.remote.us"] = Measurement.of(Summary.of(api), Summary.of(raw), scale=us)
    raw, api = relay_rtts(n)
    out["bus.relay.raw.us"] = Measurement.of(Summary.of(raw), scale=us)
    out["bus.relay.us"] = Measurement.of(Summary.of(api), Summary.of(raw), scale=us)
    return out


FAMILY = Family("bus", "Bus baseline", SPECS, measure)


def child_main(port: int) -> int:
    """The echo service of the two-process figures: serve until stdin closes, then close the session."""
    bus = Bus(AGENT, client_config(port, wait=20.0))
    try:
        service, raw = serve_echo(bus)
        bus.declare_alive(READY)
        sys.stdin.read()
        raw.undeclare()
    finally:
        bus.close()
    return 0


def ping_main(port: int, n: int) -> int:
    """The requester of the relay figures: a client of the hub timing round trips to the echo child."""
    bus = Bus(AGENT, client_config(port, wait=20.0))
    try:
        if not bus.wait_alive(READY, timeout=20.0):
            raise SystemExit("the echo child is not alive")
        raw, api = _rtts(bus, n)
    finally:
        bus.close()
    json.dump({"raw": raw, "api": api}, sys.stdout)
    return 0


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m minidiarc.bench.bus_rtt",
                                description="The bus benchmark's children: the echo service, and the relay "
                                            "figures' requester.")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--serve", type=int, metavar="PORT", help="serve the echo on the hub at 127.0.0.1:PORT")
    g.add_argument("--ping", type=int, metavar="PORT", help="time round trips to the echo through the hub")
    p.add_argument("--n", type=int, default=1000, help="round trips to time (--ping)")
    a = p.parse_args(argv)
    return child_main(a.serve) if a.serve is not None else ping_main(a.ping, a.n)


if __name__ == "__main__":
    sys.exit(main())
