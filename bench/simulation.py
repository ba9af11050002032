"""Simulation speed: the paper's four cases' primitive steps, headless, and the real-time factor.

The step sequences are those the transcripts make the body perform (before and after each change):
pass forward then pass toward Brad (PR2); squat, then squat with lowered arms (Nao); show the knife
with the knife undetectable, as in the third case (PR2); pick up and hand over (PR2). Each case runs in
a freshly built :class:`~minidiarc.sim.world.World`. The real-time factor is simulated seconds over the wall
seconds of ``perform`` alone; its baseline is the same world stepping bare physics (no primitive logic,
no IK), the ceiling the primitives' factor can approach. The total time includes building the worlds,
whose time alone is that figure's baseline.
"""

from __future__ import annotations

import time

from minidiarc.agent.terms import parse_formula

from .figures import Measurement, Spec, at_least
from .runner import Context, Family
from .stats import Summary, percentile

PICK = ["findObj(self,knife)", "graspObj(self,knife)", "moveObj(self,knife,up)"]
CASES = (
    ("pass", "pr2", {}, PICK + ["moveObj(self,knife,forward)", "releaseObj(self,knife)"]
     + PICK + ["moveObj(self,knife,toward(brad))", "releaseObj(self,knife)"]),
    ("squat", "nao", {}, ["raise(self,arms)", "crouch(self)", "standUp(self)",
                          "raise(self,arms)", "crouch(self)", "standUp(self)", "lower(self,arms)"]),
    ("show", "pr2", {"undetectable": ["knife"]}, PICK + ["moveObj(self,knife,toward(brad))"]),
    ("handOver", "pr2", {}, PICK + ["locate(self,brad)", "moveObj(self,knife,toward(brad))",
                                    "graspObj(brad,knife)", "releaseObj(self,knife)"]),
)

SPECS = (
    Spec("sim.rtf", "×", "real-time factor of the four cases' primitive steps, headless (simulated s / "
         "wall s of perform)", "bare physics stepping in the same worlds", (at_least(20.0),),
         higher_is_better=True),
    Spec("sim.total.s", "s", "the four cases' primitive steps end to end, building each world included",
         "building the four worlds alone"),
    Spec("sim.world.s", "s", "World(\"pr2\") construction (the kitchen scene, the arm, settling)",
         "World(\"nao\") construction"),
)


def run_cases() -> dict:
    """One pass over the four cases: wall and simulated seconds, and the outcomes."""
    from minidiarc.sim.world import World
    res = {"build": 0.0, "perform": 0.0, "sim": 0.0, "raw_wall": 0.0, "raw_sim": 0.0, "failed": [],
           "steps": 0, "pr2": [], "nao": []}
    steps = {name: [parse_formula(s) for s in seq] for name, _, _, seq in CASES}
    for name, robot, scene, _ in CASES:
        t0 = time.perf_counter()
        world = World(robot, scene=scene)
        built = time.perf_counter() - t0
        res["build"] += built
        res[robot].append(built)
        try:
            sim0 = world.sim_time
            t0 = time.perf_counter()
            for step in steps[name]:
                outcome = world.perform(step)
                if not outcome.ok:
                    res["failed"].append(f"{name}: {step}")
            res["perform"] += time.perf_counter() - t0
            res["sim"] += world.sim_time - sim0
            res["steps"] += len(steps[name])
            sim0 = world.sim_time
            t0 = time.perf_counter()
            world.physics.step(480)                       # 2 simulated seconds of bare physics
            res["raw_wall"] += time.perf_counter() - t0
            res["raw_sim"] += world.sim_time - sim0
        finally:
            world.close()
    return res


def measure(ctx: Context) -> dict:
    runs = [run_cases() for _ in range(ctx.reps(3, 1))]
    rtf = Summary.of([r["sim"] / r["perform"] for r in runs])
    raw = Summary.of([r["raw_sim"] / r["raw_wall"] for r in runs])
    total = Summary.of([r["build"] + r["perform"] for r in runs])
    build = Summary.of([r["build"] for r in runs])
    pr2 = Summary.of([x for r in runs for x in r["pr2"]])
    nao = Summary.of([x for r in runs for x in r["nao"]])
    r0 = runs[0]
    failed = sorted(set(f for r in runs for f in r["failed"]))
    out = {   # the "p90" of a factor is its slow end: the 10th percentile
        "sim.rtf": Measurement(rtf.median, percentile([r["sim"] / r["perform"] for r in runs], 10), rtf.n, raw.median,
                               f"{r0['steps']} primitive steps, {r0['sim']:.1f} simulated s in "
                               f"{r0['perform']:.2f} wall s; failed as the case expects: {', '.join(failed) or 'none'}"),
        "sim.total.s": Measurement.of(total, build),
        "sim.world.s": Measurement.of(pr2, nao),
    }
    return out


FAMILY = Family("sim", "Simulation", SPECS, measure)
