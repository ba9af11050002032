"""The simulated robot bodies on pybullet: scene, robots, primitives, ground truth, pictures.

``World(robot, scene)`` is the whole API the rest of minidiarc needs (through the bus adapter);
``SimThread`` keeps every pybullet call on one thread. Only this package imports pybullet.
"""

from minidiarc.sim.quiet import silenced_output

with silenced_output():             # the first import of pybullet prints its build banner from C
    import pybullet  # noqa: F401

from minidiarc.sim.outcome import Outcome
from minidiarc.sim.simthread import SimThread
from minidiarc.sim.world import World

__all__ = ["Outcome", "SimThread", "World"]
