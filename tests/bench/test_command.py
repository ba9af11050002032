"""``python -m minidiarc.bench --smoke --json`` (every family at a tenth of --quick's sizes, the team at
bench.team's smoke size) runs and reports every figure (its speed is not checked)."""

import json
import math
import subprocess
import sys

import pytest

from minidiarc.bench import runner

# on one worker: one smoke run of the bench (about 30 s) for the module, not one per worker
pytestmark = pytest.mark.xdist_group("bench")

# figures whose parts exist: these must carry a number
MEASURED_ALWAYS = {
    "ops.eval450.wall", "ops.rate450", "ops.rate.large", "ops.apply.us", "ops.parse.us", "ops.generate.large",
    "store.open.s", "store.lookup.cold.us", "store.lookup.warm.us", "store.by_effect.cold.us",
    "store.by_effect.us", "store.modify.ms", "store.modify.memory.us", "store.memory.MiB",
    "bus.local.raw.us", "bus.local.us", "bus.remote.raw.us", "bus.remote.us",
    "bus.relay.raw.us", "bus.relay.us",
    "sim.rtf", "sim.total.s",
    "grasp.placed.pr2.pct", "grasp.again.pr2.pct", "grasp.placed.kinova.pct", "grasp.again.kinova.pct",
}


@pytest.fixture(scope="module")
def quick_run():
    proc = subprocess.run([sys.executable, "-m", "minidiarc.bench", "--smoke", "--json", "--quiet"],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout)


def test_every_declared_figure_is_reported(quick_run):
    names = [f["name"] for f in quick_run["figures"]]
    assert names == [s.name for s in runner.all_specs()]
    assert len(set(names)) == len(names)
    assert quick_run["quick"] is True and quick_run["smoke"] is True and quick_run["errors"] == {}


def test_each_figure_has_a_number_or_says_why_not(quick_run):
    for f in quick_run["figures"]:
        assert set(f) >= {"name", "value", "unit", "baseline", "ratio", "target", "met"}
        if f["available"]:
            assert isinstance(f["value"], (int, float)) and math.isfinite(f["value"]), f
            if f["baseline"] is not None:
                assert f["ratio"] == pytest.approx(f["value"] / f["baseline"])
        else:
            assert f["value"] is None and f["note"].startswith("not available yet"), f


def test_the_parts_that_exist_are_measured(quick_run):
    by_name = {f["name"]: f for f in quick_run["figures"]}
    missing = sorted(n for n in MEASURED_ALWAYS if not by_name[n]["available"])
    assert not missing, [by_name[n]["note"] for n in missing]


def test_every_figure_with_a_baseline_spec_has_a_baseline_value(quick_run):
    specs = {s.name: s for s in runner.all_specs()}
    for f in quick_run["figures"]:
        if f["available"] and specs[f["name"]].baseline:
            assert isinstance(f["baseline"], (int, float)), f["name"]
