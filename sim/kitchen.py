"""The kitchen in pybullet: floor, table, tableware and people, built from a :class:`SceneSpec`.

Objects are simple bodies of our own making (the cutlery are thin boxes, long along their x axis and
narrow along y, so a gripper closes across them) plus two pybullet_data models (the mug, scaled down and
made light; a tray as the trash bin). People are static bodies: a capsule for the body, a sphere for the
head and a small, collision-free sphere for the hand, held out toward the table; a person's reach is a
radius around that hand point. Building is deterministic: the same spec always creates the same bodies
in the same order.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from minidiarc.sim.bullet import pybullet
from minidiarc.sim.physics import Physics
from minidiarc.sim.scene import SceneSpec
from minidiarc.sim.tableware import dish_shapes

TABLE_TOP = 0.625
SLEEPS = pybullet.ACTIVATION_STATE_ENABLE_SLEEPING
"""Objects may sleep: once one has rested for two simulated seconds Bullet stops solving its contacts
until something touches it (nine resting objects cost more per step than the robot). A grip wakes what
it takes and what it lets go (:mod:`~minidiarc.sim.grip`)."""
TABLE_HALF = (0.75, 0.5)   # half extents of the table top in x and y, centred on the origin
HAND_HEIGHT = 0.80         # a person's hand above the floor
HAND_OUT = 0.25            # how far the hand is held out from the body, toward the table
PERSON_REACH = 0.40        # a person can take what is within this distance of the hand point

_PERSON_COLOURS = [(0.20, 0.35, 0.80, 1), (0.80, 0.45, 0.15, 1), (0.25, 0.60, 0.30, 1),
                   (0.55, 0.25, 0.60, 1), (0.75, 0.20, 0.30, 1)]


@dataclass(frozen=True)
class ObjectModel:
    """How to build one kind of object: a box, cylinder or sphere of ours, or a URDF from pybullet_data."""

    shape: str                     # "box" | "cylinder" | "sphere" | "dish" | "urdf"
    size: tuple[float, ...]        # box half extents; (radius, height); (radius,); (radius, rim height);
    #                                (scale,) for a URDF
    mass: float
    colour: tuple[float, float, float, float] = (0.7, 0.7, 0.7, 1.0)
    urdf: str = ""
    extents: tuple[float, float, float] = (0.0, 0.0, 0.0)   # a URDF's half extents about its origin (measured)

    @property
    def half_extents(self) -> tuple[float, float, float]:
        """Half the object's size along its own x, y and z axes."""
        if self.shape == "box":
            return tuple(self.size)
        if self.shape == "cylinder":
            return (self.size[0], self.size[0], self.size[1] / 2)
        if self.shape == "sphere":
            return (self.size[0],) * 3
        if self.shape == "dish":
            return (self.size[0], self.size[0], self.size[1] / 2)
        return self.extents


OBJECT_MODELS: dict[str, ObjectModel] = {
    "knife": ObjectModel("box", (0.10, 0.010, 0.015), 0.08, (0.75, 0.75, 0.80, 1)),
    "fork": ObjectModel("box", (0.085, 0.011, 0.012), 0.05, (0.55, 0.65, 0.85, 1)),
    "fork2": ObjectModel("box", (0.085, 0.011, 0.012), 0.05, (0.45, 0.55, 0.90, 1)),
    "spoon": ObjectModel("box", (0.080, 0.013, 0.012), 0.05, (0.85, 0.80, 0.55, 1)),
    "plate": ObjectModel("dish", (0.12, 0.022), 0.25, (0.95, 0.95, 0.92, 1)),
    "cup": ObjectModel("cylinder", (0.03, 0.09), 0.08, (0.20, 0.45, 0.90, 1)),
    # the mug's handle sticks out along its y axis
    "mug": ObjectModel("urdf", (0.75,), 0.15, urdf="objects/mug.urdf", extents=(0.034, 0.049, 0.041)),
    "ball": ObjectModel("sphere", (0.035,), 0.06, (0.95, 0.35, 0.10, 1)),
    "trash_bin": ObjectModel("urdf", (0.4,), 0.0, urdf="tray/traybox.urdf"),
    # leftovers on a plate: small, flat, so they stay put on a plate carried level
    "bread": ObjectModel("box", (0.022, 0.016, 0.008), 0.015, (0.85, 0.65, 0.35, 1)),
    "cheese": ObjectModel("box", (0.014, 0.014, 0.008), 0.012, (0.98, 0.85, 0.30, 1)),
    "carrot": ObjectModel("cylinder", (0.012, 0.012), 0.008, (0.95, 0.45, 0.10, 1)),
}


