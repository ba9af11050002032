"""Where things are relative to each other: left of, right of, in, and a free spot beside something.

Sides are the robot's: "left of the plate" is on the plate's left as the robot, facing along its yaw,
sees it. Every relation is read from where the bodies are now (their bounding boxes in the robot's
frame), never from what a primitive meant to do, so the ground truth and the primitives that place
things agree by construction. Groups name several objects at once ("the cutlery"): a step on a group
acts on each member in the scene.
"""

from __future__ import annotations

import math

from minidiarc.sim.contact import resting_on

SIDE_GAP = 0.02        # metres between a thing and what it is put beside
SIDE_REACH = 0.30      # "left of the plate" is at most this far beyond the plate's edge
ALIGN_SLACK = 0.10     # ... and at most this far in front of or behind the plate's ends
LEVEL_SLACK = 0.06     # ... and on about the same level (a fork on a fork beside it still counts)
SEARCH_STEP = 0.01
CLEARANCE = 0.008      # a free spot keeps this much air around the footprint
WIDER = 1.5            # a container's footprint is at least this many times what is in it
WITHIN = 0.003         # ... and what is in it reaches this far below its top

#: names of several objects at once, as people say them ("take the cutlery off the plate")
GROUPS: dict[str, tuple[str, ...]] = {"cutlery": ("fork", "fork2", "knife", "spoon")}

SIDES = {"left": (0.0, 1.0), "right": (0.0, -1.0)}   # (forward, left) unit vectors in the robot's frame


def members(kitchen, name: str) -> tuple[str, ...]:
    """The objects ``name`` stands for in this scene: itself, or a group's members that are there."""
    if name in GROUPS:
        return tuple(m for m in GROUPS[name] if m in kitchen.objects)
    return (name,) if name in kitchen.objects else ()


def _frame(yaw: float):
    cy, sy = math.cos(yaw), math.sin(yaw)

    def to_robot(x: float, y: float) -> tuple[float, float]:
        return (x * cy + y * sy, -x * sy + y * cy)

    def to_world(f: float, l: float) -> tuple[float, float]:
        return (f * cy - l * sy, f * sy + l * cy)
    return to_robot, to_world


def extent(client, body: int, yaw: float):
    """The body's box in the robot's frame: ((min forward, max forward), (min left, max left), (zmin, zmax))."""
    (lx, ly, lz), (hx, hy, hz) = client.getAABB(body)
    to_robot, _ = _frame(yaw)
    corners = [to_robot(x, y) for x in (lx, hx) for y in (ly, hy)]
    fs, ls = [c[0] for c in corners], [c[1] for c in corners]
    return (min(fs), max(fs)), (min(ls), max(ls)), (lz, hz)


def beside(client, thing: int, ref: int, side: str, yaw: float) -> bool:
    """``thing`` lies on ``side`` ("left" or "right") of ``ref``: past its edge, alongside it, level with it."""
    (tf0, tf1), (tl0, tl1), (tz0, _) = extent(client, thing, yaw)
    (rf0, rf1), (rl0, rl1), (rz0, _) = extent(client, ref, yaw)
    f, l = (tf0 + tf1) / 2, (tl0 + tl1) / 2
    if not (rf0 - ALIGN_SLACK <= f <= rf1 + ALIGN_SLACK) or abs(tz0 - rz0) > LEVEL_SLACK:
        return False
    if side == "left":
        return rl1 < l <= rl1 + SIDE_REACH
    return rl0 - SIDE_REACH <= l < rl0


def inside(client, thing: int, container: int) -> bool:
    """``thing`` is within ``container``: its centre over the container's box, its bottom below the
    container's top (within the walls, not lying on top), and the container the wider of the two."""
    (x, y, _), _ = client.getBasePositionAndOrientation(thing)
    (tlx, tly, tlz), (thx, thy, _) = client.getAABB(thing)
    (lx, ly, lz), (hx, hy, hz) = client.getAABB(container)
    wider = (hx - lx) * (hy - ly) > WIDER * (thx - tlx) * (thy - tly)
    return wider and lx <= x <= hx and ly <= y <= hy and lz - 0.01 <= tlz < hz - WITHIN


def free_spot(client, kitchen, held: int, ref: int, side: str, yaw: float,
              taken_from: tuple[float, float] | None = None) -> tuple[float, float] | None:
    """Where to put ``held``'s centre (x, y) so that it lies on ``side`` of ``ref`` touching nothing.

    The search starts just past ``ref``'s edge, level with ``ref``'s middle, and goes outward until the
    footprint (``held``'s box as it is held now, plus a clearance) overlaps no other object's box (what
    rides on ``held`` goes with it). When
    there is no such spot within :data:`SIDE_REACH` beyond the edge, the place ``held`` was taken from
    (``taken_from``, x and y) will do if it is on that side and still free: asked to set a table that is
    set, the fork goes back where it lay. None when neither is.
    """
    to_robot, to_world = _frame(yaw)
    (hf0, hf1), (hl0, hl1), _ = extent(client, held, yaw)
    half_f, half_l = (hf1 - hf0) / 2, (hl1 - hl0) / 2
    (rf0, rf1), (rl0, rl1), _ = extent(client, ref, yaw)
    f = (rf0 + rf1) / 2
    sign = 1.0 if side == "left" else -1.0
    edge = rl1 if side == "left" else rl0
    riding = {b for b in kitchen.objects.values() if b != held and resting_on(client, b, held)}   # go with it
    boxes = [extent(client, b, yaw) for b in kitchen.objects.values() if b != held and b not in riding]

    def free(f: float, l: float) -> bool:
        lo_f, hi_f = f - half_f - CLEARANCE, f + half_f + CLEARANCE
        lo_l, hi_l = l - half_l - CLEARANCE, l + half_l + CLEARANCE
        return not any(bf0 < hi_f and lo_f < bf1 and bl0 < hi_l and lo_l < bl1 for (bf0, bf1), (bl0, bl1), _ in boxes)

    d = SIDE_GAP + half_l
    while d <= SIDE_REACH - half_l + 1e-9:
        l = edge + sign * d
        if free(f, l):
            return to_world(f, l)
        d += SEARCH_STEP
    if taken_from is not None:
        tf, tl = to_robot(*taken_from)
        on_side = rl1 < tl <= rl1 + SIDE_REACH if side == "left" else rl0 - SIDE_REACH <= tl < rl0
        if on_side and rf0 - ALIGN_SLACK <= tf <= rf1 + ALIGN_SLACK and free(tf, tl):
            return taken_from
    return None
