from pathlib import Path

import pytest

from minidiarc.agent.codec import load
from minidiarc.components.nl import DialogueContext, Understander

DB = Path(__file__).resolve().parents[2] / "scripts_db"


@pytest.fixture(scope="session")
def shipped_scripts():
    return {p.stem: load(p) for p in DB.glob("*.yaml") if p.stem != "types"}


@pytest.fixture(scope="session")
def understander():
    return Understander()


@pytest.fixture
def context(shipped_scripts):
    return DialogueContext(scripts=shipped_scripts.get)
