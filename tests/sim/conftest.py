"""Shared simulated worlds: one per robot per test module, rebuilt with reset() before each test."""

import pytest

from minidiarc.sim import World


@pytest.fixture(scope="module")
def pr2_world():
    world = World("pr2")
    yield world
    world.close()


@pytest.fixture
def pr2(pr2_world):
    pr2_world.reset(scene={})
    return pr2_world


@pytest.fixture(scope="module")
def nao_world():
    world = World("nao")
    yield world
    world.close()


@pytest.fixture
def nao(nao_world):
    nao_world.reset(scene={})
    return nao_world


@pytest.fixture(scope="module")
def kinova_world():
    world = World("kinova")
    yield world
    world.close()


@pytest.fixture
def kinova(kinova_world):
    kinova_world.reset(scene={})
    return kinova_world
