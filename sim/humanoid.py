"""The humanoid robot's body ("nao"): a small box-built humanoid (``assets/nao.urdf``) and its primitives.

All motion is position control through physics. To keep a biped of boxes from falling over, the pelvis
hangs from a fixed constraint to the world; crouching lowers that constraint while the legs fold (hip
``-a``, knee ``2a``, ankle ``-a`` keep the feet flat under the hips), so the knees really bend and the
body really goes down. The head pitches on its neck: raised it looks up, lowered it looks down. Ground
truth is read back from the simulation: ``raised`` from the shoulder and neck angles, ``crouching`` and
``standing`` from the knee angles and the pelvis height.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from importlib import resources

from minidiarc.agent.terms import Compound, Const, pred
from minidiarc.agent.vocabulary import SELF
from minidiarc.sim.kitchen import Kitchen
from minidiarc.sim.outcome import Outcome
from minidiarc.sim.physics import Physics
from minidiarc.sim.bullet import pybullet

STAND_HEIGHT = 0.245       # pelvis origin above the soles when the legs are straight
THIGH = SHIN = 0.10
CROUCH_FOLD = 0.75         # hip pitch when crouched (knee = 2x)
JOINT_FORCE = 30.0


@dataclass(frozen=True)
class Part:
    """A body part that is raised and lowered: its joints, their angles up and down, and the angle beyond
    which it counts as raised (shoulders point the arms forward; the neck tilts the head up or down)."""
    joints: tuple[str, ...]
    up: float
    down: float
    raised_above: float


ARM = dict(up=math.pi / 2, down=0.0, raised_above=1.2)
PARTS = {"arms": Part(("left_shoulder", "right_shoulder"), **ARM),
         "left_arm": Part(("left_shoulder",), **ARM), "right_arm": Part(("right_shoulder",), **ARM),
         "head": Part(("neck",), up=0.5, down=-0.4, raised_above=0.25)}
LEGS = ("left", "right")


def urdf_path() -> str:
    return str(resources.files("minidiarc.sim").joinpath("assets", "nao.urdf"))


class HumanoidBody:
    """The humanoid standing on the floor at ``base = (x, y, yaw)``; it cannot hold objects."""

    KIND = "humanoid"
    PRIMITIVES = {"raise": 2, "lower": 2, "crouch": 1, "standUp": 1}
    BODYPARTS = tuple(PARTS)
    reach = 0.25

    def __init__(self, physics: Physics, kitchen: Kitchen, base: tuple[float, float, float]):
        self.physics, self.kitchen = physics, kitchen
        c = self.client = physics.client
        x, y, self.yaw = base
        self._orn = c.getQuaternionFromEuler([0, 0, self.yaw])
        self.body = c.loadURDF(urdf_path(), [x, y, STAND_HEIGHT + 0.002], self._orn,
                               flags=pybullet.URDF_USE_INERTIA_FROM_FILE)
        self.joints = {c.getJointInfo(self.body, j)[1].decode(): j for j in range(c.getNumJoints(self.body))}
        for j in self.joints.values():
            c.changeDynamics(self.body, j, lateralFriction=1.0)
        self._xy = (x, y)
        self._anchor = c.createConstraint(self.body, -1, -1, -1, pybullet.JOINT_FIXED, [0, 0, 0], [0, 0, 0],
                                          [x, y, STAND_HEIGHT - 0.001], childFrameOrientation=self._orn)
        c.changeConstraint(self._anchor, maxForce=400)
        self._targets: dict[str, float] = {name: 0.0 for name in self.joints if self._movable(name)}
        self._apply()
        self.handlers = {"raise": self.raise_part, "lower": self.lower_part, "crouch": self.crouch,
                         "standUp": self.stand_up}
        self.held = None

    def _movable(self, name: str) -> bool:
        return self.client.getJointInfo(self.body, self.joints[name])[2] == pybullet.JOINT_REVOLUTE

    # --- facts --------------------------------------------------------------------------------------

    def angle(self, joint: str) -> float:
        return self.client.getJointState(self.body, self.joints[joint])[0]

    def pelvis_height(self) -> float:
        return self.client.getBasePositionAndOrientation(self.body)[0][2]

    @property
    def reach_point(self) -> tuple[float, float, float]:
        x, y, z = self.client.getBasePositionAndOrientation(self.body)[0]
        return (x, y, z + 0.15)

    def within_reach(self, name: str) -> bool:
        return math.dist(self.kitchen.position(name), self.reach_point) <= self.reach

    def holding(self, obj: str) -> bool:
        return False

    def secure(self) -> dict:
        """Nothing to make safe after a failed task: the humanoid holds nothing."""
        return {"put_down": None, "holding": []}

    def raised(self, part: str) -> bool:
        spec = PARTS.get(part)
        return spec is not None and all(self.angle(j) > spec.raised_above for j in spec.joints)

    def knees(self) -> tuple[float, float]:
        return tuple(self.angle(f"{side}_knee") for side in LEGS)

    def crouching(self) -> bool:
        return min(self.knees()) > 0.8 and self.pelvis_height() < STAND_HEIGHT - 0.03

    def standing(self) -> bool:
        return max(self.knees()) < 0.25 and self.pelvis_height() > STAND_HEIGHT - 0.015

    def link_poses(self) -> dict[str, tuple]:
        c = self.client
        out = {"nao/pelvis": c.getBasePositionAndOrientation(self.body)}
        for name, j in sorted(self.joints.items(), key=lambda kv: kv[1]):
            s = c.getLinkState(self.body, j, computeForwardKinematics=True)
            out[f"nao/{name}"] = (s[4], s[5])
        return out

    # --- primitives ---------------------------------------------------------------------------------

    def perform(self, functor: str, args: tuple) -> Outcome:
        return self.handlers[functor](*args[1:])

    def raise_part(self, part) -> Outcome:
        return self._move_part(part, "raise")

    def lower_part(self, part) -> Outcome:
        return self._move_part(part, "lower")

    def crouch(self) -> Outcome:
        if self.crouching():
            return Outcome.success("already crouching")
        self._fold(CROUCH_FOLD)
        if not self.crouching():
            return Outcome.failure(pred("not", pred("crouching", SELF)), "my knees did not bend far enough")
        return Outcome.success(f"crouched: knees at {min(self.knees()):.2f} rad, pelvis at {self.pelvis_height():.3f} m")

    def stand_up(self) -> Outcome:
        if self.standing():
            return Outcome.success("already standing")
        self._fold(0.0)
        if not self.standing():
            return Outcome.failure(pred("not", pred("standing", SELF)), "I could not straighten my legs")
        return Outcome.success("stood up")

    # --- motion -------------------------------------------------------------------------------------

    def _move_part(self, part, verb: str) -> Outcome:
        name = part.name if type(part) is Const else str(part)
        spec = PARTS.get(name)
        if spec is None:
            step = Compound(verb, (SELF, part))
            can = ", ".join(p.replace("_", " ") for p in PARTS)
            return Outcome.failure(pred("not", Compound("capable", (SELF, step))),
                                   f"I cannot {verb} my {name.replace('_', ' ')}: I can {verb} my {can}")
        joints, angle = spec.joints, (spec.up if verb == "raise" else spec.down)
        start = {j: self._targets[j] for j in joints}
        for k in range(1, 21):
            for j in joints:
                self._targets[j] = start[j] + (angle - start[j]) * k / 20
            self._apply()
            self.physics.step(6)
        self.physics.step(60)
        reached = all(abs(self.angle(j) - angle) < 0.1 for j in joints)
        if not reached:
            fact = pred("raised", "self", name)
            return Outcome.failure(fact if verb == "lower" else pred("not", fact), f"my {name} did not move as told")
        return Outcome.success(f"{'raised' if verb == 'raise' else 'lowered'} my {name.replace('_', ' ')}")

    def _fold(self, fold: float) -> None:
        """Bend (or straighten) both legs to hip pitch ``-fold`` while the pelvis goes down (or up)."""
        c = self.client
        start = -self._targets["left_hip"]
        for k in range(1, 41):
            a = start + (fold - start) * k / 40
            for side in LEGS:
                self._targets[f"{side}_hip"] = -a
                self._targets[f"{side}_knee"] = 2 * a
                self._targets[f"{side}_ankle"] = -a
            self._apply()
            height = STAND_HEIGHT - (THIGH + SHIN) * (1 - math.cos(a))
            c.changeConstraint(self._anchor, [self._xy[0], self._xy[1], height - 0.001],
                               jointChildFrameOrientation=self._orn, maxForce=400)
            self.physics.step(6)
        self.physics.step(90)

    def _apply(self) -> None:
        names = list(self._targets)
        self.client.setJointMotorControlArray(self.body, [self.joints[n] for n in names], pybullet.POSITION_CONTROL,
                                              targetPositions=[self._targets[n] for n in names],
                                              forces=[JOINT_FORCE] * len(names))
