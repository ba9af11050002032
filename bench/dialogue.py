"""Utterance → modification stored and confirmed, over the bus: the paper's "immediately available".

One iteration: the first case's instruction ("When you pass me the knife replace move the knife forward
with move the knife toward me.") is understood by the language library, submitted to the running agent
(:class:`~minidiarc.app.launcher.Robot`) and waited for until the goal manager confirms it — by then the
modifier has fetched, applied, compared and committed, and the action database has journalled (fsync)
the new version. Iterations alternate the instruction and its reverse, so each one changes the script.

Both agent assemblies are measured: every component in this process on one session, and one process
per component (clients of a router in this process). The baseline is the issue's: the *raw* zenoh
request/reply round trip on the same topology times the number of requests one modification takes
(counted from the components' services in the one-process run), measured in the same family, right
before and after (in one process: on the agent's own session, between the path's iterations). In one
process every request is an in-process round trip; with processes the first (the
launcher's ``submit`` to the goal manager) goes router → client and each later one (goal manager →
modifier, modifier → action database twice) client → router → client. The note also gives the ratio to
the :class:`~minidiarc.agent.bus.Bus` round trip × the same hops (what the work adds beyond the bus
layer) and the journal fsync of the same run, which no bus saves.
"""

from __future__ import annotations

import time

from minidiarc.agent.store import copy_store, shipped_db_path

from .figures import Measurement, Spec, at_most, ratio_at_most
from .runner import Context, Family
from .stats import Summary

FORWARD_TO_TOWARD = "When you pass me the knife replace move the knife forward with move the knife toward me."
TOWARD_TO_FORWARD = "When you pass me the knife replace move the knife toward me with move the knife forward."

SPECS = (
    Spec("path.local.ms", "ms", "utterance → understood → submitted → modification committed (fsync) → "
         "confirmed, every component in one process", "raw zenoh round trip (one process) × the bus hops "
         "of one modification", (at_most(3.0), ratio_at_most(3.0))),
    Spec("path.processes.ms", "ms", "the same with one process per component (zenoh clients of a router "
         "here)", "raw zenoh round trips on the same topology: router → client for the first hop, client → "
         "router → client for each later one", (at_most(10.0), ratio_at_most(3.0))),
)


def _hops(agent) -> dict[str, int]:
    return {n: c._service.handled for n, c in agent.components.items() if c._service is not None}


def _path_times(agent, n: int, count_hops: bool = False, between=None) -> tuple[list[float], int | None]:
    """``n`` timed modifications (after an untimed warm-up that counts the requests one takes);
    ``between()`` runs after each, untimed here (the baseline's round trips, interleaved)."""
    from minidiarc.components.nl import DialogueContext, Understander
    u, ctx = Understander(), DialogueContext()
    texts = (FORWARD_TO_TOWARD, TOWARD_TO_FORWARD)
    hops = None
    for i in range(4):                                   # warm-up; count requests per modification
        before = _hops(agent) if count_hops else None
        result = agent.submit(u.understand(texts[i % 2], "brad", ctx), speaker="brad")
        if not result.ok:
            raise RuntimeError(f"the modification failed: {result.status} {result.justification}")
        if count_hops:
            time.sleep(0.05)                             # a service counts a request after replying
            after = _hops(agent)
            hops = sum(after[k] - before[k] for k in after)
    clock = time.perf_counter
    out = []
    for i in range(n):
        t0 = clock()
        goal = u.understand(texts[i % 2], "brad", ctx)
        result = agent.submit(goal, speaker="brad")
        out.append(clock() - t0)
        if not result.ok:
            raise RuntimeError(f"the modification failed: {result.status} {result.justification}")
        if between is not None:
            between()
    return out, hops


