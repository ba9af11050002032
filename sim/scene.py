"""The scene description: which objects and people a kitchen holds, where, and what the robot cannot see.

A :class:`SceneSpec` is a checked, immutable value built from a robot's default scene overlaid with a
user's overrides (a plain dict, as transcripts and the command line give it). Validation happens here,
at the boundary, and every error names the bad key or value and what is allowed. Building the scene in
pybullet is :mod:`minidiarc.sim.kitchen`'s job.

Accepted keys::

    objects:      [knife, mug]            # which objects exist (default places), or
                  {knife: [x, y], mug: null, fork: [x, y, yaw]}
    positions:    {knife: [x, y]}          # move objects that exist
    people:       {brad: [x, y]}           # or [brad, andy] at their default places
    undetectable: [knife]                  # objects the robot's vision cannot find
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

from minidiarc.agent.errors import SimulationError
from minidiarc.agent.terms import NAME_RE

SCENE_KEYS = ("objects", "positions", "people", "undetectable")

#: every object the kitchen can build, with its default place (x, y, yaw) on the table
OBJECT_PLACES: dict[str, tuple[float, float, float]] = {
    # all within the arm's reach (it stands at x=-0.65, facing +x); the knife's paths in the passing case
    # (forward to x=-0.05, and toward brad's side) are kept clear
    "knife": (-0.30, 0.00, 0.0),
    "fork": (-0.22, 0.24, 0.0),
    "fork2": (-0.20, 0.40, 0.0),
    "spoon": (-0.20, -0.25, 0.0),
    "plate": (0.00, 0.25, 0.0),
    "cup": (-0.05, -0.20, 0.0),
    "mug": (0.08, -0.10, 0.0),
    "ball": (-0.10, -0.40, 0.0),
    "trash_bin": (-0.45, 0.36, 0.0),
    # leftovers: by default on the plate's far half
    "bread": (0.04, 0.25, 0.0),
    "cheese": (0.07, 0.28, 0.0),
    "carrot": (0.06, 0.22, 0.0),
}

#: the people who can be placed by name alone, with their default places (x, y)
PEOPLE_PLACES: dict[str, tuple[float, float]] = {
    "brad": (-0.40, -0.80),     # beside the robot, on its right
    "tyler": (-0.40, 0.80),     # beside the robot, on its left
    "andy": (0.95, 0.00),       # across the table, in front of the robot
    "dempster": (0.30, -0.80),
    "laura": (0.30, 0.80),
}

RESERVED_NAMES = frozenset({"self", "table", "floor"})
_LIMIT = 5.0  # metres: anything farther from the table is a typing mistake


@dataclass(frozen=True)
class SceneSpec:
    """Objects ``(name, (x, y, yaw))`` and people ``(name, (x, y))`` in a fixed order, plus blind spots."""

    objects: tuple[tuple[str, tuple[float, float, float]], ...]
    people: tuple[tuple[str, tuple[float, float]], ...]
    undetectable: frozenset[str]

    @property
    def object_names(self) -> tuple[str, ...]:
        return tuple(n for n, _ in self.objects)

    @property
    def people_names(self) -> tuple[str, ...]:
        return tuple(n for n, _ in self.people)


def scene_spec(defaults: Mapping[str, Any] | None, overrides: Mapping[str, Any] | None) -> SceneSpec:
    """Overlay ``overrides`` on ``defaults`` key by key (an override replaces that key) and check the result."""
    for where, d in (("robot's default scene", defaults), ("scene", overrides)):
        if d is not None and not isinstance(d, Mapping):
            raise SimulationError(f"{where} must be a mapping with keys {', '.join(SCENE_KEYS)}, got {d!r}")
        for key in (d or {}):
            if key not in SCENE_KEYS:
                raise SimulationError(f"unknown scene key {key!r} in {where}; allowed keys: {', '.join(SCENE_KEYS)}")
    merged = {**(defaults or {}), **(overrides or {})}

    objects = _objects(merged.get("objects", list(OBJECT_PLACES)))
    for name, pose in _mapping(merged.get("positions"), "positions").items():
        if name not in objects:
            raise SimulationError(f"scene key 'positions' moves {name!r}, which is not in the scene; "
                                  f"objects in the scene: {', '.join(objects)}")
        objects[name] = _pose(pose, f"positions.{name}", 3)
    people = _people(merged.get("people", {"brad": None}))
    clash = set(objects) & set(people)
    if clash:
        raise SimulationError(f"scene names {', '.join(sorted(clash))} both as an object and as a person")
    blind = merged.get("undetectable") or []
    if not isinstance(blind, (list, tuple)) or not all(isinstance(n, str) for n in blind):
        raise SimulationError(f"scene key 'undetectable' must be a list of object names, got {blind!r}")
    for name in blind:
        if name not in objects:
            raise SimulationError(f"scene key 'undetectable' names {name!r}, which is not in the scene; "
                                  f"objects in the scene: {', '.join(objects)}")
    return SceneSpec(tuple(objects.items()), tuple(people.items()), frozenset(blind))


def _mapping(value, key: str) -> dict:
    if value is None:
        return {}
    if not isinstance(value, Mapping):
        raise SimulationError(f"scene key {key!r} must be a mapping of names to positions, got {value!r}")
    return dict(value)


def _objects(value) -> dict[str, tuple[float, float, float]]:
    if isinstance(value, (list, tuple)):
        value = {name: None for name in value}
    value = _mapping(value, "objects")
    out = {}
    for name, pose in value.items():
        if name not in OBJECT_PLACES:
            raise SimulationError(f"scene key 'objects' names unknown object {name!r}; "
                                  f"allowed objects: {', '.join(OBJECT_PLACES)}")
        out[name] = OBJECT_PLACES[name] if pose is None else _pose(pose, f"objects.{name}", 3)
    return out


def _people(value) -> dict[str, tuple[float, float]]:
    if isinstance(value, (list, tuple)):
        value = {name: None for name in value}
    value = _mapping(value, "people")
    out = {}
    for name, place in value.items():
        if not isinstance(name, str) or not NAME_RE.match(name) or name in RESERVED_NAMES:
            raise SimulationError(f"scene key 'people' has invalid person name {name!r}: a name of letters, "
                                  f"digits and '_', not one of {', '.join(sorted(RESERVED_NAMES))}")
        if name in OBJECT_PLACES:
            raise SimulationError(f"scene key 'people' names {name!r}, which is an object")
        if place is None:
            if name not in PEOPLE_PLACES:
                raise SimulationError(f"scene key 'people': {name!r} has no default place, give [x, y]; "
                                      f"people with default places: {', '.join(PEOPLE_PLACES)}")
            out[name] = PEOPLE_PLACES[name]
        else:
            out[name] = _pose(place, f"people.{name}", 2)
    return out


def _pose(value, key: str, size: int) -> tuple:
    """``[x, y]`` (and for objects an optional yaw) as floats within reason."""
    ok = (isinstance(value, (list, tuple)) and len(value) in (2, size)
          and all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in value))
    if not ok or any(abs(v) > _LIMIT for v in value[:2]):
        shape = "[x, y] or [x, y, yaw]" if size == 3 else "[x, y]"
        raise SimulationError(f"scene key {key!r} must be {shape} in metres within {_LIMIT:g} m of the table, "
                              f"got {value!r}")
    values = tuple(float(v) for v in value)
    return values + (0.0,) * (size - len(values))
