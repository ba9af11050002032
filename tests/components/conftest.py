"""Fixtures of the component tests: a real loopback bus and a whole agent on a fresh store."""

from __future__ import annotations

import pytest

from minidiarc.agent.bus import Bus
from minidiarc.agent.app.launcher import Agent


@pytest.fixture
def bus():
    with Bus("robot") as b:
        yield b


@pytest.fixture
def agent(db_dir):
    a = Agent.start(db=db_dir)
    try:
        yield a
    finally:
        a.stop()
