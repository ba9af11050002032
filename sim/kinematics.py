"""An arm's kinematics, worked out beside the physics: where a posture puts the hand, and a posture that
puts it where it must be.

pybullet's null-space IK (limits, ranges, rest pose) keeps an arm in a sensible posture, but solved once
from where a lagging arm is, it stops short: low and near the base, by 3 to 4 cm, a gripper that closes
above a knife instead of around it. Solving again from the last answer converges, and a few plain
(unbiased) iterations from there close the last millimetres. Each pass starts from given joint positions
(``currentPositions``), not from the simulated arm's state, so nothing in the physics is touched while
solving; pybullet then takes the target in the arm's base frame, hence the transform. Forward kinematics
chains the joint frames pybullet reports for the loaded model, so an answer can be checked before the arm
is driven to it.
"""

from __future__ import annotations

import math

import numpy

POSTURE_PASSES = 3      # null-space solves, each from the last answer
CLOSING_STEPS = 6       # Newton steps after them
DAMPING = 1e-6          # of the least squares in a Newton step (squared)
ITERATIONS = 20
REACHED = 0.002         # metres from a target a posture is taken to reach it
TURNED = 0.03           # ... and radians of turn


class ArmKinematics:
    """Forward and inverse kinematics of ``link`` of the fixed-base ``arm``, within its joint limits."""

    def __init__(self, client, arm: int, link: int, movable: tuple[int, ...], lower, upper, rest):
        self.client, self.arm, self.link = client, arm, link
        self.lower, self.upper, self.rest = list(lower), list(upper), list(rest)
        self.ranges = [u - lo for lo, u in zip(lower, upper)]
        self.movable = movable          # the joints IK solves for, in order (arm and fingers)
        self.base = client.getBasePositionAndOrientation(arm)    # the base's centre-of-mass frame
        self._to_base = client.invertTransform(*self.base)
        self._chain = self._chain_to(link)

    def _chain_to(self, link: int) -> list[tuple]:
        """The joints from the base to ``link``: (index into the solved joints or None for a fixed one,
        frame in the parent's centre-of-mass frame, axis, the link's own centre-of-mass frame)."""
        c = self.client
        chain = []
        j = link
        while j >= 0:
            info = c.getJointInfo(self.arm, j)
            dyn = c.getDynamicsInfo(self.arm, j)
            slot = self.movable.index(j) if j in self.movable else None
            x, y, z, w = info[15]      # the turn pybullet reports for a joint frame is the inverse of the one it applies (measured)
            chain.append((slot, info[2], (info[14], (-x, -y, -z, w)), info[13], (dyn[3], dyn[4])))
            j = info[16]
        return chain[::-1]

    def current(self) -> list[float]:
        """Where the arm's movable joints are now."""
        return [self.client.getJointState(self.arm, j)[0] for j in self.movable]

    def pose(self, q) -> tuple[tuple, tuple]:
        """Where ``link``'s frame is (world position, orientation) with the joints at ``q``."""
        c = self.client
        com = self.base
        frame = com
        for slot, kind, parent_frame, axis, inertial in self._chain:
            frame = c.multiplyTransforms(*com, *parent_frame)
            if slot is not None:
                if kind == 0:                                      # revolute
                    frame = c.multiplyTransforms(*frame, (0, 0, 0), c.getQuaternionFromAxisAngle(axis, q[slot]))
                elif kind == 1:                                    # prismatic
                    frame = c.multiplyTransforms(*frame, tuple(a * q[slot] for a in axis), (0, 0, 0, 1))
            com = c.multiplyTransforms(*frame, *inertial)
        return frame

    def error(self, q, position, orientation) -> tuple[float, float]:
        """How far ``q`` leaves the link from a pose: metres, and radians of turn."""
        p, o = self.pose(q)
        dot = abs(sum(a * b for a, b in zip(o, orientation)))
        return math.dist(p, position), 2 * math.acos(min(1.0, dot))

    def reaches(self, q, position, orientation, within: float = REACHED, turn: float = TURNED) -> bool:
        """``q`` puts the link at the pose, to ``within`` metres and ``turn`` radians."""
        distance, angle = self.error(q, position, orientation)
        return distance <= within and angle <= turn

    def solve(self, position, orientation, seed=None, passes: int = POSTURE_PASSES,
              closing: int = CLOSING_STEPS) -> list[float]:
        """Joint positions (all movable joints) for the link at ``position``/``orientation`` (world frame),
        starting from ``seed`` (default: where the arm is)."""
        c = self.client
        target, turn = c.multiplyTransforms(*self._to_base, position, orientation)
        q = list(seed) if seed is not None else self.current()
        for _ in range(passes):
            q = list(c.calculateInverseKinematics(
                self.arm, self.link, target, turn, lowerLimits=self.lower, upperLimits=self.upper,
                jointRanges=self.ranges, restPoses=self.rest, currentPositions=q,
                maxNumIterations=ITERATIONS, residualThreshold=1e-5))
        q = self._clamp(q)
        return self.close_in(q, position, orientation, closing)

    def close_in(self, q, position, orientation, steps: int = CLOSING_STEPS) -> list[float]:
        """Newton steps on ``q`` (damped least squares on the link's Jacobian at ``q``) toward the pose, kept
        within the limits: pybullet's own solver crawls near a folded elbow, these converge in a few."""
        c = self.client
        zeros = [0.0] * len(q)
        for _ in range(steps):
            p, o = self.pose(q)
            dp = [a - b for a, b in zip(position, p)]
            axis, angle = c.getAxisAngleFromQuaternion(c.getDifferenceQuaternion(o, orientation))
            if math.hypot(*dp) < 1e-5 and angle < 1e-4:
                break
            lin, ang = c.calculateJacobian(self.arm, self.link, (0, 0, 0), list(q), zeros, zeros)
            jac = numpy.vstack([numpy.array(lin), numpy.array(ang)])
            inward = self._to_base[1]         # the Jacobian is in the base's frame
            dp = c.multiplyTransforms((0, 0, 0), inward, dp, (0, 0, 0, 1))[0]
            axis = c.multiplyTransforms((0, 0, 0), inward, axis, (0, 0, 0, 1))[0]
            err = numpy.array(list(dp) + [a * angle for a in axis])
            dq = jac.T @ numpy.linalg.solve(jac @ jac.T + DAMPING * numpy.eye(6), err)
            q = self._clamp([float(v + d) for v, d in zip(q, dq)])
        return q

    def _clamp(self, q) -> list[float]:
        return [min(max(v, lo), hi) for v, lo, hi in zip(q, self.lower, self.upper)]
