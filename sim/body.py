"""The body: the simulated robot as a component on the bus.

It owns one :class:`~minidiarc.sim.simthread.SimThread` (every pybullet call runs on that one thread;
bus handlers only hand work to it and wait for the future), announces its primitives when it starts,
performs ground primitive steps, answers ground-truth queries and takes snapshots.

**Watched operating conditions.** A ``perform`` request may carry ``watch``: ground formulas of world
predicates that must keep holding while the step runs. The body checks them before the step starts and
then every ``check_every`` simulation steps *inside* the primitive (physics steps through one hook), and
aborts the primitive itself at the first one that fails: the reply says which (``violated``) and when it
was seen (``detected_at``, ``time.monotonic()``, a clock every process on the machine shares). It also
publishes a ``violation`` event. A ``cancel`` request aborts the running primitive the same way. At the
default 4 steps per check the body looks every ~1 ms of wall time (headless pybullet steps ~4000/s).

**Pictures while moving.** A ``snapshot`` request that comes while a primitive runs is answered between
two chunks of its physics, not after it: a client asking a few times a second sees the motion.

**Test hooks.** ``inject`` schedules a disturbance ``after_steps`` simulation steps into the next (or the
running) primitive: ``drop`` (the object falls out of the robot's hand) or ``hide`` (the robot's vision
loses the object). ``configure`` sets ``pace`` (simulated seconds per wall second; 1.0 is real time,
null as fast as possible), so that a primitive takes long enough to be interrupted.

Requests (body fields; replies):

=============  ==============================================  ====================================================
``info``       --                                              ``robot``, ``primitives`` [{``name``, ``params``}],
                                                               ``predicates``, ``objects``, ``people``
``perform``    ``step`` (a ground primitive step), ``watch``    ``ok``, ``reason``, ``message``, ``step``,
               (formulas, optional), ``id`` (optional)         ``violated``, ``cancelled``, ``detected_at``,
                                                               ``injected_at``, ``sim_steps``, ``wall``
``holds``      ``formula`` or ``formulas``                     ``value`` or ``values``
``facts``      --                                              ``facts``
``snapshot``   ``path`` (optional), ``width``, ``height``      ``png`` (base64) or ``path``, ``bytes``, ``labels``
                                                               [{``name``, ``x``, ``y``, ``pixels``}] (visible
                                                               objects and people, in pixels)
``reset``      ``scene`` (optional overrides)                  ``facts``
``secure``     --                                              ``put_down`` ({``object``, ``on``} or null),
                                                               ``holding`` (names): after a failed task, what
                                                               the hand held set down on what is under it
``cancel``     --                                              ``cancelled`` (whether a primitive was running)
``inject``     ``action`` (drop|hide), ``object``,             ``scheduled``
               ``after_steps``
``configure``  ``pace``, ``check_every`` (both optional)       ``pace``, ``check_every``
=============  ==============================================  ====================================================

Events: ``body/events/primitives`` (the ``info`` reply) when it starts; ``body/events/violation``
{``step``, ``formula``, ``detected_at``, ``id``}.
"""

from __future__ import annotations

import base64
import logging
import threading
import time
from concurrent.futures import Future
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

from minidiarc.agent import codec
from minidiarc.agent.component import Component
from minidiarc.agent.errors import MessageError, MinidiarcError, SimulationError
from minidiarc.agent.messages import Message
from minidiarc.agent.store import shipped_db_path
from minidiarc.agent.terms import Compound, is_ground, is_negation
from minidiarc.agent.vocabulary import BODY
from minidiarc.sim.grip import detach
from minidiarc.sim.simthread import SimThread

log = logging.getLogger(__name__)

CHECK_EVERY = 4
"""Simulation steps between two checks of the watched formulas during a primitive."""

INJECTIONS = ("drop", "hide")


class _Stopped(Exception):
    """Raised inside a primitive (from the physics step hook) to abort it."""

    def __init__(self, formula: Compound | None, detected_at: float):
        self.formula, self.detected_at = formula, detected_at


@dataclass
class _Injection:
    action: str
    obj: str
    after_steps: int
    done_at: float | None = None