@dataclass(frozen=True)
class Person:
    """A person in the scene: a static body, the point of the hand, and how far the hand reaches."""

    name: str
    body: int
    position: tuple[float, float]
    hand: tuple[float, float, float]
    reach: float = PERSON_REACH
    hand_link: int = 1


def over_table(x: float, y: float, margin: float = 0.0) -> bool:
    return abs(x) <= TABLE_HALF[0] - margin and abs(y) <= TABLE_HALF[1] - margin


def clamp_to_table(x: float, y: float, margin: float) -> tuple[float, float]:
    hx, hy = TABLE_HALF[0] - margin, TABLE_HALF[1] - margin
    return min(max(x, -hx), hx), min(max(y, -hy), hy)


class Kitchen:
    """The bodies of one built scene: ``table``, ``objects`` (name → body id), ``people`` (name → Person)."""

    def __init__(self, physics: Physics, spec: SceneSpec):
        self.spec = spec
        c = self.client = physics.client
        self.floor = c.loadURDF("plane.urdf", [0, 0, 0], useFixedBase=True)
        self.table = c.loadURDF("table/table.urdf", [0, 0, 0], useFixedBase=True)
        self.objects: dict[str, int] = {}
        for name, pose in spec.objects:
            self.objects[name] = self._build_object(OBJECT_MODELS[name], pose)
        self.people: dict[str, Person] = {}
        for i, (name, place) in enumerate(spec.people):
            self.people[name] = self._build_person(name, place, _PERSON_COLOURS[i % len(_PERSON_COLOURS)])
        self.undetectable = spec.undetectable
        self.person_grips: dict[str, tuple[str, int]] = {}   # object -> (person, constraint)

    def rest(self, physics: Physics) -> None:
        """Put the objects to sleep as they lie once the scene has settled, rather than after Bullet's two
        seconds at rest. Bullet wakes a body again in the step after it was first put to sleep on a
        contact; asked once more after that step, it sleeps (measured: tests/sim/test_world.py)."""
        c = self.client
        for _ in range(2):
            for body in self.objects.values():
                c.changeDynamics(body, -1, activationState=pybullet.ACTIVATION_STATE_SLEEP)
            physics.step(1)

    # --- building -----------------------------------------------------------------------------------

    def _build_object(self, model: ObjectModel, pose: tuple[float, float, float]) -> int:
        c = self.client
        x, y, yaw = pose
        ground = self._ground(x, y)
        orn = c.getQuaternionFromEuler([0, 0, yaw])
        if model.shape == "urdf":
            body = c.loadURDF(model.urdf, [x, y, ground + 0.5], orn, globalScaling=model.size[0],
                              useFixedBase=model.mass == 0.0)
            bottom = c.getAABB(body)[0][2]
            c.resetBasePositionAndOrientation(body, [x, y, ground + 0.5 - bottom + ground + 0.001], orn)
            if model.mass > 0:
                c.changeDynamics(body, -1, mass=model.mass, activationState=SLEEPS)
            return body
        if model.shape == "box":
            col = c.createCollisionShape(pybullet.GEOM_BOX, halfExtents=model.size)
            vis = c.createVisualShape(pybullet.GEOM_BOX, halfExtents=model.size, rgbaColor=model.colour)
            half_height = model.size[2]
        elif model.shape == "dish":
            col, vis = dish_shapes(c, model.size[0], model.size[1], model.colour)
            half_height = 0.0   # the dish's origin is the bottom of its base
        elif model.shape == "cylinder":
            radius, height = model.size
            col = c.createCollisionShape(pybullet.GEOM_CYLINDER, radius=radius, height=height)
            vis = c.createVisualShape(pybullet.GEOM_CYLINDER, radius=radius, length=height, rgbaColor=model.colour)
            half_height = height / 2
        else:
            col = c.createCollisionShape(pybullet.GEOM_SPHERE, radius=model.size[0])
            vis = c.createVisualShape(pybullet.GEOM_SPHERE, radius=model.size[0], rgbaColor=model.colour)
            half_height = model.size[0]
        body = c.createMultiBody(model.mass, col, vis, [x, y, ground + half_height + 0.0005], orn)
        c.changeDynamics(body, -1, lateralFriction=0.9, rollingFriction=0.002, spinningFriction=0.002,
                         activationState=SLEEPS)
        return body

    def _ground(self, x: float, y: float) -> float:
        """The height things stand at at (x, y): the top of what is already there (built earlier, in the
        scene's order: an object placed over the plate rests on the plate), else the table's or the floor's."""
        ground = TABLE_TOP if over_table(x, y) else 0.0
        c = self.client
        for body in self.objects.values():
            (lx, ly, _), (hx, hy, hz) = c.getAABB(body)
            if lx <= x <= hx and ly <= y <= hy:
                ground = max(ground, hz)
        return ground

    def _build_person(self, name: str, place: tuple[float, float], colour) -> Person:
        c = self.client
        x, y = place
        fx, fy = self._facing(x, y)
        torso_z = 0.85
        col = c.createCollisionShape(pybullet.GEOM_CAPSULE, radius=0.16, height=0.9)
        vis = c.createVisualShape(pybullet.GEOM_CAPSULE, radius=0.16, length=0.9, rgbaColor=colour)
        head_col = c.createCollisionShape(pybullet.GEOM_SPHERE, radius=0.11)
        head_vis = c.createVisualShape(pybullet.GEOM_SPHERE, radius=0.11, rgbaColor=(0.95, 0.8, 0.65, 1))
        hand_vis = c.createVisualShape(pybullet.GEOM_SPHERE, radius=0.04, rgbaColor=(0.95, 0.8, 0.65, 1))
        hand = (x + HAND_OUT * fx, y + HAND_OUT * fy, HAND_HEIGHT)
        body = c.createMultiBody(
            0.0, col, vis, [x, y, torso_z], [0, 0, 0, 1],
            linkMasses=[0.0, 0.0], linkCollisionShapeIndices=[head_col, -1],
            linkVisualShapeIndices=[head_vis, hand_vis],
            linkPositions=[[0, 0, 0.72], [hand[0] - x, hand[1] - y, HAND_HEIGHT - torso_z]],
            linkOrientations=[[0, 0, 0, 1]] * 2, linkInertialFramePositions=[[0, 0, 0]] * 2,
            linkInertialFrameOrientations=[[0, 0, 0, 1]] * 2, linkParentIndices=[0, 0],
            linkJointTypes=[pybullet.JOINT_FIXED] * 2, linkJointAxis=[[0, 0, 1]] * 2)
        return Person(name, body, (x, y), hand, PERSON_REACH, hand_link=1)

    @staticmethod
    def _facing(x: float, y: float) -> tuple[float, float]:
        """Unit vector from a person toward the nearest point of the table (its centre if inside it)."""
        nx, ny = clamp_to_table(x, y, 0.0)
        dx, dy = nx - x, ny - y
        d = math.hypot(dx, dy)
        if d < 1e-6:
            dx, dy, d = -x, -y, math.hypot(x, y) or 1.0
        return dx / d, dy / d

    # --- reading ------------------------------------------------------------------------------------

    def body_of(self, name: str) -> int | None:
        """The body id of an object, or of the table; None for a name not in the scene."""
        if name == "table":
            return self.table
        return self.objects.get(name)

    def person_holding(self, obj: str) -> str | None:
        """The person whose hand holds ``obj``, if any."""
        grip = self.person_grips.get(obj)
        return grip[0] if grip else None

    def position(self, name: str) -> tuple[float, float, float]:
        return tuple(self.client.getBasePositionAndOrientation(self.objects[name])[0])

    def pose(self, name: str):
        return self.client.getBasePositionAndOrientation(self.objects[name])
