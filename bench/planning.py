"""Planning a state goal with unified-planning (pyperplan): the shipped robots and generated stores.

Timed after the import (it is paid once per process, and measured on its own in a fresh interpreter): the
kernel's :func:`minidiarc.agent.planning.plan` from the action database to a plan — the model built from the
current scripts, the relevant actions chosen, the engine asked. The shipped robots plan "make Brad hold the
knife" (pr2, pickUp declaring its effect as after the paper's fourth case: two actions) and "crouch" (nao);
the generated stores are the paper's evaluation scripts at 100 and 1,000, planning ``holding(self,ball)``.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time

from minidiarc.agent import codec
from minidiarc.agent.evaluation import generator
from minidiarc.agent.errors import PlanningError
from minidiarc.agent.planning import plan, relevant
from minidiarc.agent.planning.model import up
from minidiarc.agent.store import ScriptStore, shipped_db_path
from minidiarc.agent.terms import parse_formula as F
from minidiarc.sim.config import load_robot

from .figures import Measurement, Spec, at_most
from .runner import Context, Family
from .stats import Summary, time_calls

SPECS = (
    Spec("planning.import.s", "s", "importing unified_planning.shortcuts in a fresh interpreter (paid once, "
         "at the first plan, never before the REPL's prompt)"),
    Spec("planning.pr2.ms", "ms", "planning 'make Brad hold the knife' for the pr2 (pick up, then hand over)",
         targets=(at_most(50.0),)),
    Spec("planning.nao.ms", "ms", "planning 'crouch' (crouching(self)) for the nao", targets=(at_most(50.0),)),
    Spec("planning.store100.ms", "ms", "planning holding(self,ball) over a generated store of 100 scripts"),
    Spec("planning.store1000.ms", "ms", "the same over 1,000 generated scripts", "the same at 100",
         (at_most(1000.0),)),
)

LIMIT = 60.0
"""Seconds a generated store's plan may take here: the figure is the planning time, not the robot's limit."""

PICK_UP = ("name: pickUp\nparams: [{act1: agent}, {obj: object}]\npost: ['holding(?act1,?obj)']\n"
           "steps: ['findObj(?act1,?obj)', 'graspObj(?act1,?obj)', 'moveObj(?act1,?obj,up)']\n")


def _shipped(robot: str):
    prims = load_robot(robot).primitives
    with ScriptStore.open(shipped_db_path(), writable=False) as s:
        scripts = [s.lookup(n) for n in s.names()]
        return s.types, [x for x in scripts if not x.primitive or x.name in prims]


def _timed(types, scripts, facts, goal, reps: int, timeout: float = 2.0) -> tuple[Summary, object]:
    found = plan(types, scripts, facts, goal, timeout=timeout)
    return Summary.of(time_calls(lambda: plan(types, scripts, facts, goal, timeout=timeout), reps,
                                 warmup=0)).scaled(1e3), found


def measure(ctx: Context) -> dict:
    out: dict = {}
    code = "import time; t = time.perf_counter(); import unified_planning.shortcuts; print(time.perf_counter() - t)"
    samples = [float(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout)
               for _ in range(ctx.reps(3, 1))]
    out["planning.import.s"] = Measurement.of(Summary.of(samples))
    up()
    reps = ctx.reps(30, 10)

    types, scripts = _shipped("pr2")
    scripts = [codec.loads(PICK_UP) if s.name == "pickUp" else s for s in scripts]
    t, found = _timed(types, scripts, [F("on(knife,table)")], [F("holding(brad,knife)")], reps)
    out["planning.pr2.ms"] = Measurement.of(t, note=f"plan: {', '.join(map(str, found.steps))}")
    types, scripts = _shipped("nao")
    t, found = _timed(types, scripts, [F("standing(self)")], [F("crouching(self)")], reps)
    out["planning.nao.ms"] = Measurement.of(t, note=f"plan: {', '.join(map(str, found.steps))}")

    with ScriptStore.open(shipped_db_path(), writable=False) as s:
        types = s.types
    for n, name in ((100, "planning.store100.ms"), (1000, "planning.store1000.ms")):
        # a child process: a planner given up on keeps its thread busy, and must not slow what comes next
        code = f"from minidiarc.bench.planning import store_child; store_child({n}, {ctx.seed}, {ctx.reps(10, 3)})"
        proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
        if proc.returncode != 0:
            out[name] = f"failed: {proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else proc.returncode}"
            continue
        got = json.loads(proc.stdout.strip().splitlines()[-1])
        base = out.get("planning.store100.ms") if n == 1000 else None
        out[name] = Measurement(got["median"], got["p90"], got["n"],
                                base.value if isinstance(base, Measurement) else None, got["note"])
    return out


def store_child(n: int, seed: int, reps: int) -> None:
    """In a child process: plan over a generated store of ``n`` scripts; one JSON line on stdout."""
    up()
    with ScriptStore.open(shipped_db_path(), writable=False) as s:
        types = s.types
    dicts = generator.initial_actions() + [c.script for c in generator.iter_cases(n - 5, 0, seed)]
    scripts = [codec.from_dict(d) for d in dicts]
    goal, facts = [F("holding(self,ball)")], [F("on(mug,table)")]
    chosen = len(relevant(scripts, goal))
    try:
        t, found = _timed(types, scripts, facts, goal, reps, timeout=LIMIT)
        got = {"median": t.median, "p90": t.p90, "n": t.n, "note": f"{_said(found)}; {chosen} of {n} scripts relevant"}
    except PlanningError as e:   # the time until the robot answers is then the planner's limit
        t0 = time.perf_counter()
        try:
            plan(types, scripts, facts, goal, timeout=LIMIT)
        except PlanningError:
            pass
        got = {"median": (time.perf_counter() - t0) * 1e3, "p90": None, "n": 1,
               "note": f"no answer: {e} ({chosen} of {n} scripts relevant: too many ground actions)"}
    print(json.dumps(got), flush=True)
    os._exit(0)   # not waiting for a planner thread that was given up on


def _said(found) -> str:
    return f"{len(found.steps)}-action plan" if found.found else "no plan (unsolvable)"


FAMILY = Family("planning", "Planning state goals", SPECS, measure)
