"""A team under load: 8 robots, 16 speakers, a fixed aggregate rate of utterances about skills.

The team runs as a user runs it (``minidiarc up --team FILE``: one process, one shared store), and each
speaker is a process of its own (:mod:`minidiarc.bench.team_speaker`) sending ``say`` to the team's
front over zenoh at its share of the rate: changes (a step inserted, then removed again, in the
speaker's own script), descriptions and questions, each addressed by name to the robots in turn. The
figures: p50 and p99 of a change from the moment it was due to the reply that confirms it stored (the
journal written), the sustained rate, and the memory per robot. The baseline is the same run with one
robot: the same 16 speakers, the same aggregate rate, all to it.
"""

from __future__ import annotations

import json
import os
import subprocess
import time
from pathlib import Path

from minidiarc.agent.bus import free_port

from .figures import Measurement, Spec, at_least, at_most, ratio_at_most
from .runner import PYTHON, Context, Family, child_env
from .stats import Summary, percentile

ROBOTS = 8
SPEAKERS = 16
RATE = 100.0
SMOKE_ROBOTS = 2
SMOKE_SPEAKERS = 4
"""A smoke run's team (``--smoke``): enough robots and speakers that every figure has its parts."""

SPECS = (
    Spec("team.change.p50.ms", "ms", f"a change said to a team of {ROBOTS} robots by one of {SPEAKERS} speakers "
         f"(processes) at {RATE:g} utterances/s in all: due → stored and confirmed, median",
         "the same with one robot (same speakers, same rate)", (at_most(10.0), ratio_at_most(2.0))),
    Spec("team.change.p99.ms", "ms", "the same, 99th percentile", "the same with one robot",
         (at_most(50.0),)),
    Spec("team.rate.per_s", "utterances/s", "utterances answered per second, sustained over the run",
         "the rate offered", (at_least(0.95 * RATE),), higher_is_better=True),
    Spec("team.memory.mb", "MB", f"resident memory of the team's process per robot ({ROBOTS} robots)",
         "the resident memory of the one-robot team's process"),
)


def _drills(db: Path, n: int) -> None:
    from minidiarc.agent import codec
    from minidiarc.agent.store import ScriptStore
    with ScriptStore.open(db) as store:
        for k in range(n):
            store.add(codec.from_dict({"name": f"drill_{k}", "params": [{"act": "agent"}],
                                       "steps": ["raise(?act,arms)", "crouch(?act)", "standUp(?act)"]}),
                      {"source": "bench"})


def _rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    raise RuntimeError(f"no VmRSS for process {pid}")


def stop_processes(procs) -> None:
    """SIGTERM each, then wait (SIGKILL after 15 s)."""
    for p in procs:
        if p.poll() is None:
            p.terminate()
    for p in procs:
        try:
            p.wait(15)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()


