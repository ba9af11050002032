"""Robot configurations: which body, where, in which default scene, able to perform which primitives.

A configuration is a YAML file ``sim/robots/<robot>.yaml`` read with the kernel's YAML reader
(:mod:`minidiarc.agent.yamlsafe`: plain YAML, YAML 1.2 booleans) and checked when
loaded into a frozen :class:`RobotConfig`; keys this module does not use (``roles``, ``speakers``, ...) are
kept in ``extra`` for the parts of the project that do. The two robots of the paper differ only in their
body and their primitive set.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from importlib import resources
from typing import Any, Mapping

from minidiarc.agent import yamlsafe
from minidiarc.agent.errors import ScriptFileError, SimulationError
from minidiarc.agent.terms import NAME_RE

REQUIRED_KEYS = ("name", "body", "primitives")
KNOWN_KEYS = ("name", "description", "body", "base", "scene", "primitives")


@dataclass(frozen=True)
class RobotConfig:
    """One robot: ``body`` names the body model, ``base`` is ``(x, y, yaw)`` in the world."""

    name: str
    body: str
    primitives: frozenset[str]
    description: str = ""
    base: tuple[float, float, float] = (0.0, 0.0, 0.0)
    scene: Mapping[str, Any] = field(default_factory=dict)
    extra: Mapping[str, Any] = field(default_factory=dict)


def available_robots() -> tuple[str, ...]:
    """The robot configurations shipped with the package."""
    folder = resources.files("minidiarc.sim").joinpath("robots")
    return tuple(sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml")))


def load_robot(robot: str) -> RobotConfig:
    """Read and check ``sim/robots/<robot>.yaml``; a missing or malformed file is a :class:`SimulationError`."""
    if not isinstance(robot, str) or not NAME_RE.match(robot):
        raise SimulationError(f"invalid robot name {robot!r}; known robots: {', '.join(available_robots())}")
    path = resources.files("minidiarc.sim").joinpath("robots", f"{robot}.yaml")
    if not path.is_file():
        raise SimulationError(f"unknown robot {robot!r}; known robots: {', '.join(available_robots())}")
    try:
        data = yamlsafe.load(path.read_text(encoding="utf-8"), f"robots/{robot}.yaml")
    except ScriptFileError as e:
        raise SimulationError(str(e)) from None
    return parse_robot(data, f"robots/{robot}.yaml")


def parse_robot(data: Any, where: str) -> RobotConfig:
    if not isinstance(data, dict):
        raise SimulationError(f"{where}: expected a mapping with keys {', '.join(KNOWN_KEYS)}")
    for key in REQUIRED_KEYS:
        if key not in data:
            raise SimulationError(f"{where}: missing key {key!r} (required: {', '.join(REQUIRED_KEYS)})")
    prims = data["primitives"]
    if not isinstance(prims, list) or not all(isinstance(p, str) and NAME_RE.match(p) for p in prims):
        raise SimulationError(f"{where}: 'primitives' must be a list of names, got {prims!r}")
    base = data.get("base", [0.0, 0.0, 0.0])
    if (not isinstance(base, list) or len(base) != 3
            or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in base)):
        raise SimulationError(f"{where}: 'base' must be [x, y, yaw], got {base!r}")
    scene = data.get("scene") or {}
    if not isinstance(scene, dict):
        raise SimulationError(f"{where}: 'scene' must be a mapping, got {scene!r}")
    return RobotConfig(name=str(data["name"]), body=str(data["body"]), primitives=frozenset(prims),
                       description=str(data.get("description", "")),
                       base=(float(base[0]), float(base[1]), float(base[2])), scene=dict(scene),
                       extra={k: v for k, v in data.items() if k not in KNOWN_KEYS})
