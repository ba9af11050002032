"""Shared fixtures: a fresh copy of the shipped store for each test that writes one."""

from pathlib import Path

import pytest

from minidiarc.agent.store import ScriptStore, copy_store, shipped_db_path

from zoo import PAPER_MODS  # noqa: F401  (re-exported for tests)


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
