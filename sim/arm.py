"""The arm robot's body ("pr2"): a Franka Panda at the table edge, and the primitives it performs.

Motion is Cartesian and bounded: the gripper (link 11, ``panda_grasptarget``, pointing down with Euler
``[pi, 0, yaw]``) follows a straight line in 1 cm waypoints, each solved exactly (:mod:`minidiarc.sim.
kinematics`) and tracked by position control through physics, as far as the arm can follow it. A grasp
comes down onto the object on a posture chosen where the hand must end (:meth:`ArmBody._descent`), closes
the fingers — across an object's middle where it is narrowest, or across a dish's rim wall, one finger
inside and one outside — checks that *both* touch the object, and only then fixes the object to the hand
(see :mod:`minidiarc.sim.grip`). Where the hand can get down to is what the world calls within the
robot's reach (:meth:`ArmBody.within_reach`). Directions are in the robot's
frame (``forward`` is where its base faces). Failures are :class:`Outcome` values whose reason is the
formula that did not hold (``not(within_reach(knife,self))``).
"""

from __future__ import annotations

import math

from minidiarc.agent.terms import Compound, Const, pred
from minidiarc.agent.vocabulary import SELF
from minidiarc.sim.grip import attach, detach, settle
from minidiarc.sim.contact import resting_on
from minidiarc.sim.kinematics import ArmKinematics
from minidiarc.sim.kitchen import OBJECT_MODELS, TABLE_TOP, Kitchen, clamp_to_table, over_table
from minidiarc.sim.outcome import Outcome
from minidiarc.sim.physics import Physics
from minidiarc.sim.tableware import BASE_THICKNESS, RIM_THICKNESS, rim_points
from minidiarc.sim.bullet import pybullet

ARM_JOINTS = tuple(range(7))
FINGERS = (9, 10)
HAND_LINK = 8            # panda_hand: the link objects are fixed to
EE_LINK = 11             # panda_grasptarget: the IK target
FINGER_OPEN = 0.04
PRESHAPE_MARGIN = 0.011  # coming down on an object, each finger is this much clear of its side
FINGERTIP_BELOW = 0.011  # the fingertips reach this far below the grasp target (measured)
PALM_ABOVE = 0.030       # the palm is this far above it, less a margin
LOWER = [-2.9671, -1.8326, -2.9671, -3.1416, -2.9671, -0.0873, -2.9671, 0.0, 0.0]
UPPER = [2.9671, 1.8326, 2.9671, 0.0, 2.9671, 3.8223, 2.9671, 0.04, 0.04]

REST = [0.0, -0.5, 0.0, -2.2, 0.0, 1.7, 0.785, FINGER_OPEN, FINGER_OPEN]
SHOULDER_HEIGHT = 0.333  # joint 2 above the base
REACH = 0.82             # the robot can grasp what is this close to its shoulder ...
INNER_REACH = 0.27       # ... and no nearer its base's axis (horizontally): nearer, the arm cannot bring the
#                          gripper down to the table pointing down (joint 4 would fold past its limit; measured)
MAX_EE_RADIUS = 0.80     # Cartesian targets are kept this close to the shoulder ...
MIN_EE_RADIUS = 0.30     # ... and this far from the base axis (horizontally): what is put down stays in reach
MAX_EE_HEIGHT = 0.70     # ... and this high above the base
BASE_CLEARANCE = 0.17    # ... and a held object's footprint this far from the base's axis (the base's size)
HANDOVER_ABOVE_SHOULDER = 0.15  # moving toward someone, the gripper is at most this far above the shoulder
SET_DOWN_MARGIN = 0.10   # after a failed task, what is held is set down at least this far inside the table's edge
ALREADY_THERE = 0.03     # ... and an object this near (horizontally) the point it goes to is there already
#: (joint 2, joint 4, joint 6) of postures tried, turned toward the object, for reaching down to it: the
#: rest posture, leaning out, and folded with the wrist bent back (low and near the base)
POSTURES = ((-0.5, -2.2, 1.7), (0.3, -2.2, 1.7), (-0.5, -2.8, 3.0), (0.3, -2.8, 3.0), (-0.5, -2.9, 2.2),
            (0.3, -2.9, 2.2))
