"""One robot's body in a team's shared scene, as the ``body`` component of that robot's agent.

It is a :class:`~minidiarc.sim.body.Body` whose world is the robot's view of a
:class:`~minidiarc.sim.team.SceneThread` (the scene's owner closes it). A primitive step whose actor is a
teammate (``crouch(dempster)`` in shafer's part of a dance) is not performed by this body: it is handed
to that teammate's goal manager as the teammate's own goal (``crouch(self)``), so each body does its own
part and the teammate believes what it did. The teammates' buses are given by the one who builds the team.
"""

from __future__ import annotations

import logging
import time
from typing import Any, Callable, Mapping

from minidiarc.agent import vocabulary as V
from minidiarc.agent.component import rpc_key
from minidiarc.agent.errors import MessageError, MinidiarcError
from minidiarc.agent.messages import Message
from minidiarc.agent.terms import Compound, Const, is_ground, parse_term
from minidiarc.sim.body import CHECK_EVERY, Body, StepMonitor

log = logging.getLogger(__name__)

DELEGATE_TIMEOUT = 300.0
"""Seconds a teammate may take over one step of a shared script."""


class TeamBody(Body):
    """Robot ``robot`` (its name in the team) of kind ``kind`` in the shared scene ``scene``;
    ``mates()`` gives the teammates' buses by name at call time."""

    def __init__(self, robot: str, kind: str, scene, mates: Callable[[], Mapping[str, Any]],
                 check_every: int = CHECK_EVERY, pace: float | None = None):
        super().__init__(robot=kind, check_every=check_every, pace=pace)
        self.team_name, self.scene_thread, self.mates = robot, scene, mates

    def setup(self) -> None:
        self.sim = self.scene_thread.for_robot(self.team_name)
        self.monitor = self.sim.submit(StepMonitor, self.check_every, self.pace).result()
        self._info = self.sim.submit(self._describe).result()

    def perform(self, msg: Message):
        step = msg.formula("step")
        actor = step.args[0] if type(step) is Compound and step.args else None
        if type(actor) is Const and actor.name in self.mates() and actor.name != self.team_name:
            if not is_ground(step):
                raise MessageError(f"perform message: the step {step} must be ground")
            return self._delegate(actor.name, step, msg.field("id", str, ""))
        return super().perform(msg)

    def _delegate(self, mate: str, step: Compound, run_id: str) -> dict:
        own = Compound(step.functor, (V.SELF,) + tuple(Const(self.team_name) if a == V.SELF else a
                                                      for a in step.args[1:]))
        t0 = time.monotonic()
        out = {"step": str(step), "violated": None, "cancelled": False, "detected_at": None,
               "injected_at": None, "sim_steps": 0, "id": run_id, "delegated": mate}
        try:
            reply = self.mates()[mate].request(rpc_key(V.GOALS), "submit",
                                               {"goal": str(own), "speaker": self.team_name, "wait": True,
                                                "timeout": DELEGATE_TIMEOUT},
                                               timeout=DELEGATE_TIMEOUT + 5.0, require_alive=V.GOALS).body
        except MinidiarcError as e:
            log.info("body of %s: %s did not take %s: %s", self.team_name, mate, own, e)
            return {**out, "ok": False, "reason": str(V.not_responding(mate)),
                    "message": f"{mate} is not responding", "wall": time.monotonic() - t0}
        ok = reply.get("status") == V.Status.SUCCEEDED.value
        reason = None
        if not ok and reply.get("justification"):
            reason = V.reason_of(parse_term(reply["justification"]))
        return {**out, "ok": ok, "reason": str(reason) if reason is not None else None,
                "message": f"{mate} did {own}" if ok else f"{mate} could not {own}",
                "wall": time.monotonic() - t0}
