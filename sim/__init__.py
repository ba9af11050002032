"""The simulated robot bodies on pybullet: scene, robots, primitives, ground truth, pictures.

``minidiarc.sim.world.World(robot, scene)`` is the whole API the rest of minidiarc needs (through the bus
adapter, :mod:`minidiarc.sim.body`); :class:`~minidiarc.sim.simthread.SimThread` keeps every pybullet call on
one thread. Only this package imports pybullet (:mod:`minidiarc.sim.bullet`), and only a module that
simulates imports that one: this package and its configurations (:mod:`minidiarc.sim.config`) load without it.
"""
