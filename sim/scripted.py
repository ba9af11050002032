"""A body without physics: the robot's primitives performed by a script of outcomes.

:class:`ScriptedBody` is a real component on the real bus, answering ``info``, ``perform``, ``secure``
and ``cancel`` as :class:`~minidiarc.sim.body.Body` does, shipped beside it for whatever is about the
architecture (sequencing, goals, modification, trust) and not about the simulator: today the tests. Every
step it is asked to perform succeeds, except those the script says fail, with the reason given; it
records what it performed, the operating conditions it was told to watch and what it holds (which
``secure`` puts down). :meth:`hold` makes the next performs wait until :meth:`release` (or a ``cancel``),
so a test can act while a step is running.
"""

from __future__ import annotations

import threading
from typing import Mapping, Sequence

from minidiarc.agent import codec
from minidiarc.agent.component import Component
from minidiarc.agent.errors import MessageError
from minidiarc.agent.messages import Message
from minidiarc.agent.store import shipped_db_path
from minidiarc.agent.terms import is_ground, parse_formula
from minidiarc.agent.vocabulary import BODY
from minidiarc.sim.config import load_robot


def shipped_primitives(names: Sequence[str] | None = None) -> dict[str, list[str]]:
    """Name -> parameter types of the primitives declared in the shipped store (all, or ``names``)."""
    root = shipped_db_path()
    if names is None:
        names = sorted(p.stem for p in root.glob("*.yaml") if p.stem != "types")
    found = {}
    for name in names:
        script = codec.load(root / f"{name}.yaml")
        if script.primitive:
            found[name] = [p.type for p in script.params]
    return found


LETTING_GO = ("releaseObj", "placeOn", "placeLeftOf", "placeRightOf")


class ScriptedBody(Component):
    """Performs ground primitive steps by a script: ``fail`` maps a step's text to the reason (a ground
    formula's text, ``not(see(self,fork))``) it fails with; every other step succeeds."""

    name = BODY
    workers = 4

    def __init__(self, primitives: Mapping[str, Sequence[str]] | None = None,
                 fail: Mapping[str, str] | None = None, predicates: Sequence[str] = (),
                 robot: str = "scripted", name: str | None = None):
        super().__init__(name)
        self.primitives = {n: list(types) for n, types in (primitives or shipped_primitives()).items()}
        self.fail = {}
        for step, reason in (fail or {}).items():
            formula = parse_formula(reason)
            if not is_ground(formula):
                raise ValueError(f"the reason {reason} the scripted body fails {step} with must be ground")
            self.fail[str(parse_formula(step))] = str(formula)
        self.predicates, self.robot = list(predicates), robot
        self.performed: list[str] = []
        self.watched: list[list[str]] = []
        self.entered = threading.Event()
        """Set when a perform has begun (and, held, is waiting)."""
        self.held: str | None = None
        """What the last successful ``graspObj(self,X)`` took and nothing has let go of since."""
        self.secured = 0
        """How many ``secure`` requests came."""
        self._turn = threading.Condition()
        self._held = False
        self._cancels = 0

    @classmethod
    def of_robot(cls, robot: str, **kw) -> "ScriptedBody":
        """A scripted body with the primitives of a configured robot (``sim/robots/<robot>.yaml``)."""
        return cls(shipped_primitives(sorted(load_robot(robot).primitives)), robot=robot, **kw)

    def requests(self):
        return {"info": self.info, "perform": self.perform, "secure": self.secure, "cancel": self.cancel}

    # --- what a test does ---------------------------------------------------------------------------

    def hold(self) -> None:
        """Performs from now on wait until :meth:`release` or a ``cancel`` request."""
        with self._turn:
            self._held = True
            self.entered.clear()

    def release(self) -> None:
        with self._turn:
            self._held = False
            self._turn.notify_all()

    # --- requests -----------------------------------------------------------------------------------

    def info(self, msg: Message):
        return {"robot": self.robot, "predicates": self.predicates, "objects": [], "people": [],
                "primitives": [{"name": n, "params": t} for n, t in self.primitives.items()]}

    def perform(self, msg: Message):
        step = msg.formula("step")
        if not is_ground(step):
            raise MessageError(f"perform message: the step {step} must be ground")
        text = str(step)
        self.performed.append(text)
        self.watched.append(list(msg.field("watch", list, [])))
        with self._turn:
            seen = self._cancels
            self.entered.set()
            self._turn.wait_for(lambda: not self._held or self._cancels > seen)
            cancelled = self._cancels > seen
        reply = {"step": text, "id": msg.field("id", str, ""), "violated": None, "cancelled": cancelled}
        if cancelled:
            return {**reply, "ok": False, "reason": None, "message": "stopped: cancelled"}
        if text in self.fail:
            return {**reply, "ok": False, "reason": self.fail[text], "message": "scripted to fail"}
        if step.functor == "graspObj" and str(step.args[0]) == "self":
            self.held = str(step.args[1])
        elif step.functor in LETTING_GO and str(step.args[0]) == "self" and str(step.args[1]) == self.held:
            self.held = None
        return {**reply, "ok": True, "reason": None, "message": "done"}

    def secure(self, msg: Message):
        """What a failed task left in the hand, put down on the table (as the simulated arm does)."""
        self.secured += 1
        put, self.held = self.held, None
        return {"put_down": {"object": put, "on": "table"} if put else None, "holding": []}

    def cancel(self, msg: Message):
        with self._turn:
            running = self._held and self.entered.is_set()
            self._cancels += 1
            self._turn.notify_all()
        return {"cancelled": running}