def run_load(ctx: Context, robots: list[str], speakers_n: int, duration: float, tag: str) -> dict:
    """Start the team, drive it, stop it; latencies by kind, the rate, the team process's memory."""
    from minidiarc.agent.store import copy_store, shipped_db_path
    work = ctx.workdir / tag
    db = copy_store(shipped_db_path(), work / "db")
    _drills(db, speakers_n)
    team_file = work / "team.yaml"
    team_file.write_text(json.dumps({"robots": {r: "nao" for r in robots}, "db": str(db),
                                     "roles": {f"s{k}": "supervisor" for k in range(speakers_n)}}))
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    env = child_env()
    up = subprocess.Popen([PYTHON, "-m", "minidiarc.app.cli", "up", "--team", str(team_file), "--listen",
                           endpoint], stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                          text=True, env=env)
    speakers: list[subprocess.Popen] = []
    try:
        line = ""
        while "is up" not in line:          # pybullet prints its own lines first
            line = up.stdout.readline()
            if not line:
                raise RuntimeError(f"the team did not come up (exit {up.poll()})")
        per = RATE / speakers_n
        for k in range(speakers_n):
            speakers.append(subprocess.Popen(
                [PYTHON, "-m", "minidiarc.bench.team_speaker", "--connect", endpoint, "--speaker", f"s{k}",
                 "--index", str(k), "--robots", ",".join(robots), "--rate", str(per),
                 "--offset", str(k / RATE), "--duration", str(duration)],
                stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=env))
        for s in speakers:
            if s.stdout.readline().strip() != "ready":
                raise RuntimeError("a speaker did not connect to the team")
        ctx.progress(f"  {tag}: {len(robots)} robot(s), {speakers_n} speakers, {RATE:g} utterances/s for {duration:g} s")
        load = os.getloadavg()[0]
        t0 = time.perf_counter()
        for s in speakers:
            s.stdin.write("go\n")
            s.stdin.flush()
        results = [json.loads(s.stdout.readline()) for s in speakers]
        wall = time.perf_counter() - t0
        for s in speakers:                  # all are done: now they may leave
            s.stdin.write("done\n")
            s.stdin.flush()
        rss = _rss_mb(up.pid)
        load = max(load, os.getloadavg()[0])
    finally:
        stop_processes(speakers + [up])
    lat = {kind: [x for r in results for x in r["latency"][kind]] for kind in ("change", "describe", "ask")}
    answered = sum(len(v) for v in lat.values())
    failed = [f for r in results for f in r["failed"]]
    span = max(r.get("last", wall) for r in results)
    due = {kind: [x for r in results for x in r["due"][kind]] for kind in ("change", "describe", "ask")}
    return {"lat": lat, "due": due, "rate": answered / span, "answered": answered, "failed": failed,
            "sent": sum(r["sent"] for r in results), "rss": rss, "load": load}


def measure(ctx: Context) -> dict:
    duration = ctx.reps(12.0, 5.0)
    robots, speakers = (SMOKE_ROBOTS, SMOKE_SPEAKERS) if ctx.smoke else (ROBOTS, SPEAKERS)
    team = run_load(ctx, [f"r{i}" for i in range(robots)], speakers, duration, "team")
    lone = run_load(ctx, ["r0"], speakers, duration, "lone")
    ms = 1e3
    if not team["lat"]["change"] or not lone["lat"]["change"]:
        why = f"no change was confirmed (failures: {(team['failed'] + lone['failed'])[:2]})"
        return {s.name: why for s in SPECS}
    tc, lc = team["lat"]["change"], lone["lat"]["change"]
    others = {k: Summary.of(team["lat"][k]).median * ms for k in ("describe", "ask") if team["lat"][k]}
    note = (f"{team['answered']} of {team['sent']} utterances answered, {len(team['failed'])} failed"
            + (f" (first: {team['failed'][0]!r})" if team["failed"] else "")
            + f"; medians of the others: " + ", ".join(f"{k} {v:.1f} ms" for k, v in others.items())
            + f"; one robot: {lone['answered']} answered, {len(lone['failed'])} failed"
            + f"; the machine's load average (1 min, {os.cpu_count()} CPUs) up to {team['load']:.1f} in the team's "
              f"run, {lone['load']:.1f} in the lone robot's")
    p99 = Summary(len(tc), percentile(tc, 99), percentile(tc, 99), min(tc), max(tc))
    lone_p99 = percentile(lc, 99)
    return {
        "team.change.p50.ms": Measurement.of(Summary.of(tc), Summary.of(lc), scale=ms, note=note),
        "team.change.p99.ms": Measurement(p99.median * ms, None, len(tc), lone_p99 * ms,
                                          note=f"max {max(tc) * ms:.1f} ms; one robot's max {max(lc) * ms:.1f} ms"),
        "team.rate.per_s": Measurement(team["rate"], None, team["answered"], RATE,
                                       note=f"one robot sustained {lone['rate']:.1f} /s"),
        "team.memory.mb": Measurement(team["rss"] / robots, None, 1, lone["rss"],
                                      note=f"the {robots}-robot team's process: {team['rss']:.0f} MB in all "
                                           f"(one scene, one store); one robot's: {lone['rss']:.0f} MB; "
                                           f"each robot more costs {(team['rss'] - lone['rss']) / (robots - 1):.1f} MB"),
    }


FAMILY = Family("team", "A team of robots under load", SPECS, measure)
