"""Start-up: from the command to the REPL's first prompt, with the pr2 scene loaded.

``minidiarc repl --db DIR`` is started on a pseudo-terminal (as a person starts it) and timed from
``Popen`` until its prompt ``brad> `` appears: process start, imports, every component started, the
physics world built and the body's primitives known to the action database. Ctrl-D then ends it. The
baseline is a bare interpreter start (``python -c pass``), the floor of any command.
"""

from __future__ import annotations

import os
import select
import subprocess
import time

from minidiarc.agent.store import copy_store, shipped_db_path

from .figures import Measurement, Spec, at_most
from .runner import PYTHON, Context, Family, child_env
from .stats import Summary

PROMPT = b"brad> "

SPECS = (
    Spec("startup.s", "s", "command → the REPL's first prompt with the pr2 scene", "python -c pass",
         (at_most(1.5),)),
)


def _once(db) -> float:
    master, slave = os.openpty()
    t0 = time.perf_counter()
    p = subprocess.Popen([PYTHON, "-m", "minidiarc.app.cli", "repl", "--db", str(db)], stdin=slave,
                         stdout=slave, stderr=slave, env=child_env(), close_fds=True)
    os.close(slave)
    seen = b""
    try:
        deadline = t0 + 60
        while PROMPT not in seen:
            if time.perf_counter() > deadline or p.poll() is not None:
                raise RuntimeError(f"the REPL showed no prompt (exit {p.poll()}): {seen[-300:]!r}")
            r, _, _ = select.select([master], [], [], 0.5)
            if r:
                seen += os.read(master, 65536)
        elapsed = time.perf_counter() - t0
        os.write(master, b"\x04")                       # Ctrl-D: quit cleanly
        p.wait(60)
        return elapsed
    finally:
        if p.poll() is None:
            p.kill()
            p.wait(10)
        os.close(master)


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
    return {"startup.s": Measurement.of(Summary.of(times), Summary.of(bare))}


FAMILY = Family("startup", "Start-up", SPECS, measure)
