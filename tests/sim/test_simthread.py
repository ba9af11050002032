"""SimThread: one World, one thread, every call through futures."""

import threading

import pytest

from minidiarc.agent.errors import SimulationError
from minidiarc.agent.terms import parse_formula
from minidiarc.sim.simthread import SimThread

P = parse_formula


@pytest.fixture(scope="module")
def sim():
    st = SimThread("pr2")
    yield st
    st.close()


def test_every_call_runs_on_the_one_sim_thread(sim):
    seen = []

    def record(world, step):
        seen.append(threading.get_ident())
        return world.perform(P(step))

    callers = [threading.Thread(target=lambda s=s: sim.submit(record, s).result())
               for s in ("findObj(self,knife)", "locate(self,brad)", "findObj(self,mug)")]
    for t in callers:
        t.start()
    for t in callers:
        t.join()
    assert sim.submit(record, "graspObj(self,knife)").result().ok
    assert len(seen) == 4 and set(seen) == {sim.ident}
    assert sim.ident != threading.get_ident()


def test_results_and_errors_come_back_through_the_future(sim):
    assert sim.submit(lambda world, f: world.holds(P(f)), "on(mug,table)").result(timeout=10) is True
    future = sim.submit(lambda world: world.holds(P("flying(knife)")))
    with pytest.raises(SimulationError, match="flying"):
        future.result(timeout=10)


def test_a_bad_world_fails_in_the_constructor():
    with pytest.raises(SimulationError, match="unknown robot"):
        SimThread("r2d2")


def test_closed_thread_refuses_work():
    st = SimThread("nao", scene={"objects": []})
    assert st.submit(lambda world: world.perform(P("crouch(self)")).ok).result(timeout=20)
    st.close()
    with pytest.raises(SimulationError, match="closed"):
        st.submit(lambda world: None)
    assert not st.is_alive()