def _fsync_seconds(directory, n: int) -> float:
    """The median fsync of a journal-sized append on the disk the store is on (the floor no bus saves)."""
    import os
    path = directory / "fsync-probe"
    times = []
    with open(path, "ab") as f:
        for _ in range(n):
            f.write(b"x" * 1500 + b"\n")
            f.flush()
            t0 = time.perf_counter()
            os.fsync(f.fileno())
            times.append(time.perf_counter() - t0)
    path.unlink()
    return Summary.of(times).median


def measure(ctx: Context) -> dict:
    try:
        from minidiarc.app.launcher import Robot
        from minidiarc.components.nl import Understander  # noqa: F401 (the path needs it)
    except ImportError as e:
        reason = f"not available yet: the launcher or the language library does not import ({e})"
        return {s.name: reason for s in SPECS}
    from . import bus_rtt
    n = ctx.reps(200, 30)
    rtt_n = ctx.reps(1000, 200)
    ms = 1e3
    out: dict = {}
    db = copy_store(shipped_db_path(), ctx.workdir / "db-local")
    fsync = _fsync_seconds(ctx.workdir, ctx.reps(100, 20))
    agent = Robot.start("pr2", db=db)
    try:
        # the baseline on the agent's own session, between the path's iterations: same topology, same moment
        service, queryable = bus_rtt.serve_echo(agent.bus)
        try:
            bus_rtt.interleaved_rtts(agent.bus, 50)                  # warm-up of the echo
            per = max(rtt_n // n, 1)
            samples: tuple[list, list] = ([], [])

            def between():
                r, a = bus_rtt.interleaved_rtts(agent.bus, per)
                samples[0].extend(r)
                samples[1].extend(a)
            times, hops = _path_times(agent, n, count_hops=True, between=between)
        finally:
            queryable.undeclare()
            service.close()
    finally:
        agent.stop()
    raw, api = samples
    local_raw, local_bus = Summary.of(raw).median, Summary.of(api).median
    local = Summary.of(times)
    named = " (submit, modify, catalog, commit)" if hops == 4 else ""
    out["path.local.ms"] = Measurement.of(
        local, local_raw * hops, scale=ms,
        note=f"{hops} bus requests per modification{named} × raw round trip {local_raw * 1e6:.0f} µs; "
             f"against the Bus round trip ({local_bus * 1e6:.0f} µs) × {hops}: ratio "
             f"{local.median / (local_bus * hops):.2f}; the journal fsync alone takes {fsync * ms:.2f} ms "
             f"= {fsync / local_raw:.1f} raw round trips")
    half = rtt_n // 2        # the two-process baselines right before and right after the path, pooled
    remote = bus_rtt.remote_rtts(half)
    relay = bus_rtt.relay_rtts(half)
    db = copy_store(shipped_db_path(), ctx.workdir / "db-processes")
    ctx.progress("  starting one process per component ...")
    agent = Robot.start("pr2", db=db, processes=True)
    try:
        times, _ = _path_times(agent, n)
    finally:
        agent.stop()
    remote = [a + b for a, b in zip(remote, bus_rtt.remote_rtts(half))]
    relay = [a + b for a, b in zip(relay, bus_rtt.relay_rtts(half))]
    remote_raw, remote_bus = (Summary.of(x).median for x in remote)
    relay_raw, relay_bus = (Summary.of(x).median for x in relay)
    procs = Summary.of(times)
    base = remote_raw + relay_raw * (hops - 1)
    out["path.processes.ms"] = Measurement.of(
        procs, base, scale=ms,
        note=f"raw round trips: 1 × {remote_raw * 1e6:.0f} µs (router → client) + {hops - 1} × "
             f"{relay_raw * 1e6:.0f} µs (client → router → client); against the Bus round trips "
             f"({remote_bus * 1e6:.0f} / {relay_bus * 1e6:.0f} µs): ratio "
             f"{procs.median / (remote_bus + relay_bus * (hops - 1)):.2f}")
    return out


FAMILY = Family("dialogue", "Utterance to stored modification", SPECS, measure)
