"""Fixtures of the component tests: a whole agent on a fresh store (the bus is tests/conftest.py's)."""

from __future__ import annotations

import pytest

from minidiarc.agent.app.launcher import Agent


@pytest.fixture
def agent(db_dir):
    a = Agent.start(db=db_dir)
    try:
        yield a
    finally:
        a.stop()
