"""The table-setting arm ("kinova"): the Panda arm standing in for a Kinova Gen 3, with the primitives of
the paper's user-study tasks, setting the table and clearing the plate.

On top of the arm's primitives it puts a held object beside another (``placeLeftOf``, ``placeRightOf``:
at the first free spot past the other's edge, see :mod:`minidiarc.sim.relations`), takes objects off
another (``takeOff``, also a group such as the cutlery, each member put down on the table beside it), and
tips a held container out over another (``tipInto``: carried level over it, rolled over sideways until
what is on it slides out, turned back and brought back over where it was taken from). Whatever lands where
is the physics' doing; each primitive's outcome is read back from the world afterwards.
"""

from __future__ import annotations

import math

from minidiarc.agent.terms import Const, pred
from minidiarc.sim.arm import EE_LINK, ArmBody
from minidiarc.sim.kitchen import TABLE_TOP, over_table
from minidiarc.sim.outcome import Outcome
from minidiarc.sim.relations import beside, free_spot, inside, members
from minidiarc.sim.truth import resting_on

TIP_ANGLE = math.radians(135)   # how far a container is turned to empty it
TIP_STEPS = 60                  # orientation waypoints while turning
TURN_STEPS = 6                  # simulation steps per waypoint: turned slowly, nothing is flung
TIP_HOLD = 360                  # simulation steps held turned, for what is on it to slide out and fall
TIP_ABOVE = 0.16                # the container's middle is this far above the target's top while tipping
TIP_LEAD = 0.045                # ... and this far uphill of the target's middle
CARRY_STEPS = 8                 # simulation steps per 1 cm waypoint with a container held level (gentle)
CLEAR_SPOT = (0.30, 0.0)        # (forward, left) of the shoulder where the empty hand waits
CLEAR_BELOW_SHOULDER = 0.05     # ... this far below the shoulder
RELATION = {"left": "left_of", "right": "right_of"}


