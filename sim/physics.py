"""One pybullet simulation and its clock.

:class:`Physics` owns one ``BulletClient`` — never pybullet's global client — configured for bitwise
determinism: a fixed time step, ``deterministicOverlappingPairs=1``, and no real-time simulation. Headless it
steps as fast as it can; with a GUI it still steps itself, sleeping so that simulated time keeps pace with
the wall clock. Everything that moves the world steps through :meth:`Physics.step`, so the step count and
the simulated time are exact.
"""

from __future__ import annotations

import time
from contextlib import contextmanager

from minidiarc.agent.errors import SimulationError
from minidiarc.sim.bullet import BulletClient, pybullet, pybullet_data
from minidiarc.sim.quiet import silenced_output

MAX_BEHIND = 0.05
"""Seconds the GUI's clock may fall behind before it stops trying to catch up."""
TIME_STEP = 1.0 / 240.0
GRAVITY = -9.81
SOLVER_ITERATIONS = 10   # measured: 50 (the default) costs 3.4x the time for no visible gain here


class Physics:
    """A pybullet client plus the count of steps simulated since the scene was last built."""

    def __init__(self, gui: bool = False):
        self.gui = bool(gui)
        try:
            with silenced_output():     # connecting prints "argv[0]=" from C
                self.client = BulletClient(connection_mode=pybullet.GUI if self.gui else pybullet.DIRECT)
        except pybullet.error as e:  # no display for the GUI, most often
            raise SimulationError(f"cannot open a pybullet {'GUI' if gui else 'DIRECT'} client: {e}") from None
        self.steps = 0
        self._wall_start = time.perf_counter()
        self._closed = False

    def configure(self) -> None:
        """Start a fresh, empty simulation with the deterministic settings."""
        c = self.client
        c.resetSimulation()
        c.setAdditionalSearchPath(pybullet_data.getDataPath())
        c.setPhysicsEngineParameter(fixedTimeStep=TIME_STEP, deterministicOverlappingPairs=1,
                                    numSolverIterations=SOLVER_ITERATIONS)
        c.setRealTimeSimulation(0)
        c.setGravity(0, 0, GRAVITY)
        if self.gui:
            c.configureDebugVisualizer(pybullet.COV_ENABLE_GUI, 0)
        self.steps = 0
        self._wall_start = time.perf_counter()

    @contextmanager
    def building(self):
        """A fresh simulation (:meth:`configure`) for the scene's bodies loaded inside the block; with a GUI
        the window stops drawing until they are all there, as drawing each one as it arrives (on a virtual
        screen, in software) costs several times the loading itself."""
        self.configure()
        if self.gui:
            self.client.configureDebugVisualizer(pybullet.COV_ENABLE_RENDERING, 0)
        try:
            yield
        finally:
            if self.gui:
                self.client.configureDebugVisualizer(pybullet.COV_ENABLE_RENDERING, 1)

    def step(self, n: int = 1) -> None:
        c = self.client
        for _ in range(n):
            c.stepSimulation()
        self.steps += n
        if self.gui:
            now = time.perf_counter()
            lag = self.steps * TIME_STEP - (now - self._wall_start)
            if lag > 0:
                time.sleep(lag)
            elif lag < -MAX_BEHIND:
                # behind (building the scene, waiting for the next command): do not race to catch up,
                # keep real time from here on
                self._wall_start = now - self.steps * TIME_STEP

    @property
    def time(self) -> float:
        """Simulated seconds since the scene was built."""
        return self.steps * TIME_STEP

    def close(self) -> None:
        if not self._closed:
            self._closed = True
            self.client.disconnect()
