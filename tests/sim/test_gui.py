"""--gui: the pybullet window opens (on a virtual screen) and the robot works in it, at real time (the ``perf``
test)."""

import shutil
import subprocess
import sys

import pytest

from machine import missing

CHILD = """
import time
from minidiarc.sim.world import World
from minidiarc.agent.terms import parse_term
w = World("pr2", gui=True)
t = time.perf_counter()
for s in ["findObj(self,knife)", "graspObj(self,knife)", "moveObj(self,knife,up)"]:
    o = w.perform(parse_term(s))
    assert o.ok, (s, o)
wall = time.perf_counter() - t
assert w.holds(parse_term("holding(self,knife)"))
png = w.snapshot_png()
assert png[:8] == b"\\x89PNG\\r\\n\\x1a\\n"
print("GUI-OK", round(wall / w.sim_time, 2))
w.close()
"""


@pytest.fixture
def screen():
    """The virtual screen the window opens on (xvfb-run)."""
    if shutil.which("xvfb-run") is None:
        missing("a virtual screen (xvfb-run)", "Debian: apt-get install xvfb")


def run_in_a_window() -> float:
    """Find, grasp and lift the knife in a pybullet window on a virtual screen; wall seconds per simulated one."""
    p = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", sys.executable, "-c", CHILD],
                       capture_output=True, text=True, timeout=180)
    line = next((ln for ln in p.stdout.splitlines() if ln.startswith("GUI-OK")), None)
    assert p.returncode == 0 and line, p.stdout[-2000:] + p.stderr[-2000:]
    return float(line.split()[1])


def test_the_gui_opens_and_the_robot_works_in_it(screen):
    assert run_in_a_window() > 0


@pytest.mark.perf
def test_the_gui_runs_the_robot_at_real_time(screen):
    """A wall-clock figure (a loaded machine renders slower): real time with a window, not 20x faster."""
    assert 0.8 < run_in_a_window() < 3.0
