"""Fixtures of the trust tests: a real loopback bus."""

import pytest

from minidiarc.agent.bus import Bus


@pytest.fixture
def bus():
    with Bus("robot") as b:
        yield b
