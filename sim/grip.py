"""A grip: an object fixed to a hand by a pybullet constraint.

Friction alone lets objects slip (the 1 kg mug falls out of the Panda's fingers), so a hand that has
closed on an object — the robot's fingers touching it, or a person's hand near it — holds it with a
fixed constraint whose frames are the current relative pose, taken in the hand link's centre-of-mass
frame (``getLinkState()[0:2]``). Letting go removes the constraint and wakes the object; gravity does the
rest.
"""

from __future__ import annotations

from minidiarc.sim.bullet import pybullet

GRIP_FORCE = 500.0


def attach(client, holder: int, link: int, obj: int) -> int:
    """Fix ``obj`` to ``link`` of ``holder`` where it is now; return the constraint id."""
    if link < 0:
        frame_pos, frame_orn = client.getBasePositionAndOrientation(holder)
    else:
        frame_pos, frame_orn = client.getLinkState(holder, link, computeForwardKinematics=True)[0:2]
    obj_pos, obj_orn = client.getBasePositionAndOrientation(obj)
    _wake(client, obj)
    inv_pos, inv_orn = client.invertTransform(frame_pos, frame_orn)
    rel_pos, rel_orn = client.multiplyTransforms(inv_pos, inv_orn, obj_pos, obj_orn)
    cid = client.createConstraint(holder, link, obj, -1, pybullet.JOINT_FIXED, [0, 0, 0], rel_pos, [0, 0, 0],
                                  rel_orn, [0, 0, 0, 1])
    client.changeConstraint(cid, maxForce=GRIP_FORCE)
    return cid


def detach(client, constraint: int) -> None:
    obj = client.getConstraintInfo(constraint)[2]
    client.removeConstraint(constraint)
    _wake(client, obj)


def _wake(client, obj: int) -> None:
    """A resting object sleeps (:data:`~minidiarc.sim.kitchen.SLEEPS`) and a touch wakes it, but a grip
    is no touch: one held still by a person's static hand would hang in the air once let go."""
    client.changeDynamics(obj, -1, activationState=pybullet.ACTIVATION_STATE_WAKE_UP)


def settle(physics, body: int, max_steps: int = 720, chunk: int = 6) -> int:
    """Step until ``body`` has come to rest (or ``max_steps`` passed); return the steps taken."""
    c = physics.client
    calm, taken = 0, 0
    while taken < max_steps:
        physics.step(chunk)
        taken += chunk
        lin, ang = c.getBaseVelocity(body)
        if sum(v * v for v in lin) < 1e-5 and sum(v * v for v in ang) < 4e-3:
            calm += 1
            if calm >= 5:
                break
        else:
            calm = 0
    return taken
