"""``minidiarc scripts export --pddl`` read by consumers that share no code with the writer: the strict
``pddl`` parser, pyperplan's own parser, and Fast Downward (its translator and search, the build that
``up-fast-downward`` ships). Each rejected an action written without ``:effect``; now every action has
one, and Fast Downward finds the paper's fourth case's plan in the exported files."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

from minidiarc.sim.config import available_robots

CLI = [sys.executable, "-m", "minidiarc.app.cli"]
HOLDING = "modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))"


def minidiarc(*args: str) -> str:
    r = subprocess.run(CLI + list(args), capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return r.stdout


def export(out: Path, *args: str) -> tuple[Path, Path]:
    minidiarc("scripts", "export", "--pddl", str(out), *args)
    return out / "domain.pddl", out / "problem.pddl"


def fast_downward() -> Path:
    spec = importlib.util.find_spec("up_fast_downward")
    assert spec is not None and spec.origin, "up-fast-downward is a test dependency (pyproject's test extras)"
    driver = Path(spec.origin).parent / "downward" / "fast-downward.py"
    assert driver.is_file(), driver
    return driver


def plan_with_fast_downward(domain: Path, problem: Path, tmp_path: Path) -> subprocess.CompletedProcess:
    plan = tmp_path / "plan"
    return subprocess.run([sys.executable, str(fast_downward()), "--plan-file", str(plan), str(domain), str(problem),
                           "--search", "astar(blind())"], capture_output=True, text=True, cwd=tmp_path, timeout=300)


@pytest.mark.parametrize("robot", available_robots())
def test_every_robots_export_is_read_by_the_strict_parsers(robot, tmp_path):
    from pddl import parse_domain, parse_problem
    from pyperplan.pddl.parser import Parser
    domain, problem = export(tmp_path, "--world", robot, "--goal", "holding(brad,knife)")
    strict = parse_domain(domain)
    assert len(strict.actions) >= 10 and {"findobj", "graspobj", "pass"} <= {a.name for a in strict.actions}
    assert all(a.effect is not None for a in strict.actions)
    assert parse_problem(problem).domain_name == strict.name
    other = Parser(str(domain), str(problem))
    assert set(other.parse_domain().actions) == {a.name for a in strict.actions}


def test_fast_downward_plans_the_fourth_case_from_the_exported_files(tmp_path):
    db = tmp_path / "db"
    minidiarc("modify", "--db", str(db), HOLDING)             # the paper's fourth case: pickUp's effect
    domain, problem = export(tmp_path / "pddl", "--db", str(db), "--world", "pr2", "--goal", "holding(brad,knife)")
    run = plan_with_fast_downward(domain, problem, tmp_path)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    steps = [ln for ln in (tmp_path / "plan").read_text().splitlines() if not ln.startswith(";")]
    assert steps == ["(pickup self knife)", "(handover self brad knife)"]


def test_fast_downward_says_unsolvable_where_the_shipped_scripts_have_no_way(tmp_path):
    """Without the fourth case's change no script makes the robot hold the knife: Fast Downward reads the
    files and proves it (exit 11), rather than stopping at the translator (exit 31)."""
    domain, problem = export(tmp_path / "pddl", "--world", "pr2", "--goal", "holding(brad,knife)")
    run = plan_with_fast_downward(domain, problem, tmp_path)
    assert run.returncode == 11 and "Task is provably unsolvable" in run.stdout, run.stdout[-2000:]
