"""Operating-condition reaction: from a violation in the world to the step being stopped.

The sequencer performs each primitive with a ``perform`` request to the body that carries the script's
operating conditions as ``watch``; the body checks them every few physics steps inside the primitive and
stops it at the first one that fails. Here the knife is grasped, a drop is injected a random 40-47
physics steps into ``moveObj(self,knife,up)`` and that step is performed with ``watch:
[holding(self,knife)]`` the way the sequencer sends it, on the one-process agent. Two figures: the body
stopping the step (its ``detected_at`` − ``injected_at``, one clock shared by every process) and the
stop known to the requester (the reply received − ``injected_at``). The baseline of the first is the
body's check period (``check_every`` physics steps of wall time, from the same replies); of the second,
the first (so the ratio is what the reply's trip adds). A whole goal through the sequencer is not timed.
"""

from __future__ import annotations

import random
import time

from minidiarc.agent.store import copy_store, shipped_db_path

from .figures import Measurement, Spec, at_most
from .runner import Context, Family
from .stats import Summary

SPECS = (
    Spec("reaction.body.ms", "ms", "violation injected in the world → the body stops the primitive "
         "(watched operating condition)", "the body's check period (check_every physics steps of wall time)",
         (at_most(10.0),)),
    Spec("reaction.caller.ms", "ms", "violation → the stop's reply received by the requester (the "
         "sequencer's seat), one process", "the body stopping it", (at_most(10.0),)),
)


def measure(ctx: Context) -> dict:
    try:
        from minidiarc.app.launcher import Robot
    except ImportError as e:
        return {s.name: f"not available yet: the launcher does not import ({e})" for s in SPECS}
    rng = random.Random(ctx.seed)
    db = copy_store(shipped_db_path(), ctx.workdir / "db")
    agent = Robot.start("pr2", db=db)
    body_t, caller_t, period = [], [], []
    try:
        every = agent.call("body", "configure", {}).body.get("check_every", 4)
        for i in range(ctx.reps(40, 10)):
            agent.call("body", "reset", {}, timeout=30.0)
            for step in ("findObj(self,knife)", "graspObj(self,knife)"):
                if not agent.call("body", "perform", {"step": step}, timeout=60.0).body.get("ok"):
                    raise RuntimeError(f"{step} failed: the reaction cannot be set up")
            agent.call("body", "inject", {"action": "drop", "object": "knife", "after_steps": rng.randint(40, 47)})
            r = agent.call("body", "perform", {"step": "moveObj(self,knife,up)", "watch": ["holding(self,knife)"]},
                           timeout=60.0).body
            received = time.monotonic()
            if r.get("violated") is None or r.get("injected_at") is None:
                raise RuntimeError(f"the injected drop was not detected: {r}")
            body_t.append(r["detected_at"] - r["injected_at"])
            caller_t.append(received - r["injected_at"])
            period.append(r["wall"] / max(r["sim_steps"], 1) * every)
    finally:
        agent.stop()
    body = Summary.of(body_t)
    return {"reaction.body.ms": Measurement.of(body, Summary.of(period), scale=1e3,
                                               note=f"checks every {every} physics steps"),
            "reaction.caller.ms": Measurement.of(Summary.of(caller_t), body, scale=1e3)}


FAMILY = Family("reaction", "Operating-condition reaction", SPECS, measure)
