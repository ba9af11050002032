"""Grasping from wherever an object rests within reach: the success rate per arm robot.

Two sweeps per robot, seeded. **Placed**: one object at a time (in turn each of :data:`OBJECTS`) laid on
the table at a random place within :data:`SAMPLE_RADIUS` of the shoulder, turned at random; the scene is
built and settles, and where the world then says ``within_reach(obj,self)`` the robot picks it up
(``findObj``, ``graspObj``, ``moveObj up``). Where it says not, the grasp must be refused with that
reason, the arm unmoved. **Again**: the arm is not reset between tasks: an object picked up is carried
off (up, then one or two of forward, left, right, down, toward Brad, toward itself) and let go, and picked
up again from wherever it came to rest, as long as it rests on the table within reach. A pick-up succeeds when the
object is held and off the table. The rate is the share of pick-ups that succeeded.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass

from minidiarc.agent.terms import parse_formula

from .figures import Measurement, Spec, at_least
from .runner import Context, Family

ROBOTS = ("pr2", "kinova")
OBJECTS = ("knife", "fork", "spoon", "cup", "mug", "ball", "plate")
SAMPLE_RADIUS = 0.72     # metres from the shoulder, as the person who reported the failures placed them
TABLE_MARGIN = 0.06      # ... and this far inside the table's edge
MOVES = ("forward", "left", "right", "down", "toward(brad)", "toward(self)")
LIFTED = 0.05            # metres above where it lay that count as off the table


@dataclass(frozen=True)
class Trial:
    """One pick-up (or, out of reach, one refusal) and what came of it."""

    robot: str
    obj: str
    place: tuple[float, float, float]   # x, y, yaw where it rested before the pick-up
    reachable: bool
    ok: bool
    message: str

    def __str__(self) -> str:
        x, y, yaw = self.place
        return f"{self.robot}: {self.obj} at ({x:.3f}, {y:.3f}), yaw {yaw:.2f}: {self.message}"


def rate(trials: list[Trial]) -> float:
    """The share of the reachable pick-ups that succeeded (1.0 when there were none)."""
    tried = [t for t in trials if t.reachable]
    return sum(t.ok for t in tried) / len(tried) if tried else 1.0


def _scene(obj: str, x: float, y: float, yaw: float) -> dict:
    return {"objects": {obj: [x, y, yaw]}, "people": {"brad": None}}


def _place(world, rng: random.Random) -> tuple[float, float, float]:
    from minidiarc.sim.kitchen import TABLE_TOP, over_table
    sx, sy, sz = world.body.shoulder
    while True:
        r, a = SAMPLE_RADIUS * math.sqrt(rng.random()), rng.uniform(-math.pi, math.pi)
        x, y = sx + r * math.cos(a), sy + r * math.sin(a)
        if over_table(x, y, TABLE_MARGIN) and math.dist((x, y, TABLE_TOP), (sx, sy, sz)) <= SAMPLE_RADIUS:
            return x, y, rng.uniform(-math.pi, math.pi)


def _resting(world, obj: str) -> tuple[float, float, float]:
    (x, y, _), orn = world.kitchen.pose(obj)
    return x, y, world.physics.client.getEulerFromQuaternion(orn)[2]


def resting(world, obj: str) -> bool:
    """``obj`` lies on the table, touching no part of the robot (a plate on the robot's foot rests on it)."""
    c = world.physics.client
    return world.holds(parse_formula(f"on({obj},table)")) and not c.getContactPoints(
        world.kitchen.objects[obj], world.body.arm)


def pick_up(world, obj: str) -> Trial:
    """Pick up ``obj`` where it rests, if the world says it is within reach; else check the refusal."""
    place = _resting(world, obj)
    reachable = world.holds(parse_formula(f"within_reach({obj},self)"))
    z0 = world.kitchen.position(obj)[2]
    if not reachable:
        before = world.body.ee_position()
        out = world.perform(parse_formula(f"graspObj(self,{obj})"))
        refused = not out.ok and str(out.reason) == f"not(within_reach({obj},self))"
        still = math.dist(before, world.body.ee_position()) < 0.01
        return Trial(world.robot, obj, place, False, refused and still,
                     "refused: out of reach" if refused and still else f"not refused as out of reach: {out}")
    for step in (f"findObj(self,{obj})", f"graspObj(self,{obj})", f"moveObj(self,{obj},up)"):
        out = world.perform(parse_formula(step))
        if not out.ok:
            return Trial(world.robot, obj, place, True, False, f"{step}: {out}")
    held = world.holds(parse_formula(f"holding(self,{obj})"))
    lifted = world.kitchen.position(obj)[2] - z0 > LIFTED
    return Trial(world.robot, obj, place, True, held and lifted,
                 "picked up" if held and lifted else f"held: {held}, lifted: {lifted}")


def placed(world, n: int, seed: int) -> list[Trial]:
    """``n`` placements, each in a scene built afresh with that one object."""
    rng = random.Random(f"placed-{world.robot}-{seed}")
    trials = []
    while len(trials) < n:
        obj = OBJECTS[len(trials) % len(OBJECTS)]
        world.reset(_scene(obj, *_place(world, rng)))
        if resting(world, obj):
            trials.append(pick_up(world, obj))
    return trials


def again(world, n: int, seed: int) -> list[Trial]:
    """``n`` pick-ups, each (but the first of a scene) from where the last task left the object, the arm
    as that task left it; a scene is built afresh only when the object came to rest out of reach."""
    rng = random.Random(f"again-{world.robot}-{seed}")
    trials: list[Trial] = []
    obj = None
    while len(trials) < n:
        if obj is None or not (resting(world, obj) and world.holds(parse_formula(f"within_reach({obj},self)"))):
            obj = OBJECTS[len(trials) % len(OBJECTS)]
            world.reset(_scene(obj, *_place(world, rng)))
            if not (resting(world, obj) and world.holds(parse_formula(f"within_reach({obj},self)"))):
                continue
        trial = pick_up(world, obj)
        trials.append(trial)
        if not trial.ok:
            obj = None
            continue
        for move in rng.sample(MOVES, rng.randint(1, 2)):
            world.perform(parse_formula(f"moveObj(self,{obj},{move})"))   # some go no farther: fine
        world.perform(parse_formula(f"releaseObj(self,{obj})"))
    return trials


SPECS = tuple(Spec(f"grasp.{kind}.{robot}.pct", "%", f"{robot}: objects picked up {what}",
                   targets=(at_least(99.0),), higher_is_better=True)
              for robot in ROBOTS
              for kind, what in (("placed", "from random places within reach (one object, any yaw)"),
                                 ("again", "again from where the last task left them, the arm as it left it")))


def measure(ctx: Context) -> dict:
    from minidiarc.sim.world import World
    out = {}
    for robot in ROBOTS:
        with World(robot) as world:
            for kind, sweep, size in (("placed", placed, ctx.reps(200, 40)), ("again", again, ctx.reps(60, 20))):
                trials = sweep(world, size, ctx.seed)
                tried = [t for t in trials if t.reachable]
                failed = [str(t) for t in tried if not t.ok]
                refused = [t for t in trials if not t.reachable]
                note = (f"{sum(t.ok for t in tried)} of {len(tried)} within reach"
                        + (f"; {sum(t.ok for t in refused)} of {len(refused)} out of reach refused" if refused else "")
                        + (f"; failed: {'; '.join(failed[:3])}" if failed else ""))
                out[f"grasp.{kind}.{robot}.pct"] = Measurement(100.0 * rate(trials), None, len(tried), None, note)
    return out


FAMILY = Family("grasp", "Grasping", SPECS, measure)
