"""One robot's body in a team's shared scene, as the ``body`` component of that robot's agent.

It is a :class:`~minidiarc.sim.body.Body` whose world is the robot's view of a
:class:`~minidiarc.sim.team.SceneThread` (the scene's owner closes it). A primitive step whose actor is a
teammate (``crouch(dempster)`` in shafer's part of a dance) is not performed by this body: it goes to the
teammate's body as the teammate's own step (``crouch(self)``), so each body does its own part, and the
teammate's goal manager is told what its body did (the primitive's effects, as its own beliefs). Not
through the teammate's goal queue: two robots each running a script with steps for the other would wait
on each other's queue for ever. The teammates' buses are given by the one who builds the team.
"""

from __future__ import annotations

import logging
import time
from typing import Any, Callable, Mapping

from minidiarc.agent import codec, vocabulary as V
from minidiarc.agent.component import rpc_key
from minidiarc.agent.errors import MessageError, MinidiarcError
from minidiarc.agent.messages import Message
from minidiarc.agent.terms import Compound, Const, is_ground, parse_term, substitute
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

    def info(self, msg: Message):
        """The body's own info and ``team``: the teammates it hands their steps to (a step for one of them,
        said in a lesson, is performed, not only recorded)."""
        return {**self._info, "team": sorted(n for n in self.mates() if n != self.team_name)}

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
        bus = self.mates()[mate]
        try:
            reply = dict(bus.request(rpc_key(V.BODY), "perform", {"step": str(own), "id": run_id},
                                     timeout=DELEGATE_TIMEOUT, require_alive=V.BODY).body)
        except MinidiarcError as e:
            log.info("body of %s: %s did not take %s: %s", self.team_name, mate, own, e)
            return {"ok": False, "reason": str(V.not_responding(mate)), "message": f"{mate} is not responding",
                    "step": str(step), "violated": None, "cancelled": False, "detected_at": None,
                    "injected_at": None, "sim_steps": 0, "id": run_id, "wall": time.monotonic() - t0}
        if reply.get("ok"):
            self._tell(mate, bus, own)
        if reply.get("reason"):   # said of the teammate's self: put back in this robot's words
            reply["reason"] = str(_as_seen_by(parse_term(reply["reason"]), mate, self.team_name))
        return {**reply, "step": str(step), "delegated": mate}

    def _tell(self, mate: str, bus, own: Compound) -> None:
        """The teammate believes what its body did: the primitive's success post-conditions, as its own."""
        try:
            found = bus.request(rpc_key(V.ACTIONDB), "lookup", {"goal": str(own)}, timeout=5.0,
                                require_alive=V.ACTIONDB).body
            if not found.get("found"):
                return
            script = codec.from_dict(found["script"])
            formulas = [str(substitute(f, script.binding(own))) for f in script.post]
            if formulas:
                bus.request(rpc_key(V.GOALS), "believe", {"formulas": formulas}, timeout=5.0,
                            require_alive=V.GOALS)
        except MinidiarcError as e:
            log.info("body of %s: could not tell %s what it did (%s): %s", self.team_name, mate, own, e)


def _as_seen_by(term, mate: str, me: str):
    """A term the teammate ``mate`` said (``self`` is it, ``me`` is this robot) in this robot's words."""
    if term == V.SELF:
        return Const(mate)
    if term == Const(me):
        return V.SELF
    if type(term) is Compound:
        return Compound(term.functor, tuple(_as_seen_by(a, mate, me) for a in term.args))
    return term
