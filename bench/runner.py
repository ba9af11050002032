"""Runs the benchmark families in an explicit order and collects their figures.

A :class:`Family` names its figures ahead of time (its :class:`~minidiarc.bench.figures.Spec` tuple) and
measures them in ``measure(ctx)``, which returns, by figure name, a
:class:`~minidiarc.bench.figures.Measurement` or a string saying why that figure is not available. A
family that raises loses its own figures only (each is reported with the error) and makes the run's
exit status non-zero; the other families still run.
"""

from __future__ import annotations

import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Mapping

from minidiarc.app.stdio import stdout_to_stderr

from .figures import Figure, Measurement, Spec, figure

Progress = Callable[[str], None]


@dataclass
class Context:
    """What a family's ``measure`` gets: the mode, a scratch directory and a progress line printer."""
    quick: bool
    workdir: Path
    progress: Progress = lambda line: None
    seed: int = 0
    smoke: bool = False
    """A tenth of --quick's sizes and repetitions: that every family runs and reports (the tests), no figure
    worth quoting."""

    def reps(self, full: int, quick: int) -> int:
        if self.smoke:
            return max(1, quick // 10)
        return quick if self.quick else full


Result = Mapping[str, "Measurement | str"]


@dataclass(frozen=True)
class Family:
    name: str
    title: str
    specs: tuple[Spec, ...]
    measure: Callable[[Context], Result]


@dataclass
class Run:
    quick: bool
    smoke: bool = False
    figures: list[Figure] = field(default_factory=list)
    errors: dict[str, str] = field(default_factory=dict)
    seconds: float = 0.0
    machine: dict = field(default_factory=dict)

    def to_json(self) -> dict:
        return {"quick": self.quick, "smoke": self.smoke, "seconds": round(self.seconds, 3), "machine": self.machine,
                "errors": self.errors, "figures": [f.to_json() for f in self.figures]}


def families() -> tuple[Family, ...]:
    """Every family, in the order they run (cheap and self-contained first)."""
    from . import (bus_rtt, corpus, dialogue, grasping, ops, planning, reaction, simulation, startup, store_scale,
                   team, understanding)
    return (ops.FAMILY, understanding.FAMILY, corpus.FAMILY, store_scale.FAMILY, planning.FAMILY, bus_rtt.FAMILY,
            dialogue.FAMILY, startup.FAMILY, simulation.FAMILY, grasping.FAMILY, reaction.FAMILY, team.FAMILY)


def all_specs() -> list[Spec]:
    return [s for fam in families() for s in fam.specs]


def run(quick: bool, only: list[str] | None = None, progress: Progress = lambda line: None,
        seed: int = 0, smoke: bool = False) -> Run:
    fams = families()
    if only:
        known = {f.name for f in fams}
        unknown = sorted(set(only) - known)
        if unknown:
            raise ValueError(f"unknown benchmark famil{'ies' if len(unknown) > 1 else 'y'} "
                             f"{', '.join(unknown)}; known: {', '.join(f.name for f in fams)}")
        fams = tuple(f for f in fams if f.name in only)
    result = Run(quick=quick or smoke, smoke=smoke, machine=machine())
    t0 = time.perf_counter()
    workdir = Path(tempfile.mkdtemp(prefix="minidiarc-bench-"))
    try:
        with stdout_to_stderr():
            _run_families(fams, result, workdir, progress, quick or smoke, seed, smoke)
    finally:
        shutil.rmtree(workdir, ignore_errors=True)
    result.seconds = time.perf_counter() - t0
    return result


def _run_families(fams, result: Run, workdir: Path, progress: Progress, quick: bool, seed: int,
                  smoke: bool = False) -> None:
    for fam in fams:
        ctx = Context(quick=quick, workdir=workdir / fam.name, progress=progress, seed=seed, smoke=smoke)
        ctx.workdir.mkdir()
        progress(f"{fam.title} ...")
        t = time.perf_counter()
        try:
            measured = dict(fam.measure(ctx))
        except Exception as e:  # one family's failure must not cost the others their figures
            result.errors[fam.name] = "".join(traceback.format_exception_only(type(e), e)).strip()
            progress(traceback.format_exc())
            measured = {s.name: f"failed: {result.errors[fam.name]}" for s in fam.specs}
        unknown = sorted(set(measured) - {s.name for s in fam.specs})
        if unknown:
            raise ValueError(f"family {fam.name} measured undeclared figures: {', '.join(unknown)}")
        for spec in fam.specs:
            m = measured.get(spec.name)
            if isinstance(m, Measurement):
                result.figures.append(figure(spec, m, fam.name))
            else:
                result.figures.append(figure(spec, None, fam.name, m or "not measured"))
        progress(f"{fam.title}: {time.perf_counter() - t:.1f} s")


def machine() -> dict:
    """Where the run happened: CPU model and count, Python, platform, the git commit if any."""
    cpu = platform.processor() or ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    commit = ""
    try:
        here = Path(__file__).resolve().parent
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=here, capture_output=True,
                                text=True, timeout=5).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        pass
    return {"cpu": cpu, "cpus": os.cpu_count(), "python": platform.python_version(),
            "platform": platform.platform(), "commit": commit}


def child_env() -> dict:
    """The environment for a benchmark's child Python process (this interpreter, unbuffered)."""
    env = dict(os.environ)
    env["PYTHONUNBUFFERED"] = "1"
    return env


PYTHON = sys.executable


