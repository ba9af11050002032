"""The component pool (``python -m minidiarc.agent.pool``): one process runs one component after another,
each built anew, each on the session of its own agent; a stopped component gives its process back, a killed
process is replaced, a job that cannot start ends its process with the reason, and closing the pool ends
them."""

from __future__ import annotations

import os
import time
from pathlib import Path

import pytest

from minidiarc.agent.bus import free_port, open_router, tcp_endpoint
from minidiarc.agent.component import rpc_key
from minidiarc.agent.errors import BusError
from minidiarc.agent.pool import ComponentPool

from bus_child import ticks_heard

HERE = Path(__file__).parent
CHILD_ENV = {**os.environ, "PYTHONPATH": os.pathsep.join([str(HERE), os.environ.get("PYTHONPATH", "")])}


@pytest.fixture
def pool():
    with ComponentPool(env=CHILD_ENV) as h:
        yield h


def run_echo(pool, agent: str):
    port = free_port()
    hub = open_router(port, agent=agent)
    echo = pool.run("bus_child:Echo", agent, "echo", connect=tcp_endpoint(port), wait=10)
    echo.wait_ready(hub, timeout=10)
    return hub, echo


def test_one_process_runs_the_components_of_two_agents_one_after_another_each_fresh(pool):
    hub, first = run_echo(pool, "robot")
    try:
        assert ticks_heard(hub, 5) == 5
        assert hub.request(rpc_key("echo"), "echo", {"x": 1}).sender == "robot/echo"
    finally:
        assert first.stop() == 0
        hub.close()
    assert not first.running() and first.popen.poll() is None       # the component stopped, its process lives
    hub, second = run_echo(pool, "shafer")
    try:
        assert second.pid == first.pid                                 # the same process ...
        assert ticks_heard(hub, 3) == 3                                # ... with nothing of the first left
        assert hub.request(rpc_key("echo"), "echo", {"x": 2}).sender == "shafer/echo"
    finally:
        second.stop()
        hub.close()


def test_a_killed_process_is_replaced_by_a_new_one(pool):
    hub, first = run_echo(pool, "robot")
    try:
        assert first.kill() != 0 and not first.running()
    finally:
        hub.close()
    hub, second = run_echo(pool, "robot")
    try:
        assert second.pid != first.pid and second.running()
        assert ticks_heard(hub, 2) == 2
    finally:
        second.stop()
        hub.close()


def test_a_component_that_cannot_start_ends_its_process_saying_why():
    with ComponentPool(env=CHILD_ENV) as pool:
        port = free_port()
        with open_router(port, agent="robot") as hub:
            job = pool.run("bus_child:Nope", "robot", "echo", connect=tcp_endpoint(port), wait=10)
            with pytest.raises(BusError, match="exited with code 1 before it was ready"):
                job.wait_ready(hub, timeout=10)
            job.stop()


def test_closing_the_pool_ends_its_processes_and_the_components_they_run():
    pool = ComponentPool(env=CHILD_ENV)
    hub, echo = run_echo(pool, "robot")
    try:
        pool.close()
        assert echo.popen.wait(5) == 0
        deadline = time.monotonic() + 3
        while hub.alive("echo") and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not hub.alive("echo")
    finally:
        hub.close()


def test_each_job_is_built_from_its_own_configuration_not_from_the_environment(pool):
    port = free_port()
    with open_router(port, agent="robot") as hub:
        for n, config in enumerate([{"robot": "nao", "facts": ["standing(self)"]}, {"robot": "pr2"}]):
            job = pool.run("bus_child:configured", "robot", "conf", config, connect=tcp_endpoint(port), wait=10)
            try:
                job.wait_ready(hub, timeout=10)
                body = hub.request(rpc_key("conf"), "config").body
                assert body == {"config": config, "in_env": []}      # the second: nothing of the first
                if n:
                    assert job.pid == first                          # ... in the same process
                first = job.pid
            finally:
                job.stop()

