"""Utterance → modification stored and confirmed, over the bus: the paper's "immediately available".

One iteration: the first case's instruction ("When you pass me the knife replace move the knife forward
with move the knife toward me.") is understood by the language library, submitted to the running agent
(:class:`~minidiarc.agent.launcher.Agent`) and waited for until the goal manager confirms it — by then the
modifier has fetched, applied, compared and committed, and the action database has journalled (fsync)
the new version. Iterations alternate the instruction and its reverse, so each one changes the script.

Both agent assemblies are measured: every component in this process on one session, and one process
per component (clients of a router in this process). The baseline is the Bus round trip on the matching
topology times the number of requests one modification takes (counted from the components' services in
the one-process run), measured in the same family, right before.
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
         "confirmed, every component in one process", "Bus round trip (one process) × the bus hops of one "
         "modification", (at_most(3.0), ratio_at_most(3.0))),
    Spec("path.processes.ms", "ms", "the same with one process per component (zenoh clients of a router "
         "here)", "Bus round trip (two processes) × the same hops", (at_most(10.0), ratio_at_most(3.0))),
)


def _hops(agent) -> dict[str, int]:
    return {n: c._service.handled for n, c in agent.components.items() if c._service is not None}


def _path_times(agent, n: int, count_hops: bool = False) -> tuple[list[float], int | None]:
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
    return out, hops


def measure(ctx: Context) -> dict:
    try:
        from minidiarc.agent.launcher import Agent
        from minidiarc.components.nl import Understander  # noqa: F401 (the path needs it)
    except ImportError as e:
        reason = f"not available yet: the launcher or the language library does not import ({e})"
        return {s.name: reason for s in SPECS}
    from . import bus_rtt
    n = ctx.reps(200, 30)
    rtt_n = ctx.reps(1000, 200)
    out: dict = {}
    local_rtt = Summary.of(bus_rtt.local_rtts(rtt_n)[1])
    db = copy_store(shipped_db_path(), ctx.workdir / "db-local")
    agent = Agent.start("pr2", db=db)
    try:
        times, hops = _path_times(agent, n, count_hops=True)
    finally:
        agent.stop()
    out["path.local.ms"] = Measurement.of(Summary.of(times), local_rtt.median * hops, scale=1e3,
                                          note=f"{hops} bus requests per modification"
                                               + (" (submit, modify, catalog, commit)" if hops == 4 else "")
                                               + f"; round trip {local_rtt.median * 1e6:.0f} µs")
    remote_rtt = Summary.of(bus_rtt.remote_rtts(rtt_n)[1])
    db = copy_store(shipped_db_path(), ctx.workdir / "db-processes")
    ctx.progress("  starting one process per component ...")
    agent = Agent.start("pr2", db=db, processes=True)
    try:
        times, _ = _path_times(agent, n)
    finally:
        agent.stop()
    out["path.processes.ms"] = Measurement.of(Summary.of(times), remote_rtt.median * hops, scale=1e3,
                                              note=f"{hops} requests × {remote_rtt.median * 1e6:.0f} µs (router ↔ "
                                                   f"client); component-to-component requests take one more "
                                                   f"leg (client → router → client)")
    return out


FAMILY = Family("dialogue", "Utterance to stored modification", SPECS, measure)
