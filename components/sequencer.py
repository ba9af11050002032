"""The sequencer: runs a bound action script step by step.

A step is grounded with the script's binding and looked up in the action database (as of the seq its
script was written at, so a script keeps calling the versions it was written against). Every step's
callee -- primitive or script -- has its pre-conditions checked against the goal manager's beliefs
first, and its success post-conditions (or, when it fails, its failure post-conditions) asserted into
those beliefs afterwards (the pr2's primitives declare no effects, the nao's do). A primitive goes to
the body (``perform``); a step naming a script recurses into it. The top-level script's
pre-conditions and effects are the goal manager's business; ``run`` carries out its steps.

**Operating conditions** are the conditions of every script on the way down from the top. Those whose
predicate the body knows are sent with each primitive as ``watch`` formulas: the body checks them
during the primitive every few simulation steps and aborts it itself on a violation, so the reaction
is not a poll of this component (it gets the failed reply about a millisecond after the body saw it,
and records that figure). The others are checked against the beliefs before every step. An operating
condition whose negation is among its script's own success post-conditions (handOver: operating
``holding(?a1,?o1)``, post ``not(holding(?a1,?o1))``) is ended by the script itself, so it is watched
through every step but the last.

Requests:

==========  ==========================================================  ========================================
``run``     ``id``, ``goal``, ``script`` (a codec dict), ``binding``     ``status`` (succeeded|failed|cancelled),
            ({"?var": "term"}), ``as_of`` (the script's since-seq)       ``justification``, ``reason``,
                                                                        ``failed_step``, ``path``, ``trace``,
                                                                        ``reactions`` (seconds from the body's
                                                                        detection of a violation to here);
                                                                        failed: ``put_down`` ({``object``,
                                                                        ``on``} or null) and ``holding``
``cancel``  ``id`` (optional: the running goal)                          ``cancelled`` (ids)
==========  ==========================================================  ========================================

**After a failure** the body is made safe: what the robot held is set down on what is under it rather
than left hanging in the air (the body's ``secure``), and the reply says what was put down on what and
what the robot still holds.

A ``together(S1,...,Sn)`` step runs its parts at once (for different robots: each body does its part at
the same time) and waits for all; it fails when any part fails.

Events: ``sequencer/events/step`` {``id``, ``step``, ``status`` (started|succeeded|failed), ``path``}.
"""

from __future__ import annotations

import logging
import threading
import time
from dataclasses import dataclass, field

from minidiarc.agent import codec, vocabulary as V
from minidiarc.agent.component import Component
from minidiarc.agent.errors import BusTimeoutError, MessageError, MinidiarcError, RemoteError
from minidiarc.agent.messages import Message
from minidiarc.agent.script import ActionScript
from minidiarc.agent.terms import Compound, Term, Var, is_negation, negate, parse_term, substitute

log = logging.getLogger(__name__)

PERFORM_TIMEOUT = 300.0
"""Seconds one primitive may take (the body's liveliness ends a wait for a dead body at once)."""

MAX_DEPTH = 32

SECURE_TIMEOUT = 120.0
"""Seconds the body may take to set down what a failed run left in its hand."""


class _Failure(Exception):
    def __init__(self, step: Compound, reason: Term, path: tuple[str, ...]):
        self.step, self.reason, self.path = step, reason, path


class _Cancelled(Exception):
    def __init__(self, step: Compound | None):
        self.step = step


@dataclass
class _Run:
    id: str
    goal: Compound
    cancel: threading.Event = field(default_factory=threading.Event)
    body_predicates: frozenset[str] = frozenset()
    trace: list = field(default_factory=list)
    reactions: list = field(default_factory=list)
    lost: str | None = None          # a component the run needs that died while it ran


def parse_binding(msg: Message) -> dict:
    raw = msg.field("binding", dict, {})
    out = {}
    for k, v in raw.items():
        if not (isinstance(k, str) and k.startswith("?") and isinstance(v, str)):
            raise MessageError(f"{msg.kind} message: binding must map '?var' to a term as text, found {k!r}: {v!r}")
        out[Var(k[1:])] = msg.parse_text(f"binding[{k}]", v, formula=False)
    return out


