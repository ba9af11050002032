"""Shared fixtures (a real loopback bus; a fresh copy of the shipped store for each test that writes one),
the guard against a folder imported by its own name, and the hypothesis profiles.

Hypothesis runs the ``dev`` profile, or ``ci`` when the ``CI`` environment variable is set (CI's
``.ci/run`` sets it); ``HYPOTHESIS_PROFILE`` names either one explicitly. ``ci`` is derandomized (the same
examples every run, so a red CI is reproducible) and tries more of them, without a deadline, because a
shared machine's timing is no property of the code.
"""

import compileall
import importlib.abc
import os
import signal
import sys
from pathlib import Path

import pytest
from hypothesis import settings

from minidiarc.agent.bus import PORT_RANGE_ENV, Bus
from minidiarc.agent.store import ScriptStore, copy_store, shipped_db_path

from layout import FOLDERS
from zoo import PAPER_MODS  # noqa: F401  (re-exported for tests)


class FolderNameGuard(importlib.abc.MetaPathFinder):
    """``python -m pytest`` puts the repository root on ``sys.path``, where ``import sim`` would load a
    second copy of ``minidiarc.sim``; refuse it, so such an import fails here instead of misbehaving."""

    def find_spec(self, name, path=None, target=None):
        if path is None and name in FOLDERS:
            raise ImportError(f"import minidiarc.{name}, not {name}: the folder is the package minidiarc.{name}")
        return None


sys.meta_path.insert(0, FolderNameGuard())


def worker_ports() -> str:
    """This pytest-xdist worker's own thousand ports (``gw0`` from 20000, ``gw1`` from 21000, ...), below
    the kernel's ephemeral ports: what :func:`~minidiarc.agent.bus.free_port` hands out here, and in the
    processes the tests start, comes from no other worker and is no outgoing connection's."""
    number = os.environ.get("PYTEST_XDIST_WORKER", "gw0").removeprefix("gw")
    low = 20000 + 1000 * (int(number) % 12 if number.isdigit() else 0)
    return f"{low}-{low + 999}"


os.environ[PORT_RANGE_ENV] = worker_ports()

# A suite started in the background by a shell without job control inherits Ctrl-C ignored, and so would
# every process the tests start: the tests that press Ctrl-C on the REPL or on `up` could not be heard.
if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)

settings.register_profile("dev", max_examples=100, deadline=None)
settings.register_profile("ci", derandomize=True, max_examples=300, deadline=None, print_blob=True)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE") or ("ci" if os.environ.get("CI") else "dev"))


def pytest_configure(config):
    """Where Python writes no bytecode by itself (``PYTHONDONTWRITEBYTECODE``, a container's default),
    every process the suite starts -- the workers, each component of a ``--processes`` agent, each
    ``minidiarc`` command -- would compile the package from source again, and every worker would rewrite
    every test module's asserts again on every run: the controller compiles the package and the tests
    once, and the workers keep the test modules pytest rewrote, in their ``__pycache__`` folders (ignored
    by git), for all of them to read. The installed libraries have their bytecode already."""
    if not sys.dont_write_bytecode:
        return
    sys.dont_write_bytecode = False
    if not hasattr(config, "workerinput"):
        root = Path(__file__).resolve().parents[1]
        for folder in [*FOLDERS, "tests"]:
            compileall.compile_dir(root / folder, quiet=2, workers=1)


@pytest.fixture
def bus():
    """A real zenoh session on loopback (agent ``robot``), closed after the test."""
    with Bus("robot") as b:
        yield b


@pytest.fixture
def db_dir(tmp_path) -> Path:
    return copy_store(shipped_db_path(), tmp_path / "db")


@pytest.fixture
def store(db_dir):
    s = ScriptStore.open(db_dir)
    try:
        yield s
    finally:
        s.close()


LONGEST_FIRST = (
    "test_readme.py::test_the_setup", "bench/test_command.py", "assembly/test_play.py", "sim/test_table_transcripts.py", "sim/test_table_flaws.py",
    "sim/test_gui.py",
    "team/", "robustness/", "planning/test_planner_model.py", "components/test_paper_cases.py", "web/",
)
"""Where the tests that take longest are (seconds each, where most take milliseconds)."""


def pytest_collection_modifyitems(config, items):
    """With parallel workers the longest tests start first, so that no worker is left alone with one of
    them at the end; each module's tests keep their order."""
    if os.environ.get("PYTEST_XDIST_WORKER"):
        def rank(item) -> int:
            where = item.nodeid.removeprefix("tests/")
            return next((i for i, p in enumerate(LONGEST_FIRST) if where.startswith(p)), len(LONGEST_FIRST))
        items.sort(key=rank)