CLOSING_CANDIDATES = 36  # directions (in half a turn) tried for closing the fingers across an object
STEP_LENGTH = 0.01       # metres per waypoint
LINE_SLACK = 0.004       # a line is followed while each waypoint's posture puts the hand this close to it ...
LINE_TURN_SLACK = 0.05   # ... turned at most this far (radians) from the way it should point
STEPS_PER_WAYPOINT = 4
ARM_FORCE = 240.0
FINGER_FORCE = 40.0

#: unit displacement (forward, left, up) in the robot's frame, and its length, per named direction
DIRECTIONS = {"up": ((0, 0, 1), 0.20), "down": ((0, 0, -1), 0.15), "forward": ((1, 0, 0), 0.25),
              "left": ((0, 1, 0), 0.20), "right": ((0, -1, 0), 0.20)}


class ArmBody:
    """A Panda arm standing on the table top at ``base = (x, y, yaw)``; holds at most one object."""

    KIND = "panda_arm"
    PRIMITIVES = {"findObj": 2, "graspObj": 2, "moveObj": 3, "releaseObj": 2, "placeOn": 3, "locate": 2}
    BODYPARTS: tuple[str, ...] = ()

    def __init__(self, physics: Physics, kitchen: Kitchen, base: tuple[float, float, float]):
        self.physics, self.kitchen = physics, kitchen
        c = self.client = physics.client
        bx, by, self.yaw = base
        self.base = (bx, by, TABLE_TOP)
        self.arm = c.loadURDF("franka_panda/panda.urdf", list(self.base), c.getQuaternionFromEuler([0, 0, self.yaw]),
                              useFixedBase=True)
        for j, q in zip(ARM_JOINTS + FINGERS, REST[:7] + REST[7:]):
            c.resetJointState(self.arm, j, q)
        self._drive(REST)
        self._drive_fingers(FINGER_OPEN)
        self.kinematics = ArmKinematics(c, self.arm, EE_LINK, ARM_JOINTS + FINGERS, LOWER, UPPER, REST)
        self.grip_yaw = 0.0       # the gripper's yaw relative to the robot's frame
        self.held: str | None = None
        self._grip: int | None = None
        self.handlers = {"findObj": self.find, "graspObj": self.grasp, "moveObj": self.move,
                         "releaseObj": self.release, "placeOn": self.place_on, "locate": self.locate}

    # --- facts --------------------------------------------------------------------------------------

    @property
    def shoulder(self) -> tuple[float, float, float]:
        return (self.base[0], self.base[1], self.base[2] + SHOULDER_HEIGHT)

    def within_reach(self, name: str) -> bool:
        """The hand can take the object ``name`` where it is: a dish at some side of its rim, anything
        else at its middle."""
        model = OBJECT_MODELS.get(name)
        if model is not None and model.shape == "dish":
            return any(self.reaches(p) for p in rim_points(self.client, self.kitchen.objects[name], model.size[0]))
        return self.reaches(self.kitchen.position(name))

    def reaches(self, where) -> bool:
        """The hand can take what is at ``where``: within :data:`REACH` of the shoulder, and no nearer the
        base's axis than :data:`INNER_REACH`."""
        return (math.dist(where, self.shoulder) <= REACH
                and math.hypot(where[0] - self.base[0], where[1] - self.base[1]) >= INNER_REACH)

    def holding(self, obj: str) -> bool:
        return self.held == obj

    def raised(self, part: str) -> bool:
        return False

    def crouching(self) -> bool:
        return False

    def standing(self) -> bool:
        return True

    def ee_position(self) -> tuple[float, float, float]:
        return tuple(self.client.getLinkState(self.arm, EE_LINK, computeForwardKinematics=True)[4])

    def link_poses(self) -> dict[str, tuple]:
        c = self.client
        out = {"arm/base": c.getBasePositionAndOrientation(self.arm)}
        for j in range(c.getNumJoints(self.arm)):
            s = c.getLinkState(self.arm, j, computeForwardKinematics=True)
            out[f"arm/link{j}"] = (s[4], s[5])
        return out

    # --- primitives ---------------------------------------------------------------------------------

    def perform(self, functor: str, args: tuple) -> Outcome:
        return self.handlers[functor](*args[1:])

    def find(self, obj: Const) -> Outcome:
        name = obj.name
        if not self._sees(name):
            return Outcome.failure(pred("not", pred("see", "self", name)), f"I cannot see the {name}")
        x, y, z = self.kitchen.position(name)
        return Outcome.success(f"found the {name} at ({x:.2f}, {y:.2f}, {z:.2f})")

    def locate(self, who: Const) -> Outcome:
        name = who.name
        person = self.kitchen.people.get(name)
        if person is None:
            if name in self.kitchen.objects:
                return self.find(who)
            return Outcome.failure(pred("not", pred("see", "self", name)), f"I cannot see {name}")
        x, y = person.position
        return Outcome.success(f"{name} is at ({x:.2f}, {y:.2f})")

    def grasp(self, obj: Const) -> Outcome:
        """Close the hand on ``obj``: a dish by its rim (one finger inside, one outside), anything else
        across its middle."""
        name = obj.name
        model = OBJECT_MODELS.get(name)
        if model is not None and model.shape == "dish" and self.held is None and self._sees(name) \
                and self.kitchen.person_holding(name) is None:
            return self._grasp_rim(name, model.size[0])
        if not self._sees(name):
            return Outcome.failure(pred("not", pred("see", "self", name)), f"I cannot see the {name}")
        if self.held == name:
            return Outcome.success(f"already holding the {name}")
        if self.held is not None:
            return Outcome.failure(pred("holding", "self", self.held),
                                   f"my hand is not free: I am holding the {self.held}")
        other = self.kitchen.person_holding(name)
        if other is not None:
            return Outcome.failure(pred("holding", other, name), f"{other} is holding the {name}")
        body = self.kitchen.objects[name]
        if not self.within_reach(name):
            return Outcome.failure(pred("not", pred("within_reach", name, SELF)), f"the {name} is out of my reach")
        c = self.client
        pos, orn = c.getBasePositionAndOrientation(body)
        lo, hi = c.getAABB(body)
        across, width = _closing_angle(c, orn, model)
        yaw = _half_turn(across - math.pi / 2 - self.yaw)
        ground = TABLE_TOP if over_table(pos[0], pos[1]) else 0.0
        # fingertips a little below the object's centre, clear of the table, and the palm above its top
        grasp_z = max(pos[2] - 0.008, ground + 0.004) + FINGERTIP_BELOW
        grasp_z = max(grasp_z, hi[2] - PALM_ABOVE)
        self._open(width / 2 + PRESHAPE_MARGIN if model is not None else FINGER_OPEN)
        self.grip_yaw = yaw
        above = (pos[0], pos[1], max(hi[2] + 0.12, self.ee_position()[2] - 0.1))
        low = (pos[0], pos[1], grasp_z)
        self._reach_down(above, low, self._descent(above, low))
        return self._close_on(name, body, above)

    def _grasp_rim(self, name: str, radius: float) -> Outcome:
        c = self.client
        body = self.kitchen.objects[name]
        # the side of the rim nearest the shoulder that the hand gets down to
        rims = sorted((p for p in rim_points(c, body, radius) if self.reaches(p)),
                      key=lambda p: math.dist(p, self.shoulder))
        if not rims:
            return Outcome.failure(pred("not", pred("within_reach", name, "self")), f"the {name} is out of my reach")
        px, py, _ = self.kitchen.position(name)
        ee_z = self.ee_position()[2]
        self._open(RIM_THICKNESS / 2 + PRESHAPE_MARGIN)
        tries = []
        for rx, ry, rz in rims:
            # fingers close across the wall, along the line from the plate's centre to the rim
            grip = _half_turn(math.atan2(ry - py, rx - px) + math.pi / 2 - self.yaw)
            low = (rx, ry, rz + BASE_THICKNESS + 0.002 + FINGERTIP_BELOW)   # fingertips just over the base
            tries.append((grip, (rx, ry, max(low[2] + 0.12, ee_z - 0.1)), low))
        for grip, above, low in tries:
            self.grip_yaw = grip
            path = self._descent(above, low)
            if path is not None:
                break
        else:                   # no side to reach down to exactly: the nearest, along the line
            self.grip_yaw, above, low = tries[0]
        self._reach_down(above, low, path)
        return self._close_on(name, body, above)

    def _close_on(self, name: str, body: int, above) -> Outcome:
        """Close the fingers; hold the object only if both touch it, else open and go back ``above``."""
        c = self.client
        self._drive_fingers(0.0)
        self.physics.step(60)
        touching = [bool(c.getContactPoints(self.arm, body, f, -1)) for f in FINGERS]
        gap = sum(c.getJointState(self.arm, f)[0] for f in FINGERS)
        if not all(touching) or gap < 0.004:  # shut fingers touching it only from above hold nothing
            self._open()
            self._move_ee(above)
            return Outcome.failure(pred("not", pred("holding", "self", name)),
                                   f"I closed my gripper on the {name} but could not hold it")
        self._grip = attach(c, self.arm, HAND_LINK, body)
        self.held = name
        ee = self.ee_position()
        self._move_ee((ee[0], ee[1], ee[2] + 0.03))
        return Outcome.success(f"grasped the {name}")

    def move(self, obj: Const, direction) -> Outcome:
        name = obj.name
        if self.held != name:
            return Outcome.failure(pred("not", pred("holding", "self", name)), f"I am not holding the {name}")
        ee = self.ee_position()
        there = False
        if type(direction) is Const and direction.name in DIRECTIONS:
            (f, l, u), length = DIRECTIONS[direction.name]
            cy, sy = math.cos(self.yaw), math.sin(self.yaw)
            target = (ee[0] + length * (f * cy - l * sy), ee[1] + length * (f * sy + l * cy), ee[2] + length * u)
            what = direction.name
        elif type(direction) is Compound and direction.functor == "toward" and len(direction.args) == 1 \
                and type(direction.args[0]) is Const:
            who = direction.args[0].name
            if who == "self":
                goal = self.base[:2]
            elif who in self.kitchen.people:
                goal = self.kitchen.people[who].hand[:2]
            elif who != name and self._sees(who):
                goal = self.kitchen.position(who)[:2]
            else:
                return Outcome.failure(pred("not", pred("see", "self", who)), f"I cannot see {who}")
            obj_xy = self.kitchen.position(name)[:2]
            goal = clamp_to_table(goal[0], goal[1], 0.08)  # stay over the table: let go, and it lands there
            # a hand-over happens at a comfortable height: coming down from high up keeps the
            # target inside the arm's (spherical) workspace, so a second "up" does not strand it
            z = min(ee[2], self.shoulder[2] + HANDOVER_ABOVE_SHOULDER)
            target = (ee[0] + goal[0] - obj_xy[0], ee[1] + goal[1] - obj_xy[1], z)
            what = f"toward {who}"
            there = math.dist(obj_xy, goal) < ALREADY_THERE
        else:
            return Outcome.failure(pred("not", Compound("capable", (SELF, Compound("moveObj", (SELF, obj, direction))))),
                                   f"I do not know the direction {direction}")
        target = self._clip(target, name)
        before = self.kitchen.position(name)
        if math.dist(target, ee) >= 0.02:
            self._move_ee(target)
        moved = math.dist(before, self.kitchen.position(name))
        if moved >= 0.02:
            return Outcome.success(f"moved the {name} {what} by {moved:.2f} m")
        if there:               # asked again where it was done: it is where it was to go
            return Outcome.success(f"the {name} is already {what}")
        return Outcome.failure(pred("not", Compound("reachable", (SELF, direction))),
                               f"I cannot move the {name} any farther {what}")

    def release(self, obj: Const) -> Outcome:
        name = obj.name
        if self.held != name:
            return Outcome.failure(pred("not", pred("holding", "self", name)), f"I am not holding the {name}")
        self._let_go()
        return Outcome.success(f"released the {name}")

    def place_on(self, obj: Const, target: Const) -> Outcome:
        name, where = obj.name, target.name
        if self.held != name:
            return Outcome.failure(pred("not", pred("holding", "self", name)), f"I am not holding the {name}")
        if where == name or self.kitchen.body_of(where) is None or (where != "table" and not self._sees(where)):
            return Outcome.failure(pred("not", pred("see", "self", where)), f"I cannot see the {where} to put it on")
        c = self.client
        body = self.kitchen.objects[name]
        ee = self.ee_position()
        held_pos = self.kitchen.position(name)
        hold_dz = ee[2] - c.getAABB(body)[0][2]
        if where == "table":
            tx, ty = clamp_to_table(held_pos[0], held_pos[1], 0.1)
            top = TABLE_TOP
        else:
            tb = self.kitchen.body_of(where)
            tx, ty = c.getBasePositionAndOrientation(tb)[0][:2]
            top = c.getAABB(tb)[1][2]
        dx, dy = ee[0] - held_pos[0], ee[1] - held_pos[1]
        safe = max(ee[2], top + hold_dz + 0.10)
        self._move_ee(self._clip((ee[0], ee[1], safe), name))
        self._move_ee(self._clip((tx + dx, ty + dy, safe), name))
        self._move_ee(self._clip((tx + dx, ty + dy, top + hold_dz + 0.015), name, floor=top))
        self._let_go()
        if not resting_on(self.client, body, self.kitchen.body_of(where)):
            return Outcome.failure(pred("not", pred("on", name, where)), f"the {name} did not stay on the {where}")
        return Outcome.success(f"put the {name} on the {where}")

    # --- after a failed task -------------------------------------------------------------------------

    def secure(self) -> dict:
        """Make the body safe after a failed task: what the hand holds is set down on what is under it
        (brought back over the table first), not left hanging in the air. Returns what was put down on
        what (``put_down``: ``{object, on}`` or None) and what the hand still holds (``holding``)."""
        name = self.held
        if name is None:
            return {"put_down": None, "holding": []}
        x, y, _ = self.kitchen.position(name)
        spot = clamp_to_table(x, y, SET_DOWN_MARGIN)
        self._put_down_at(name, spot, self._surface_under(name, spot))
        if self.held is not None:
            return {"put_down": None, "holding": [self.held]}
        return {"put_down": {"object": name, "on": self._lying_on(name)}, "holding": []}

    def _surface_under(self, name: str, spot: tuple[float, float]) -> float:
        """The height of the highest thing under the held ``name``'s footprint moved to ``spot``, else the
        table's (what rides on it goes with it and is not under it)."""
        c = self.client
        body = self.kitchen.objects[name]
        (lx, ly, _), (hx, hy, _) = c.getAABB(body)
        (ox, oy, _) = self.kitchen.position(name)
        lx, hx, ly, hy = lx - ox + spot[0], hx - ox + spot[0], ly - oy + spot[1], hy - oy + spot[1]
        top = TABLE_TOP
        for other in self.kitchen.objects.values():
            if other == body or resting_on(c, other, body):
                continue
            (ax, ay, _), (bx, by, bz) = c.getAABB(other)
            if ax < hx and lx < bx and ay < hy and ly < by:
                top = max(top, bz)
        return top

    def _lying_on(self, name: str) -> str | None:
        """What ``name`` has come to rest on: another object, the table or the floor."""
        c, k = self.client, self.kitchen
        body = k.objects[name]
        for other, b in [*k.objects.items(), ("table", k.table), ("floor", k.floor)]:
            if b != body and resting_on(c, body, b):
                return other
        return None

    def _put_down_at(self, name: str, spot: tuple[float, float], floor: float) -> None:
        """Carry the held object over ``spot`` at a safe height, lower it onto ``floor`` and let go."""
        c = self.client
        body = self.kitchen.objects[name]
        ee = self.ee_position()
        held = self.kitchen.position(name)
        hold_dz = ee[2] - c.getAABB(body)[0][2]
        dx, dy = ee[0] - held[0], ee[1] - held[1]
        safe = max(ee[2], floor + hold_dz + 0.10)
        self._move_ee(self._clip((ee[0], ee[1], safe), name))
        self._move_ee(self._clip((spot[0] + dx, spot[1] + dy, safe), name))
        self._move_ee(self._clip((spot[0] + dx, spot[1] + dy, floor + hold_dz + 0.01), name, floor=floor))
        self._let_go()

    # --- motion -------------------------------------------------------------------------------------

    def _sees(self, name: str) -> bool:
        return name in self.kitchen.objects and name not in self.kitchen.undetectable

    def _let_go(self) -> None:
        body = self.kitchen.objects[self.held]
        detach(self.client, self._grip)
        self._grip, self.held = None, None
        self._open()
        ee = self.ee_position()
        self._move_ee((ee[0], ee[1], ee[2] + 0.06))
        settle(self.physics, body)

    def _clip(self, target, held: str | None = None, floor: float | None = None):
        """Keep a gripper target inside the arm's workspace, and a held object above the table."""
        sx, sy, sz = self.shoulder
        x, y, z = target
        if held is not None:
            c = self.client
            body = self.kitchen.objects[held]
            hold_dz = self.ee_position()[2] - c.getAABB(body)[0][2]
            ground = floor if floor is not None else (TABLE_TOP if over_table(x, y) else 0.0)
            z = max(z, ground + hold_dz + 0.005)
            # and clear of the robot's own base: let go there, and it would come to rest on it
            ee, (ox, oy, _) = self.ee_position(), self.kitchen.position(held)
            model = OBJECT_MODELS.get(held)
            half = model.half_extents if model is not None else (0.0, 0.0, 0.0)
            clear = BASE_CLEARANCE + math.hypot(half[0], half[1])
            cx, cy = x + ox - ee[0] - sx, y + oy - ee[1] - sy        # the object's middle from the base's axis
            r = math.hypot(cx, cy)
            if 1e-9 < r < clear:
                x, y = x + cx * (clear / r - 1), y + cy * (clear / r - 1)
        z = min(max(z, self.base[2] + 0.02), self.base[2] + MAX_EE_HEIGHT)
        hx, hy = x - sx, y - sy
        h = math.hypot(hx, hy)
        if h < MIN_EE_RADIUS:
            scale = MIN_EE_RADIUS / max(h, 1e-9)
            hx, hy = (hx * scale, hy * scale) if h > 1e-9 else (MIN_EE_RADIUS * math.cos(self.yaw),
                                                                   MIN_EE_RADIUS * math.sin(self.yaw))
        d = math.sqrt(hx * hx + hy * hy + (z - sz) ** 2)
        if d > MAX_EE_RADIUS:
            k = MAX_EE_RADIUS / d
            hx, hy, z = hx * k, hy * k, sz + (z - sz) * k
        return (sx + hx, sy + hy, z)

    def _orientation(self):
        return self.client.getQuaternionFromEuler([math.pi, 0.0, self.yaw + self.grip_yaw])

    def _move_ee(self, target, settle_steps: int = 150) -> float:
        """Follow a straight line to ``target``, the hand turning on the way to :meth:`_orientation`, as far
        as the arm can follow it exactly (it stops where it cannot, rather than reach for a posture that
        puts the hand elsewhere); return the remaining distance to ``target`` in metres."""
        k = self.kinematics
        q = k.current()
        start, start_turn = k.pose(q)
        n = max(1, math.ceil(math.dist(start, target) / STEP_LENGTH))
        orn = self._orientation()
        reached = None
        for i in range(1, n + 1):
            t = i / n
            point = tuple(a + (b - a) * t for a, b in zip(start, target))
            turn = self.client.getQuaternionSlerp(start_turn, orn, t)
            step = k.solve(point, turn, q, passes=1, closing=2)
            if not k.reaches(step, point, turn, LINE_SLACK, LINE_TURN_SLACK):
                break
            q, reached = step, (point, turn)
            self._drive(q)
            self.physics.step(STEPS_PER_WAYPOINT)
        if reached is None:
            return math.dist(self.ee_position(), target)
        point, turn = reached
        self._drive(k.solve(point, turn, q))
        for _ in range(0, settle_steps, 10):
            if math.dist(self.ee_position(), point) < 0.003:
                break
            self.physics.step(10)
        return math.dist(self.ee_position(), target)

    def _reach_down(self, above, low, path: list | None) -> None:
        """Bring the open hand over ``above`` and straight down to ``low``: along ``path`` (a
        :meth:`_descent`), turned into its top posture over ``above`` first; with none, along the line."""
        self._move_ee(above)
        if path is None:
            self._move_ee(low)
            return
        self._move_joints(path[0])
        for q in path[1:]:
            self._drive(q)
            self.physics.step(STEPS_PER_WAYPOINT)
        for _ in range(0, 150, 10):
            if math.dist(self.ee_position(), low) < 0.003:
                break
            self.physics.step(10)

    def _descent(self, above, low) -> list | None:
        """Postures from ``above`` down to ``low`` at 1 cm, each reaching its point exactly; None when there
        is none (the grip's yaw is left as the descent needs it).

        Low and near the base only some elbow and wrist postures put the gripper down pointing down, and
        a line followed down from whatever posture the arm has may end at a joint's limit short of it. So
        the descent is solved upward from a posture that reaches ``low`` (solved from the present one, else
        from each of :data:`POSTURES` turned toward it; with the grip also turned half a turn, which holds
        the same).
        """
        k = self.kinematics
        bearing = math.atan2(low[1] - self.base[1], low[0] - self.base[0]) - self.yaw
        seeds = [k.current()] + [_posture(bearing, *p) for p in POSTURES]
        yaw = self.grip_yaw
        for grip in (yaw, yaw - math.copysign(math.pi, yaw or 1.0)):
            self.grip_yaw = grip
            orn = self._orientation()
            for seed in seeds:
                q = k.solve(low, orn, seed)
                if not k.reaches(q, low, orn):
                    continue
                path = [q]
                n = max(1, math.ceil(math.dist(low, above) / STEP_LENGTH))
                for i in range(n - 1, -1, -1):
                    point = tuple(b + (a - b) * i / n for a, b in zip(low, above))
                    q = k.solve(point, orn, q, passes=1, closing=2)
                    if not k.reaches(q, point, orn):
                        break
                    path.append(q)
                else:
                    return path[::-1]
        self.grip_yaw = yaw
        return None

    def _move_joints(self, q, most: float = 0.02) -> None:
        """Drive the arm to the posture ``q`` along a straight line in joint space (``most`` radians per
        waypoint at the joint that moves most)."""
        start = self.kinematics.current()
        n = max(1, math.ceil(max(abs(b - a) for a, b in zip(start[:7], q[:7])) / most))
        for i in range(1, n + 1):
            self._drive([a + (b - a) * i / n for a, b in zip(start, q)])
            self.physics.step(STEPS_PER_WAYPOINT)

    def _ik(self, position, orientation):
        return self.kinematics.solve(position, orientation)

    def _drive(self, q) -> None:
        self.client.setJointMotorControlArray(self.arm, ARM_JOINTS, pybullet.POSITION_CONTROL,
                                              targetPositions=list(q[:7]), forces=[ARM_FORCE] * 7)

    def _drive_fingers(self, opening: float) -> None:
        self.client.setJointMotorControlArray(self.arm, FINGERS, pybullet.POSITION_CONTROL,
                                              targetPositions=[opening, opening], forces=[FINGER_FORCE] * 2)

    def _open(self, opening: float = FINGER_OPEN) -> None:
        """Open the fingers, each ``opening`` from the middle (at most all the way): coming down on an object
        they open only as wide as it is and a little more, clear of what lies beside it."""
        self._drive_fingers(min(opening, FINGER_OPEN))
        self.physics.step(30)