class KinovaBody(ArmBody):
    """The arm with the table-setting primitives; holds at most one object, a plate by its rim."""

    KIND = "kinova_arm"
    PRIMITIVES = {**ArmBody.PRIMITIVES, "placeLeftOf": 3, "placeRightOf": 3, "takeOff": 3, "tipInto": 3}

    def __init__(self, physics, kitchen, base):
        super().__init__(physics, kitchen, base)
        self._taken_from: tuple[float, float] | None = None   # where the held object was picked up
        self.handlers.update({"placeLeftOf": self.place_left_of, "placeRightOf": self.place_right_of,
                              "takeOff": self.take_off, "tipInto": self.tip_into})

    # --- grasping: a plate by its rim ---------------------------------------------------------------

    def grasp(self, obj: Const) -> Outcome:
        name = obj.name
        if self.held is None and name in self.kitchen.objects:
            self._taken_from = self.kitchen.position(name)[:2]
        return super().grasp(obj)

    # --- putting a held object beside another -------------------------------------------------------

    def place_left_of(self, obj: Const, ref: Const) -> Outcome:
        return self._place_beside(obj.name, ref.name, "left")

    def place_right_of(self, obj: Const, ref: Const) -> Outcome:
        return self._place_beside(obj.name, ref.name, "right")

    def _place_beside(self, name: str, where: str, side: str) -> Outcome:
        cannot = self._holding_and_seeing(name, where)
        if cannot is not None:
            return cannot
        c = self.client
        body, ref = self.kitchen.objects[name], self.kitchen.objects[where]
        spot = free_spot(c, self.kitchen, body, ref, side, self.yaw, self._taken_from)
        if spot is None or not over_table(spot[0], spot[1], 0.03):
            return Outcome.failure(pred("not", pred(RELATION[side], name, where)),
                                   f"there is no room {side} of the {where}")
        self._put_down_at(name, spot, TABLE_TOP)
        if not beside(c, body, ref, side, self.yaw):
            return Outcome.failure(pred("not", pred(RELATION[side], name, where)),
                                   f"the {name} did not stay {side} of the {where}")
        return Outcome.success(f"put the {name} {side} of the {where}")

    def _holding_and_seeing(self, name: str, where: str) -> Outcome | None:
        """Why a step on the held ``name`` toward ``where`` cannot start, or None when it can."""
        if self.held != name:
            return Outcome.failure(pred("not", pred("holding", "self", name)), f"I am not holding the {name}")
        if where == name or where not in self.kitchen.objects or not self._sees(where):
            return Outcome.failure(pred("not", pred("see", "self", where)), f"I cannot see the {where}")
        return None

    def _put_down_at(self, name: str, spot: tuple[float, float], floor: float) -> None:
        """The arm's put-down, then the hand out of the way (:meth:`_stand_clear`)."""
        super()._put_down_at(name, spot, floor)
        self._stand_clear()

    def _stand_clear(self) -> None:
        """Lift the empty hand up and back, over the near edge of the table: out of the way of what was
        set down (and of the camera), and the same start for the next grasp."""
        ee = self.ee_position()
        self._move_ee((ee[0], ee[1], max(ee[2], self.shoulder[2] - CLEAR_BELOW_SHOULDER)))
        f, l = CLEAR_SPOT
        cy, sy = math.cos(self.yaw), math.sin(self.yaw)
        sx, sy0, sz = self.shoulder
        self._move_ee(self._clip((sx + f * cy - l * sy, sy0 + f * sy + l * cy, sz - CLEAR_BELOW_SHOULDER)))

    # --- taking things off another ------------------------------------------------------------------

    def take_off(self, obj: Const, source: Const) -> Outcome:
        name, where = obj.name, source.name
        things = [m for m in members(self.kitchen, name) if self._sees(m)]
        if not things:
            return Outcome.failure(pred("not", pred("see", "self", name)), f"I cannot see the {name}")
        if where not in self.kitchen.objects and where != "table":
            return Outcome.failure(pred("not", pred("see", "self", where)), f"I cannot see the {where}")
        if self.held is not None:
            return Outcome.failure(pred("holding", "self", self.held),
                                   f"my hand is not free: I am holding the {self.held}")
        c, src = self.client, self.kitchen.body_of(where)
        moved = []
        for thing in things:
            if not resting_on(c, self.kitchen.objects[thing], src):
                continue
            got = super().grasp(Const(thing))
            if not got.ok:
                return got
            for side in ("right", "left"):
                spot = free_spot(c, self.kitchen, self.kitchen.objects[thing], src, side, self.yaw)
                if spot is not None and over_table(spot[0], spot[1], 0.03):
                    break
            else:
                return Outcome.failure(pred("on", thing, where), f"there is no room to put the {thing} down")
            self._put_down_at(thing, spot, TABLE_TOP)
            if resting_on(c, self.kitchen.objects[thing], src):
                return Outcome.failure(pred("on", thing, where), f"the {thing} is still on the {where}")
            moved.append(thing)
        if not moved:
            return Outcome.success(f"nothing of the {name} was on the {where}")
        return Outcome.success(f"took the {' and the '.join(moved)} off the {where}")

    # --- tipping a held container out over another --------------------------------------------------

    def tip_into(self, obj: Const, target: Const) -> Outcome:
        name, where = obj.name, target.name
        cannot = self._holding_and_seeing(name, where)
        if cannot is not None:
            return cannot
        c = self.client
        held, dest = self.kitchen.objects[name], self.kitchen.objects[where]
        ee = self.ee_position()
        cx, cy, _ = self.kitchen.position(name)
        dx, dy = cx - ee[0], cy - ee[1]         # from the grip to the container's middle: it rolls about this line
        d = math.hypot(dx, dy) or 1.0
        ux, uy = dx / d, dy / d
        (bx, by, _), top = c.getBasePositionAndOrientation(dest)[0], c.getAABB(dest)[1][2]
        # rolled over sideways about its own middle (things lying along the arm slide off across, and
        # fit the target as they lay), held a little uphill of the target's middle: what slides out
        # leaves over the low rim, which moves from downhill of the middle to under it as it turns
        downhill = (uy, -ux)
        pivot = (bx - TIP_LEAD * downhill[0], by - TIP_LEAD * downhill[1], top + TIP_ABOVE)
        arm = (ee[0] - cx, ee[1] - cy, ee[2] - self.kitchen.position(name)[2])   # grip from the middle
        over = (pivot[0] + arm[0], pivot[1] + arm[1], pivot[2] + arm[2])
        self._carry((ee[0], ee[1], max(ee[2], over[2])))
        self._carry(over)
        level = self._orientation()
        axis = (ux, uy, 0.0)                    # turning about it by a positive angle lowers the downhill side
        angles = [TIP_ANGLE * k / TIP_STEPS for k in range(1, TIP_STEPS + 1)]
        for a in angles + [TIP_ANGLE] * (TIP_HOLD // TURN_STEPS) + angles[::-1][1:] + [0.0]:
            turn = c.getQuaternionFromAxisAngle(axis, a)
            grip, _ = c.multiplyTransforms((0, 0, 0), turn, arm, (0, 0, 0, 1))
            _, orientation = c.multiplyTransforms((0, 0, 0), turn, (0, 0, 0), level)
            self._hold_pose(tuple(p + g for p, g in zip(pivot, grip)), orientation, TURN_STEPS)
        self._hold_pose(over, level, 60)
        if self._taken_from is not None:
            tx, ty = self._taken_from
            self._carry((tx - dx, ty - dy, over[2]))
        left = [n for n, b in self.kitchen.objects.items() if b not in (held, dest) and resting_on(c, b, held)]
        fell = [n for n, b in self.kitchen.objects.items() if b not in (held, dest) and inside(c, b, dest)]
        if left:
            return Outcome.failure(pred("on", left[0], name), f"the {' and the '.join(left)} stayed on the {name}")
        return Outcome.success(f"tipped the {name} out over the {where}" +
                               (f": the {', the '.join(fell)} fell in" if fell else ""))

    # --- motion with a container ----------------------------------------------------------------------

    def _carry(self, target) -> None:
        """A straight line at the gentle pace, the gripper pointing down."""
        start = self.ee_position()
        n = max(1, math.ceil(math.dist(start, target) / 0.01))
        orn = self._orientation()
        for k in range(1, n + 1):
            t = k / n
            self._drive(self._ik(tuple(a + (b - a) * t for a, b in zip(start, target)), orn))
            self.physics.step(CARRY_STEPS)
        self._hold_pose(target, orn, 90)

    def _hold_pose(self, position, orientation, steps: int) -> None:
        """Drive toward one pose, solved from where the arm is (no null space: any elbow will do), for
        ``steps`` steps; called again, it closes in further."""
        q = self.client.calculateInverseKinematics(
            self.arm, EE_LINK, position, orientation, maxNumIterations=40, residualThreshold=1e-5)
        self._drive(q)
        self.physics.step(steps)

    def _let_go(self) -> None:
        super()._let_go()
        self._taken_from = None
