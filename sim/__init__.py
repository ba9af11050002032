"""The simulated robot bodies on pybullet: scene, robots, primitives, ground truth, pictures.

``World(robot, scene)`` is the whole API the rest of minidiarc needs (through the bus adapter);
``SimThread`` keeps every pybullet call on one thread. Only this package imports pybullet
(:mod:`minidiarc.sim.bullet`), and only when one of these names or a module that simulates is used.
"""

from importlib import import_module

_HOMES = {"Outcome": "minidiarc.sim.outcome", "SimThread": "minidiarc.sim.simthread",
          "World": "minidiarc.sim.world"}

__all__ = list(_HOMES)


def __getattr__(name: str):
    if name in _HOMES:
        return getattr(import_module(_HOMES[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