def _closing_angle(client, orientation, model) -> tuple[float, float]:
    """The horizontal direction (an angle in the world) in which the object, turned as it lies, is
    narrowest across its middle, and its width that way: the fingers close along it. An upright cup is as
    narrow every way and keeps its own; a cup on its side is taken across, a mug not by its handle, a
    knife across its blade."""
    axes = client.getMatrixFromQuaternion(orientation)        # row-major: column i is the body's axis i
    half = model.half_extents if model is not None else (0.0, 0.0, 0.0)
    own = math.atan2(axes[3 + 1], axes[1])                      # the body's own y axis
    best, narrowest = own, None
    for k in range(CLOSING_CANDIDATES):
        a = own + math.pi * k / CLOSING_CANDIDATES
        d = (math.cos(a), math.sin(a))
        width = sum(abs(d[0] * axes[i] + d[1] * axes[3 + i]) * half[i] for i in range(3))
        if narrowest is None or width < narrowest - 1e-4:
            best, narrowest = a, width
    return best, 2 * narrowest


def _posture(bearing: float, shoulder: float, elbow: float, wrist: float) -> list[float]:
    """The rest posture turned to ``bearing`` at the base, with joints 2, 4 and 6 at the values given."""
    q = list(REST)
    q[0] = math.remainder(bearing, 2 * math.pi)
    q[1], q[3], q[5] = shoulder, elbow, wrist
    return q


def _half_turn(angle: float) -> float:
    """An angle folded into (-pi/2, pi/2]: a two-finger grip is the same turned half a turn."""
    angle = math.fmod(angle, math.pi)
    if angle > math.pi / 2:
        angle -= math.pi
    elif angle <= -math.pi / 2:
        angle += math.pi
    return angle
