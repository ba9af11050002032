"""Shared simulated worlds: one per robot per test module, built when first asked for and rebuilt with
reset() before each later test."""

import pytest

from minidiarc.sim import World


class Worlds:
    def __init__(self):
        self._open: dict[str, World] = {}

    def fresh(self, robot: str) -> World:
        world = self._open.get(robot)
        if world is None:
            world = self._open[robot] = World(robot)
        else:
            world.reset(scene={})
        return world

    def close(self) -> None:
        for world in self._open.values():
            world.close()


@pytest.fixture(scope="module")
def worlds():
    w = Worlds()
    yield w
    w.close()


@pytest.fixture
def pr2(worlds):
    return worlds.fresh("pr2")


@pytest.fixture
def nao(worlds):
    return worlds.fresh("nao")