def predicate_of(f: Compound) -> str:
    return f.args[0].functor if is_negation(f) and type(f.args[0]) is Compound else f.functor


class Sequencer(Component):
    """Executes scripts; primitives on the body; beliefs through the goal manager."""

    name = V.SEQUENCER
    workers = 4

    def __init__(self, name: str | None = None, body: str = V.BODY, actiondb: str = V.ACTIONDB,
                 goals: str = V.GOALS):
        super().__init__(name)
        self.body_name, self.actiondb, self.goals = body, actiondb, goals
        self._runs: dict[str, _Run] = {}
        self._lock = threading.Lock()

    def start(self, bus) -> None:
        super().start(bus)
        # warm the bus's liveliness tracker: a client's first fail-fast request can otherwise find a live
        # component "not alive" (reported to the bus); seeing our own token means the history is in
        bus.wait_alive(self.name, timeout=2.0)

    def requests(self):
        return {"run": self.run, "cancel": self.cancel}

    # --- requests -------------------------------------------------------------------------------

    def run(self, msg: Message):
        goal = msg.formula("goal")
        script = codec.from_dict(msg.field("script", dict), "the script to run")
        binding = parse_binding(msg)
        as_of = msg.field("as_of", (int, type(None)), None)
        run = _Run(msg.field("id", str, "") or msg.id, goal)
        with self._lock:
            self._runs[run.id] = run
        alive_watch = self._watch_needed(run)
        try:
            run.body_predicates = self._body_predicates()
            try:
                if script.primitive:
                    watch = [substitute(f, binding) for f in script.operating]
                    self._primitive(run, goal, watch, (script.name,))
                else:
                    self._script(run, script, binding, as_of, [], (), 0)
            except _Failure as f:
                just = V.cannot(goal, f.reason)
                lost = f.reason == V.not_responding(self.body_name)
                return self._reply(run, "failed", just, f.reason, f.step, f.path, {} if lost else self._secure())
            except _Cancelled as c:
                return self._reply(run, "cancelled", V.cancelled(goal), V.CANCELLED_REASON, c.step, ())
            return self._reply(run, "succeeded", V.succeeded(goal), None, None, ())
        finally:
            if alive_watch is not None:
                alive_watch.close()
            with self._lock:
                self._runs.pop(run.id, None)

    def _watch_needed(self, run: _Run):
        """While a run lasts, the action database's death stops the body's primitive at once: the goal
        then fails within a second instead of when the primitive ends and the next lookup fails."""
        def on_change(name: str, alive: bool) -> None:
            if not alive and run.lost is None:
                run.lost = name
                try:
                    self.call(self.body_name, "cancel", timeout=2.0)
                except MinidiarcError as e:
                    log.info("sequencer: could not stop the body after %s died: %s", name, e)
        try:
            return self.bus.watch_alive(self.actiondb, on_change)
        except MinidiarcError as e:
            log.info("sequencer: cannot watch %s: %s", self.actiondb, e)
            return None

    def cancel(self, msg: Message):
        wanted = msg.field("id", str, None)
        with self._lock:
            runs = [r for r in self._runs.values() if wanted is None or r.id == wanted]
        for r in runs:
            r.cancel.set()
        if runs:
            try:
                self.call(self.body_name, "cancel", timeout=2.0)
            except MinidiarcError as e:
                log.info("sequencer: could not cancel the body's primitive: %s", e)
        return {"cancelled": [r.id for r in runs]}

    def _reply(self, run: _Run, status: str, justification, reason, step, path, secured: dict | None = None):
        return {"id": run.id, "goal": str(run.goal), "status": status, "justification": str(justification),
                "reason": str(reason) if reason is not None else None,
                "failed_step": str(step) if step is not None else None, "path": list(path),
                "trace": run.trace, "reactions": run.reactions, **(secured or {})}

    def _secure(self) -> dict:
        """After a failed run the body is made safe (``secure``: what the hand held is set down, not left
        hanging in the air) and the reply says so: ``put_down`` ({object, on} or None) and ``holding``
        (what the hand still holds). The belief that the robot holds what it put down is retracted. A body
        that cannot be asked leaves the reply without them."""
        try:
            got = self.call(self.body_name, "secure", timeout=SECURE_TIMEOUT).body
        except MinidiarcError as e:
            log.info("sequencer: could not make the body safe after a failure: %s", e)
            return {}
        put = got.get("put_down")
        if isinstance(put, dict) and isinstance(put.get("object"), str):
            try:
                self.call(self.goals, "believe", {"formulas": [f"not(holding({V.SELF},{put['object']}))"]},
                          timeout=5.0)
            except MinidiarcError as e:
                log.info("sequencer: could not retract holding(self,%s): %s", put["object"], e)
        else:
            put = None
        return {"put_down": put, "holding": [h for h in got.get("holding", []) if isinstance(h, str)]}

    # --- running --------------------------------------------------------------------------------

    def _body_predicates(self) -> frozenset[str]:
        try:
            return frozenset(self.call(self.body_name, "info", timeout=2.0).body.get("predicates", ()))
        except MinidiarcError as e:
            log.info("sequencer: the body did not say what it knows (%s); conditions go to beliefs", e)
            return frozenset()

    def _script(self, run: _Run, script: ActionScript, binding: dict, as_of, monitors: list,
                path: tuple, depth: int) -> None:
        if depth > MAX_DEPTH:
            raise _Failure(Compound(script.name, tuple(binding.get(v, v) for v in script.variables)),
                           V.rejected("TooDeep"), path)
        path = path + (script.name,)
        post = {substitute(f, binding) for f in script.post}
        own = [substitute(f, binding) for f in script.operating]
        ended = {f for f in own if negate(f) in post}
        n = len(script.steps)
        for i, raw in enumerate(script.steps):
            step = substitute(raw, binding)
            last = i == n - 1
            active = monitors + [f for f in own if not (last and f in ended)]
            self._step(run, step, active, as_of, path, depth)

    def _step(self, run: _Run, step: Compound, active: list, as_of, path: tuple, depth: int) -> None:
        if run.cancel.is_set():
            raise _Cancelled(step)
        if step.functor == V.TOGETHER:
            return self._together(run, step, active, as_of, path, depth)
        found = self._lookup(step, as_of, path)
        if not found.get("found"):
            raise _Failure(step, V.failed(step, V.not_know_how(step.functor)), path)
        believed_only = [f for f in active if predicate_of(f) not in run.body_predicates]
        if believed_only:
            for f, ok in zip(believed_only, self._believes(believed_only, step, path)):
                if not ok:
                    raise _Failure(step, V.violated(f), path)
        callee = codec.from_dict(found["script"], f"the script {step.functor}")
        binding = callee.binding(step)
        pre = [substitute(f, binding) for f in callee.pre]
        if pre:
            for f, ok in zip(pre, self._believes(pre, step, path)):
                if not ok:
                    raise _Failure(step, V.not_believed(f), path)
        try:
            if callee.primitive:
                own = [substitute(f, binding) for f in callee.operating]
                watch = [f for f in active + own if predicate_of(f) in run.body_predicates]
                self._primitive(run, step, watch, path)
            else:
                self._event(run, step, "started", path)
                self._script(run, callee, binding, found.get("since"), active, path, depth + 1)
        except _Failure:
            self._assert(callee.failure, binding, step, path)
            if not callee.primitive:
                self._event(run, step, "failed", path)
            raise
        self._assert(callee.post, binding, step, path)
        if not callee.primitive:
            self._event(run, step, "succeeded", path)

    def _together(self, run: _Run, step: Compound, active: list, as_of, path: tuple, depth: int) -> None:
        """``together(S1,...,Sn)``: the parts at once, each on its own thread (so each robot's body gets its
        part without waiting for the others'), all awaited; the step fails with the first part that failed
        (in the order written), and is cancelled if any part was."""
        if len(step.args) < 2 or not all(type(a) is Compound for a in step.args):
            raise _Failure(step, V.rejected("MalformedTogether"), path)
        outcomes: list[BaseException | None] = [None] * len(step.args)

        def part(k: int, sub: Compound) -> None:
            try:
                self._step(run, sub, active, as_of, path, depth)
            except BaseException as e:      # handed to the waiting thread, raised there
                outcomes[k] = e

        threads = [threading.Thread(target=part, args=(k, sub), name=f"together-{run.id}-{k}", daemon=True)
                   for k, sub in enumerate(step.args)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        failed = [e for e in outcomes if e is not None]
        for e in failed:
            if isinstance(e, _Failure):
                raise e
        if failed:
            raise failed[0]

    def _primitive(self, run: _Run, step: Compound, watch: list, path: tuple) -> None:
        self._event(run, step, "started", path)
        t0 = time.monotonic()
        try:
            reply = self.call(self.body_name, "perform", {"step": str(step), "watch": [str(f) for f in watch],
                                                          "id": run.id}, timeout=PERFORM_TIMEOUT)
        except BusTimeoutError:
            self._trace(run, step, "failed", path, t0, "the body is not responding")
            raise _Failure(step, V.not_responding(self.body_name), path) from None
        except RemoteError as e:
            self._trace(run, step, "failed", path, t0, str(e))
            raise _Failure(step, V.failed(step, V.rejected(e.kind)), path) from None
        received = time.monotonic()
        body = reply.body
        self._trace(run, step, "succeeded" if body.get("ok") else "failed", path, t0, body.get("message", ""))
        if body.get("ok"):
            self._event(run, step, "succeeded", path)
            return
        self._event(run, step, "failed", path)
        if run.lost is not None:
            raise _Failure(step, V.not_responding(run.lost), path)
        if body.get("cancelled"):
            raise _Cancelled(step)
        if body.get("violated"):
            detected = body.get("detected_at")
            if isinstance(detected, (int, float)):
                run.reactions.append({"step": str(step), "formula": body["violated"],
                                      "body_to_sequencer": received - detected,
                                      "injected_to_detected": (detected - body["injected_at"])
                                      if isinstance(body.get("injected_at"), (int, float)) else None})
            raise _Failure(step, V.violated(parse_term(body["violated"])), path)
        reason = parse_term(body.get("reason") or "unknown")
        if reason == V.not_capable(step.functor):
            raise _Failure(step, reason, path)
        raise _Failure(step, V.failed(step, reason), path)

    # --- the others -----------------------------------------------------------------------------

    def _lookup(self, step: Compound, as_of, path: tuple) -> dict:
        body = {"goal": str(step)}
        if as_of is not None:
            body["as_of"] = as_of
        try:
            return dict(self.call(self.actiondb, "lookup", body, timeout=5.0).body)
        except BusTimeoutError:
            raise _Failure(step, V.not_responding(self.actiondb), path) from None
        except RemoteError as e:
            raise _Failure(step, V.failed(step, V.rejected(e.kind)), path) from None

    def _believes(self, formulas: list, step: Compound, path: tuple) -> list[bool]:
        try:
            return list(self.call(self.goals, "believes", {"formulas": [str(f) for f in formulas]},
                                  timeout=5.0).body["values"])
        except BusTimeoutError:
            raise _Failure(step, V.not_responding(self.goals), path) from None

    def _assert(self, conds, binding: dict, step: Compound, path: tuple) -> None:
        fs = [substitute(f, binding) for f in conds]
        if not fs:
            return
        try:
            self.call(self.goals, "believe", {"formulas": [str(f) for f in fs]}, timeout=5.0)
        except BusTimeoutError:
            raise _Failure(step, V.not_responding(self.goals), path) from None

    def _event(self, run: _Run, step: Compound, status: str, path: tuple) -> None:
        try:
            self.emit("step", "step", {"id": run.id, "step": str(step), "status": status, "path": list(path)})
        except MinidiarcError as e:
            log.debug("sequencer: step event: %s", e)

    @staticmethod
    def _trace(run: _Run, step: Compound, status: str, path: tuple, t0: float, message: str) -> None:
        run.trace.append({"step": str(step), "status": status, "path": list(path),
                          "wall": round(time.monotonic() - t0, 6), "message": message})
