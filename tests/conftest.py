"""Shared fixtures: a fresh copy of the shipped store for each test that writes one."""

import importlib.abc
import sys
from pathlib import Path

import pytest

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
