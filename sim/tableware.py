"""Tableware with a shape of its own: a plate with a rim, built as one rigid body of several shapes.

A flat disc is as wide as a dinner plate and as thin as one, so a two-finger gripper closing from above
has nothing to close on; a real plate has a rim, and a gripper takes it there, one finger inside, one
outside. The plate is a thin base disc ringed by ``RIM_SEGMENTS`` short boxes (the rim wall), all one
body, so contacts with anything on it are contacts with the plate. The rim also keeps small things from
sliding off while the plate is carried level; tilted far enough, they slide out over it.
"""

from __future__ import annotations

import math

from minidiarc.sim.bullet import pybullet

RIM_SEGMENTS = 14      # even, so a segment faces each way along an axis; with the base, 15 shapes
#                        (pybullet 3.2.7's createVisualShapeArray crashes the process beyond 16)
RIM_THICKNESS = 0.008  # metres: the wall's thickness, what the fingers close across
BASE_THICKNESS = 0.006
RIM_LIFT = 0.001       # the wall starts this far above the base's bottom face: the plate stands on its base alone


def dish_shapes(client, radius: float, rim_height: float, colour):
    """Collision and visual shape arrays of a plate of ``radius`` with a rim ``rim_height`` tall.

    The body's origin is at the centre of the base disc's bottom face, so ``z`` of the body is where it stands.
    """
    kinds, sizes = [pybullet.GEOM_CYLINDER], [[0, 0, 0]]
    positions, orientations = [[0, 0, BASE_THICKNESS / 2]], [[0, 0, 0, 1]]
    r = radius - RIM_THICKNESS / 2
    seg = 2 * math.pi * r / RIM_SEGMENTS * 0.55  # a segment's half length, with a little overlap
    for k in range(RIM_SEGMENTS):
        a = 2 * math.pi * k / RIM_SEGMENTS
        kinds.append(pybullet.GEOM_BOX)
        sizes.append([RIM_THICKNESS / 2, seg, (rim_height - RIM_LIFT) / 2])
        positions.append([r * math.cos(a), r * math.sin(a), (rim_height + RIM_LIFT) / 2])
        orientations.append(list(client.getQuaternionFromEuler([0, 0, a])))
    n = len(kinds)
    col = client.createCollisionShapeArray(
        shapeTypes=kinds, radii=[radius - RIM_THICKNESS] + [0] * (n - 1),
        halfExtents=sizes, lengths=[BASE_THICKNESS] + [0] * (n - 1),
        collisionFramePositions=positions, collisionFrameOrientations=orientations)
    vis = client.createVisualShapeArray(
        shapeTypes=kinds, radii=[radius - RIM_THICKNESS] + [0] * (n - 1),
        halfExtents=sizes, lengths=[BASE_THICKNESS] + [0] * (n - 1),
        fileNames=[""] * n, meshScales=[[1, 1, 1]] * n,
        rgbaColors=[colour] * n, visualFramePositions=positions, visualFrameOrientations=orientations)
    return col, vis


def rim_points(client, body: int, radius: float) -> list[tuple[float, float, float]]:
    """The middles of the rim's segments (not the joints between two, so the fingers close on one straight
    wall), at the height of the plate's bottom face."""
    (x, y, z), orn = client.getBasePositionAndOrientation(body)
    yaw = client.getEulerFromQuaternion(orn)[2]
    r = radius - RIM_THICKNESS / 2
    angles = [yaw + 2 * math.pi * k / RIM_SEGMENTS for k in range(RIM_SEGMENTS)]
    return [(x + r * math.cos(a), y + r * math.sin(a), z) for a in angles]
