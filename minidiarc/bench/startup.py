"""Start-up: from the command to the robot being ready to talk, with the pr2 scene loaded.

The issue's figure is the command to the REPL's first prompt. Until the REPL can be started with a
dialogue behind it, this measures the nearest honest part of it and says so: a fresh Python process
(``python -m minidiarc.bench.startup --child``) that imports the launcher, starts the one-process agent
on the pr2 scene (every component, the physics world built and settled, the body's primitives known to
the action database) and reports ready on stderr; timed from ``Popen`` to that line. The baseline is a
bare interpreter start (``python -c pass``), the floor of any command.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import time

from minidiarc.agent.store import copy_store, shipped_db_path

from .figures import Measurement, Spec, at_most
from .runner import PYTHON, Context, Family, child_env
from .stats import Summary

READY = "minidiarc-bench-ready"

SPECS = (
    Spec("startup.s", "s", "command → ready with the pr2 scene (partial until the REPL has a dialogue: "
         "process start + imports + Agent.start, not the prompt)", "python -c pass", (at_most(1.5),)),
)


def _repl_ready() -> str | None:
    """Why the REPL figure cannot be measured yet, or None when it can."""
    try:
        from minidiarc.agent import dialogue  # noqa: F401
    except ImportError:
        return "the REPL's dialogue (minidiarc.agent.dialogue) does not exist yet"
    return "the REPL exists but this benchmark does not drive it yet"


def _once(db) -> float:
    t0 = time.perf_counter()
    p = subprocess.Popen([PYTHON, "-m", "minidiarc.bench.startup", "--child", str(db)],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=child_env())
    try:
        for line in p.stderr:
            if line.strip() == READY:
                return time.perf_counter() - t0
        raise RuntimeError(f"the start-up child exited ({p.wait()}) without saying ready")
    finally:
        p.wait(60)
        p.stderr.close()


def measure(ctx: Context) -> dict:
    reps = ctx.reps(7, 3)
    db = copy_store(shipped_db_path(), ctx.workdir / "db")
    _once(db)                                            # the first start seeds caches (.pyc, the store)
    times = [_once(db) for _ in range(reps)]
    bare = []
    for _ in range(reps):
        t0 = time.perf_counter()
        subprocess.run([PYTHON, "-c", "pass"], check=True, env=child_env())
        bare.append(time.perf_counter() - t0)
    return {"startup.s": Measurement.of(Summary.of(times), Summary.of(bare),
                                        note=f"partial figure: {_repl_ready()}")}


FAMILY = Family("startup", "Start-up", SPECS, measure)


def child(db: str) -> int:
    from minidiarc.agent.launcher import Agent
    agent = Agent.start("pr2", db=db)
    try:
        print(READY, file=sys.stderr, flush=True)
    finally:
        agent.stop()
    return 0


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m minidiarc.bench.startup")
    p.add_argument("--child", metavar="DB", required=True, help="start the agent on this store, say ready, stop")
    return child(p.parse_args(argv).child)


if __name__ == "__main__":
    sys.exit(main())
