"""One speaker of the team load benchmark, in a process of its own (``python -m minidiarc.bench.team_speaker``).

It connects to a running team's router, says one untimed round of its utterances (the first of each
kind loads what it needs once), prints ``ready``, waits for ``go`` on stdin, then says its
utterances to the team's front at a fixed rate: a change (insert), a description, a change back (remove),
a question, each addressed by name to the next robot in turn. Its own script ``drill_K`` is the one it
changes, so every change it asks for changes something. Latency runs from the *scheduled* moment of
each utterance to its reply (a late start, behind a slow reply, counts). One JSON line at the end; then
it stays connected until a line on stdin says every speaker is done.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from minidiarc.app.team import FRONT, TEAM_AGENT
from minidiarc.agent.bus import Bus, client_config
from minidiarc.agent.component import rpc_key
from minidiarc.agent.errors import MinidiarcError


def utterances(k: int, robots: list[str]):
    """The speaker's cycle: (kind, text) forever."""
    lines = (("change", f"When you do drill {k} make sure you lower your arms at the end."),
             ("describe", f"Describe how to do drill {k}."),
             ("change", f"When you do drill {k} do not lower your arms."),
             ("ask", "What can you do?"))
    i = 0
    while True:
        kind, text = lines[i % len(lines)]
        yield kind, f"{robots[(k + i) % len(robots)]}, {text}"
        i += 1


def main(argv=None) -> int:
    p = argparse.ArgumentParser()
    p.add_argument("--connect", required=True)
    p.add_argument("--speaker", required=True)
    p.add_argument("--index", type=int, required=True)
    p.add_argument("--robots", required=True, help="comma-separated robot names")
    p.add_argument("--rate", type=float, required=True, help="utterances per second of this speaker")
    p.add_argument("--offset", type=float, default=0.0, help="seconds after go of the first utterance")
    p.add_argument("--duration", type=float, required=True)
    args = p.parse_args(argv)
    robots = args.robots.split(",")
    out = {"speaker": args.speaker, "latency": {"change": [], "describe": [], "ask": []}, "failed": [], "sent": 0,
           "due": {"change": [], "describe": [], "ask": []}}
    with Bus(TEAM_AGENT, client_config(args.connect, wait=30.0)) as bus:
        bus.wait_alive(FRONT, timeout=30.0)
        warm = utterances(args.index, robots)
        for _ in range(4):          # one untimed round: the first of each kind loads what it needs once
            bus.request(rpc_key(FRONT), "say", {"text": next(warm)[1], "speaker": args.speaker}, timeout=60.0)
        print("ready", flush=True)
        if sys.stdin.readline().strip() != "go":
            return 1
        go = time.perf_counter()
        period = 1.0 / args.rate
        for i, (kind, text) in enumerate(utterances(args.index, robots)):
            due = go + args.offset + i * period
            if due - go > args.duration:
                break
            wait = due - time.perf_counter()
            if wait > 0:
                time.sleep(wait)
            out["sent"] += 1
            try:
                reply = bus.request(rpc_key(FRONT), "say", {"text": text, "speaker": args.speaker},
                                    timeout=30.0).body
                ok = bool(reply.get("ok"))
            except MinidiarcError as e:
                reply, ok = {"text": str(e)}, False
            done = time.perf_counter()
            if ok:
                out["latency"][kind].append(done - due)
                out["due"][kind].append(due - go)
            else:
                out["failed"].append(reply.get("text", "")[:200])
            out["last"] = done - go
        print(json.dumps(out), flush=True)
        sys.stdin.readline()        # connected, and idle, until every speaker is done: a speaker that
        #                             leaves early (its session closed, its interpreter torn down) takes
        #                             CPU from the others' last utterances, which is no load of the team's
    return 0


if __name__ == "__main__":
    sys.exit(main())