@dataclass
class _Job:
    """One primitive being performed, as the step hook sees it."""
    step: Compound
    watch: tuple[Compound, ...]
    cancel: threading.Event = field(default_factory=threading.Event)
    steps: int = 0
    injections: list[_Injection] = field(default_factory=list)
    frames: list[tuple[Future, int, int]] = field(default_factory=list)
    started: float = field(default_factory=time.monotonic)
    sim_started: float = 0.0


class StepMonitor:
    """Runs on the simulation thread: every physics step of a World goes through :meth:`step`.

    Outside a primitive it only forwards. During one it steps in chunks of ``check_every``, applies due
    injections, keeps ``pace``, and raises :class:`_Stopped` when the job is cancelled or a watched
    formula no longer holds.
    """

    def __init__(self, world, check_every: int = CHECK_EVERY, pace: float | None = None):
        self.world = world
        self.check_every = check_every
        self.pace = pace
        self.job: _Job | None = None
        physics = world.physics
        self._step = physics.step
        # The simulator has no step hook yet; this instance attribute routes the body models' calls of
        # physics.step through the monitor (reported: a World.add_step_hook would replace it).
        physics.step = self.step

    def step(self, n: int = 1) -> None:
        job = self.job
        if job is None:
            self._step(n)
            return
        while n > 0:
            k = min(n, self.check_every)
            self._step(k)
            n -= k
            job.steps += k
            self._after_chunk(job)

    def _after_chunk(self, job: _Job) -> None:
        if job.frames:
            take_frames(self.world, job)
        for inj in job.injections:
            if inj.done_at is None and job.steps >= inj.after_steps:
                apply_injection(self.world, inj)
        if job.cancel.is_set():
            raise _Stopped(None, time.monotonic())
        bad = first_false(self.world, job.watch)
        if bad is not None:
            raise _Stopped(bad, time.monotonic())
        if self.pace:
            ahead = job.started + (self.world.sim_time - job.sim_started) / self.pace - time.monotonic()
            if ahead > 0:
                time.sleep(ahead)


def take_frames(world, job: _Job) -> None:
    """Answer the snapshot requests that came while ``job`` runs (on the simulation thread, between two
    chunks of physics: rendering only reads the simulation)."""
    while job.frames:
        future, width, height = job.frames.pop(0)
        try:
            future.set_result(world.snapshot(width, height))
        except Exception as e:  # handed to the request that asked, not lost
            future.set_exception(e)


def first_false(world, formulas) -> Compound | None:
    for f in formulas:
        if not world.holds(f):
            return f
    return None


def apply_injection(world, inj: _Injection) -> None:
    inj.done_at = time.monotonic()
    kitchen = world.kitchen
    if inj.action == "hide":
        kitchen.undetectable = frozenset(kitchen.undetectable) | {inj.obj}
        return
    body = world.body
    # drop: what a person pulling the object out of the hand does; the sim has no public hook for it
    # yet (reported), so the grip the body model keeps is undone here.
    if getattr(body, "held", None) == inj.obj and getattr(body, "_grip", None) is not None:
        detach(world.physics.client, body._grip)
        body._grip, body.held = None, None


def primitive_signatures(names) -> list[dict]:
    """Names and parameter types of ``names``, from the shipped primitive declarations."""
    out = []
    root = shipped_db_path()
    for name in sorted(names):
        path = root / f"{name}.yaml"
        params: list[str] = []
        if path.is_file():
            try:
                params = [p.type for p in codec.load(path).params]
            except MinidiarcError as e:
                log.warning("body: the declaration of %s cannot be read: %s", name, e)
        else:
            log.warning("body: no declaration of the primitive %s in %s", name, root)
        out.append({"name": name, "params": params})
    return out


