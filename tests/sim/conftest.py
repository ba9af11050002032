"""Shared simulated worlds: one per robot per test module, rebuilt with reset() before each test."""

import pytest

from minidiarc.sim.world import World


def _robot_fixtures(robot: str):
    """``<robot>_world`` (built once per module) and ``<robot>`` (that world, its scene rebuilt)."""

    @pytest.fixture(scope="module", name=f"{robot}_world")
    def world():
        w = World(robot)
        yield w
        w.close()

    @pytest.fixture(name=robot)
    def fresh(request):
        w = request.getfixturevalue(f"{robot}_world")
        w.reset(scene={})
        return w

    return world, fresh


pr2_world, pr2 = _robot_fixtures("pr2")
nao_world, nao = _robot_fixtures("nao")
kinova_world, kinova = _robot_fixtures("kinova")