class Body(Component):
    """The simulated robot ``robot`` (``sim/robots/<robot>.yaml``) in ``scene``."""

    name = BODY
    workers = 4

    def __init__(self, robot: str = "pr2", scene: Mapping[str, Any] | None = None, name: str | None = None,
                 check_every: int = CHECK_EVERY, pace: float | None = None, gui: bool = False):
        super().__init__(name)
        self.robot, self.scene, self.gui = robot, dict(scene or {}), gui
        self.check_every, self.pace = check_every, pace
        self.sim: SimThread | None = None
        self.monitor: StepMonitor | None = None
        self._info: dict | None = None
        self._pending: list[_Injection] = []
        self._lock = threading.Lock()
        self._current: _Job | None = None

    # --- lifecycle ------------------------------------------------------------------------------

    def setup(self) -> None:
        self.sim = SimThread(self.robot, scene=self.scene, gui=self.gui)
        try:
            self.monitor = self.sim.submit(StepMonitor, self.check_every, self.pace).result()
            self._info = self.sim.submit(self._describe).result()
        except BaseException:
            self.sim.close()
            raise

    def teardown(self) -> None:
        if self._current is not None:
            self._current.cancel.set()
        if self.sim is not None:
            self.sim.close()
            self.sim = None

    def start(self, bus) -> None:
        super().start(bus)
        bus.wait_alive(self.name, timeout=2.0)  # warms the liveliness tracker for fail-fast requests
        try:
            self.emit("primitives", "primitives", self._info)
        except MinidiarcError as e:
            log.warning("body: could not announce the primitives: %s", e)

    def requests(self):
        return {"info": self.info, "perform": self.perform, "holds": self.holds, "facts": self.facts,
                "snapshot": self.snapshot, "reset": self.reset, "secure": self.secure, "cancel": self.cancel,
                "inject": self.inject, "configure": self.configure}

    def _run(self, fn, *args, timeout: float | None = 120.0):
        if self.sim is None:
            raise SimulationError("the body is not running")
        return self.sim.submit(fn, *args).result(timeout)

    @staticmethod
    def _describe(world) -> dict:
        return {"robot": world.robot, "primitives": primitive_signatures(world.primitives),
                "predicates": list(world.predicates), "objects": list(world.kitchen.objects),
                "people": list(world.kitchen.people)}

    # --- requests -------------------------------------------------------------------------------

    def info(self, msg: Message):
        return dict(self._info)

    def _ground_formula(self, msg: Message, text: str, where: str) -> Compound:
        f = msg.parse_text(where, text, formula=True)
        if not is_ground(f):
            raise MessageError(f"{msg.kind} message: {where} {f} must be ground")
        inner = f.args[0] if is_negation(f) else f
        if type(inner) is not Compound or inner.functor not in self._info["predicates"]:
            raise SimulationError(f"unknown world predicate in {f}; the body knows "
                                  f"{', '.join(self._info['predicates'])}")
        return f

    def perform(self, msg: Message):
        step = msg.formula("step")
        if not is_ground(step):
            raise MessageError(f"perform message: the step {step} must be ground")
        watch = tuple(self._ground_formula(msg, t, f"watch[{i}]")
                      for i, t in enumerate(msg.field("watch", list, [])) if isinstance(t, str) or _bad(t, i))
        job = _Job(step, watch)
        with self._lock:
            job.injections, self._pending = self._pending, []
            if self._current is None:
                # current from now on, not only once the simulation thread starts it: a picture asked for
                # meanwhile is taken between its first chunks instead of waiting behind the whole primitive
                self._current = job
        try:
            reply = self._run(self._perform, job)
        finally:
            with self._lock:
                if self._current is job:           # the simulation never ran it: nobody waits on it
                    self._current = None
            for future, _, _ in job.frames:
                future.cancel()
        reply["id"] = msg.field("id", str, "")
        if reply["violated"] is not None:
            try:
                self.emit("violation", "violation", {"step": str(step), "formula": reply["violated"],
                                                     "detected_at": reply["detected_at"], "id": reply["id"]})
            except MinidiarcError as e:
                log.warning("body: could not publish the violation: %s", e)
        return reply

    def _perform(self, world, job: _Job) -> dict:
        monitor = self.monitor
        t0 = time.monotonic()
        job.started, job.sim_started = t0, world.sim_time
        steps_before = world.steps_simulated
        violated = detected = None
        cancelled = False
        self._current = job
        try:
            bad = first_false(world, job.watch)
            if bad is not None:
                raise _Stopped(bad, time.monotonic())
            monitor.job = job
            outcome = world.perform(job.step)
            ok, reason, message = outcome.ok, outcome.reason, outcome.message
        except _Stopped as stop:
            detected = stop.detected_at
            if stop.formula is None:
                cancelled, ok, reason, message = True, False, None, "stopped: cancelled"
            else:
                violated = stop.formula
                ok, reason, message = False, _negated(stop.formula), f"stopped: {stop.formula} no longer holds"
        finally:
            monitor.job = None
            with self._lock:
                self._current = None
            take_frames(world, job)
        injected = [i.done_at for i in job.injections if i.done_at is not None]
        return {"ok": ok, "reason": str(reason) if reason is not None else None, "message": message,
                "step": str(job.step), "violated": str(violated) if violated is not None else None,
                "cancelled": cancelled, "detected_at": detected,
                "injected_at": injected[0] if injected else None,
                "sim_steps": world.steps_simulated - steps_before, "wall": time.monotonic() - t0}

    def holds(self, msg: Message):
        if "formulas" in msg.body:
            texts = msg.field("formulas", list)
            fs = [self._ground_formula(msg, t, f"formulas[{i}]") for i, t in enumerate(texts)
                  if isinstance(t, str) or _bad(t, i)]
            return {"values": self._run(lambda w: [w.holds(f) for f in fs])}
        f = self._ground_formula(msg, msg.text("formula"), "formula")
        return {"value": self._run(lambda w: w.holds(f))}

    def facts(self, msg: Message):
        return {"facts": [str(f) for f in self._run(lambda w: w.facts())]}

    def snapshot(self, msg: Message):
        width = msg.field("width", int, 320)
        height = msg.field("height", int, 240)
        png, where = self._picture(width, height)
        path = msg.field("path", str, None)
        if path:
            p = Path(path)
            if not p.parent.is_dir():
                raise SimulationError(f"cannot write the snapshot to {p}: no such directory {p.parent}")
            p.write_bytes(png)
            return {"path": str(p), "bytes": len(png), "labels": where}
        return {"png": base64.b64encode(png).decode("ascii"), "bytes": len(png), "labels": where,
                "width": width, "height": height}

    def _picture(self, width: int, height: int) -> tuple[bytes, list[dict]]:
        """A picture now: between two chunks of the running primitive's physics if there is one (so a
        picture of something moving shows it moving), else on the simulation thread's queue."""
        frame: Future | None = None
        with self._lock:
            job = self._current
            if job is not None:
                frame = Future()
                job.frames.append((frame, width, height))
        if frame is None:
            return self._run(lambda w: w.snapshot(width, height))
        return frame.result(120.0)

    def reset(self, msg: Message):
        scene = msg.field("scene", dict, None)

        def do(world):
            world.reset(scene)
            return [str(f) for f in world.facts()]
        return {"facts": self._run(do)}

    def secure(self, msg: Message):
        return self._run(lambda world: world.secure())

    def cancel(self, msg: Message):
        job = self._current
        if job is not None:
            job.cancel.set()
        return {"cancelled": job is not None}

    def inject(self, msg: Message):
        action = msg.text("action")
        if action not in INJECTIONS:
            raise MessageError(f"inject message: action must be one of {', '.join(INJECTIONS)}, found {action!r}")
        obj = msg.text("object")
        if obj not in self._info["objects"]:
            raise SimulationError(f"there is no {obj!r} in the scene; objects: {', '.join(self._info['objects'])}")
        after = msg.field("after_steps", int, 0)
        if after < 0:
            raise MessageError("inject message: after_steps must be >= 0")
        inj = _Injection(action, obj, after)
        job = self._current
        if job is not None:
            inj.after_steps += job.steps
            job.injections.append(inj)
        else:
            with self._lock:
                self._pending.append(inj)
        return {"scheduled": True, "running": job is not None}

    def configure(self, msg: Message):
        pace = msg.field("pace", (int, float, type(None)), self.pace)
        every = msg.field("check_every", int, self.check_every)
        if pace is not None and pace <= 0:
            raise MessageError(f"configure message: pace must be > 0 or null, found {pace}")
        if every < 1:
            raise MessageError(f"configure message: check_every must be >= 1, found {every}")
        self.pace, self.check_every = pace, every

        def do(world):
            self.monitor.pace, self.monitor.check_every = pace, every
        self._run(do)
        return {"pace": pace, "check_every": every}


def _negated(f: Compound) -> Compound:
    return f.args[0] if is_negation(f) else Compound("not", (f,))


def _bad(item, i):
    raise MessageError(f"item {i} must be a formula as text, found {item!r}")
