"""The goal manager: receives goals, keeps the beliefs, decides what to do and says why it could not.

Every goal gets an id (``g1``, ``g2`` ...) and a status published on ``goals/events/status``
(accepted → running → succeeded | failed | cancelled; the id, goal, speaker, status and justification,
not the reply, which the ``result`` request gives). Two kinds of goal:

- **Action goals** (``pass(self,brad,knife)``) and **state goals** (``holding(self,knife)``) change the
  world. They are carried out one at a time, in order, by the manager's runner thread: the action is
  selected by name and argument types (the newest live version that fits); a state goal is planned
  (:mod:`.planning`: unified-planning over the current scripts, from the beliefs) and the plan's actions
  carried out one by one, each like an action goal; its pre-conditions are checked
  against the beliefs (grounded with the binding); the sequencer runs it; on success its success
  post-conditions are asserted (``not(F)`` retracts F), on failure its failure post-conditions.
- **Conversational goals** (describe, modify, learn, list, query, explain, what changed, undo, use an
  old version, answer, cancel) are answered at once on a request thread, also while an action goal
  runs, by the manager's :class:`~.conversation.Conversation` (roles and questions are described there).

A goal that fails on a pre-condition some action's effect would establish is answered with an *offer*
(``reply.offer``, the planner's plan for the missing pre-conditions, from the beliefs), kept as the
speaker's question: ``answer(yes)`` carries out the plan and then the goal, ``answer(no)`` drops it. A new
question replaces an unanswered one.

Every result is ``{id, goal, speaker, status, justification, reply}``: the justification is a
predicate (``succeeded(G)``, ``cancelled(G)`` or ``cannot(G,because(REASON))``), the reply the payload
the language component renders (the script to describe, the modification's outcome, the answer to a
query ...).

Requests:

============  =====================================================  =====================================
``submit``    ``goal``, ``speaker`` (optional), ``wait`` (default      the result (``wait``), or ``id`` and
              true), ``timeout`` (seconds, default 600),             ``status`` ``accepted``
              ``utterance`` (optional: the words, for the history)
``result``    ``id``, ``timeout`` (seconds to wait, default 0)        the result (``status`` may be running)
``cancel``    ``id`` (optional: the running goal and the queue)       ``cancelled`` (ids)
``beliefs``   --                                                     ``facts``
``believes``  ``formulas``                                           ``values`` (one bool each)
``believe``   ``formulas`` (``not(F)`` retracts F)                   ``added``, ``retracted``
``role``      ``speaker``                                            ``speaker``, ``role``, ``may_change``
============  =====================================================  =====================================
"""

from __future__ import annotations

import itertools
import marshal
from collections import deque
import logging
import queue
import threading
import time
from concurrent.futures import Future, TimeoutError as FutureTimeout
from dataclasses import dataclass, field
from typing import Iterable

from minidiarc.agent import codec, vocabulary as V
from minidiarc.agent.component import Component
from minidiarc.agent.errors import (MessageError, MinidiarcError, PlanningError, TypeCheckError)
from minidiarc.agent.messages import Message
from minidiarc.agent.script import ActionScript
from minidiarc.agent.terms import Compound, is_ground, parse_term, substitute
from minidiarc.components.goals.beliefs import Beliefs
from minidiarc.components.goals.conversation import Conversation, Question, is_conversational
from minidiarc.components.goals.justification import error_reply, from_error
from minidiarc.components.goals.planning import GoalPlanner, PlannerConfig
from minidiarc.components.goals.roles import Roles


log = logging.getLogger(__name__)

RUN_TIMEOUT = 3600.0
"""Seconds the manager waits for the sequencer (its liveliness ends the wait at once if it dies)."""

RUN_FIELDS = ("failed_step", "path", "trace", "reactions", "reason", "put_down", "holding")
"""What of the sequencer's reply goes into a goal's reply: where it failed, what was done, and, after a
failure, what the body set down on what and what it still holds."""

KEEP = 1000
"""Finished goals remembered for ``result``."""

LIVE_REPLIES = 32
"""The newest goals whose replies are kept as they are; an older finished goal keeps its reply packed
(:meth:`Goal.pack`)."""

_FINISHED: Future = Future()
_FINISHED.set_result(None)
_PAST = threading.Event()
"""What a packed goal waits on and is cancelled by: it is finished, and only unfinished goals are cancelled."""


@dataclass
class Goal:
    id: str
    goal: Compound
    speaker: str
    status: V.Status = V.Status.ACCEPTED
    justification: Compound | None = None
    reply: dict = field(default_factory=dict)
    done: Future = field(default_factory=Future)
    cancel: threading.Event = field(default_factory=threading.Event)
    created: float = field(default_factory=time.time)
    utterance: str = ""
    plan: tuple[Compound, ...] | None = None     # actions to carry out first (an accepted repair offer)
    say: tuple[str, ...] = ()                    # how a word the utterance defined is said (by position)
    _packed: bytes | None = field(default=None, repr=False)

    def meta(self) -> dict:
        """What the history records about who asked, and how."""
        out = {"speaker": self.speaker, "goal": self.id}
        if self.utterance:
            out["utterance"] = self.utterance
        if self.say:
            out["say"] = list(self.say)
        return out

    def result(self) -> dict:
        reply, packed = self.reply, self._packed       # in this order: pack() sets _packed first
        if packed is not None:
            reply = marshal.loads(packed)
        return {**self.status_event(), "reply": reply}

    def status_event(self) -> dict:
        """Where the goal is, for ``goals/events/status``: its result without the reply (a listing of
        skills is kilobytes, and every goal publishes twice)."""
        return {"id": self.id, "goal": str(self.goal), "speaker": self.speaker, "status": self.status.value,
                "justification": str(self.justification) if self.justification is not None else None}

    def pack(self) -> None:
        """Keep the reply of a finished goal as bytes, unpacked by :meth:`result`, and let go of its
        future and cancel event: a thousand goals are remembered, and as dicts, lists and locks (a
        listing of skills is hundreds) every full garbage collection had to walk them all."""
        if self._packed is None and self.done.done():
            try:
                packed = marshal.dumps(self.reply)
            except ValueError:       # not plain data: kept as it is
                return
            self._packed = packed
            self.reply = {}
            self.done, self.cancel = _FINISHED, _PAST


class GoalManager(Component):
    name = V.GOALS
    workers = 32
    """Request threads: a waiting ``submit`` holds one for the goal's duration, and the sequencer's belief
    requests for the running goal must still find a free one."""

    def __init__(self, facts: Iterable[Compound | str] = (), name: str | None = None, roles: Roles | None = None,
                 planner: PlannerConfig | None = None):
        super().__init__(name)
        self.roles = roles if roles is not None else Roles.open()
        self.conversation = Conversation(self)
        self.planner = GoalPlanner(planner if planner is not None else PlannerConfig(), self.call)
        self.initial = [parse_term(f) if isinstance(f, str) else f for f in facts]
        self.beliefs = Beliefs(self.initial)
        self._ids = itertools.count(1)
        self._goals: dict[str, Goal] = {}
        self._recent: deque[Goal] = deque()     # the newest goals, their replies not packed yet
        self._lock = threading.Lock()
        self._queue: queue.SimpleQueue = queue.SimpleQueue()
        self._runner: threading.Thread | None = None
        self._running: Goal | None = None
        self.last_failure: dict | None = None

    # --- lifecycle ------------------------------------------------------------------------------

    def setup(self) -> None:
        self._queue = queue.SimpleQueue()
        self._runner = threading.Thread(target=self._run_goals, name=f"{self.name}-runner", daemon=True)
        self._runner.start()

    def teardown(self) -> None:
        self._queue.put(None)
        if self._runner is not None:
            self._runner.join(5.0)
            self._runner = None

    def start(self, bus) -> None:
        super().start(bus)
        # warm the bus's liveliness tracker: a client's first fail-fast request can otherwise find a live
        # component "not alive" (reported to the bus); seeing our own token means the history is in
        bus.wait_alive(self.name, timeout=2.0)

    def requests(self):
        return {"submit": self.submit, "result": self.result, "cancel": self.cancel_request,
                "beliefs": self.get_beliefs, "believes": self.believes, "believe": self.believe,
                "role": self.role_of}

    # --- requests -------------------------------------------------------------------------------

    def submit(self, msg: Message):
        goal = msg.formula("goal")
        speaker = msg.field("speaker", str, "")
        wait = msg.field("wait", bool, True)
        timeout = msg.field("timeout", (int, float), 600.0)
        utterance = msg.field("utterance", str, "")
        say = msg.field("say", list, [])
        if not all(isinstance(f, str) for f in say):
            raise MessageError(f"say must be a list of phrases, found {say!r}")
        rec = Goal(f"g{next(self._ids)}", goal, speaker, utterance=utterance, say=tuple(say))
        self.conversation.moving_on(goal, speaker)
        with self._lock:
            self._goals[rec.id] = rec
            while len(self._goals) > KEEP:
                self._goals.pop(next(iter(self._goals)))
            self._recent.append(rec)
            if len(self._recent) > LIVE_REPLIES:
                self._recent.popleft().pack()
        self._status(rec)
        observed = None if is_conversational(goal) else self.conversation.observed(rec)
        if is_conversational(goal):
            self._finish(rec, *self.conversation.answer(rec))
        elif observed is not None:           # someone else's step in a lesson: recorded, not performed
            self._finish(rec, V.Status.SUCCEEDED, V.succeeded(goal), observed)
        else:
            self._queue.put(rec)
        if not wait:
            return {"id": rec.id, "goal": str(goal), "status": rec.status.value}
        try:
            rec.done.result(timeout)
        except FutureTimeout:
            pass
        return rec.result()

    def result(self, msg: Message):
        gid = msg.text("id")
        with self._lock:
            rec = self._goals.get(gid)
        if rec is None:
            raise MessageError(f"no goal with id {gid!r}")
        try:
            rec.done.result(msg.field("timeout", (int, float), 0) or 0.0001)
        except FutureTimeout:
            pass
        return rec.result()

    def cancel_request(self, msg: Message):
        gid = msg.field("id", str, None)
        if gid is None:
            self.conversation.interrupted("cancelled")
        return {"cancelled": self.cancel_goals(gid)}

    def get_beliefs(self, msg: Message):
        return {"facts": [str(f) for f in self.beliefs.facts()]}

    def believes(self, msg: Message):
        return {"values": [self.beliefs.holds(f) for f in msg.formulas("formulas")]}

    def believe(self, msg: Message):
        added, removed = self.beliefs.assert_all(msg.formulas("formulas"))
        return {"added": [str(f) for f in added], "retracted": [str(f) for f in removed]}

    def role_of(self, msg: Message):
        """A speaker's role, so a client (the web console) can offer only what the goal manager accepts."""
        speaker = msg.field("speaker", str, "").lower()
        return {"speaker": speaker, "role": self.roles.role(speaker), "may_change": self.roles.may_change(speaker)}

    # --- statuses -------------------------------------------------------------------------------

    def _status(self, rec: Goal) -> None:
        try:
            self.emit("status", "status", rec.status_event())
        except MinidiarcError as e:
            log.debug("goals: status event: %s", e)

    def _finish(self, rec: Goal, status: V.Status, justification: Compound, reply: dict) -> None:
        rec.status, rec.justification, rec.reply = status, justification, reply
        self.conversation.finished(rec)
        if status is V.Status.FAILED and rec.goal.functor not in (V.EXPLAIN, V.ANSWER):
            self.last_failure = rec.result()
        self._status(rec)
        if not rec.done.done():
            rec.done.set_result(None)        # the waiters read rec itself

    def cancel_goals(self, gid: str | None) -> list[str]:
        """Cancel the goal ``gid`` (None: the running goal and every waiting one); the ids cancelled."""
        with self._lock:
            waiting = [g for g in self._goals.values()
                       if g.status is V.Status.ACCEPTED and not V.Status(g.status).final
                       and (gid is None or g.id == gid) and not is_conversational(g.goal)]
            running = self._running
        out = []
        for g in waiting:
            g.cancel.set()
            out.append(g.id)
        if running is not None and (gid is None or running.id == gid):
            running.cancel.set()
            try:
                self.call(V.SEQUENCER, "cancel", {"id": running.id}, timeout=2.0)
            except MinidiarcError as e:
                log.info("goals: could not cancel on the sequencer: %s", e)
            out.append(running.id)
        return out

    @property
    def running(self) -> Goal | None:
        """The action or state goal being carried out now, if any."""
        return self._running

    # --- action and state goals (the runner thread) ---------------------------------------------

    def _run_goals(self) -> None:
        while True:
            rec = self._queue.get()
            if rec is None:
                return
            if rec.cancel.is_set():
                self._finish(rec, V.Status.CANCELLED, V.cancelled(rec.goal), {})
                continue
            self._running = rec
            rec.status = V.Status.RUNNING
            self._status(rec)
            try:
                self._finish(rec, *self._carry_out(rec))
            except Exception as e:  # the runner must survive anything; the goal fails and says why
                log.exception("goals: %s failed unexpectedly", rec.goal)
                self._finish(rec, V.Status.FAILED, V.cannot(rec.goal, V.rejected(type(e).__name__)),
                             {"error": type(e).__name__, "message": str(e)})
            finally:
                self._running = None

    def _carry_out(self, rec: Goal):
        """The goal, after the actions of an accepted repair offer (the first that fails ends it)."""
        done = []
        for action in rec.plan or ():
            status, just, info = self._achieve(rec, action)
            if status is not V.Status.SUCCEEDED:
                return status, just, {**info, "plan": [str(a) for a in rec.plan], "done": done}
            done.append(str(action))
        status, just, info = self._achieve(rec, rec.goal)
        if rec.plan:
            info = {**info, "plan": [str(a) for a in rec.plan], "done": done}
        return status, just, info

    def _achieve(self, rec: Goal, goal: Compound):
        if goal.functor == V.TOGETHER:
            return self._achieve_together(rec, goal)
        try:
            found = self.call(V.ACTIONDB, "lookup", {"goal": str(goal)}).body
        except MinidiarcError as e:
            return V.Status.FAILED, from_error(goal, e, V.ACTIONDB), error_reply(e)
        if not found.get("found"):
            if not found.get("known"):
                state = self._achieve_state(rec, goal)
                if state is not None:
                    return state
            return (V.Status.FAILED, V.cannot(goal, V.not_know_how(goal.functor)),
                    {"why": found.get("why", ""), "known": bool(found.get("known"))})
        return self._achieve_action(rec, goal, found)

    def _achieve_together(self, rec: Goal, goal: Compound):
        """Steps said to be done at once ("at the same time, raise your arms and shafer raise your arms"):
        run by the sequencer as a script of that one step."""
        actors = [p.args[0] if type(p) is Compound and p.args else None for p in goal.args]
        if len(goal.args) < 2 or None in actors or len(set(actors)) < len(actors) or not is_ground(goal):
            return (V.Status.FAILED, V.cannot(goal, V.rejected("MalformedTogether")),
                    {"error": "MalformedTogether",
                     "message": "steps done at the same time must be two or more, each by a different robot"})
        if rec.cancel.is_set():
            return V.Status.CANCELLED, V.cancelled(goal), {}
        script = codec.to_dict(ActionScript(name=V.TOGETHER, steps=(goal,)))
        try:
            ran = self.call(V.SEQUENCER, "run", {"id": rec.id, "goal": str(goal), "script": script, "binding": {},
                                                 "as_of": None}, timeout=RUN_TIMEOUT).body
        except MinidiarcError as e:
            return V.Status.FAILED, from_error(goal, e, V.SEQUENCER), error_reply(e)
        info = {k: ran.get(k) for k in RUN_FIELDS}
        status = V.Status(ran["status"])
        if status is V.Status.FAILED:
            return status, V.cannot(goal, V.reason_of(parse_term(ran["justification"]))), info
        return status, V.succeeded(goal) if status is V.Status.SUCCEEDED else V.cancelled(goal), info

    def _achieve_action(self, rec: Goal, goal: Compound, found: dict, top: Compound | None = None):
        top = top if top is not None else goal
        script = codec.from_dict(found["script"], f"the script {goal.functor}")
        info = {"script": script.name, "version": found.get("version"), "goal": str(goal)}
        if script.primitive and not found.get("performable"):
            return V.Status.FAILED, V.cannot(top, V.not_capable(script.name)), info
        binding = script.binding(goal)
        pre = [substitute(f, binding) for f in script.pre]
        missing = self.beliefs.missing(pre)
        if missing:
            info = {**info, "missing": [str(f) for f in missing]}
            if goal is rec.goal and rec.plan is None and top is goal:   # the person's own goal: offer a repair
                plan = self._repair_plan(missing)
                if plan:
                    info["offer"] = [str(a) for a in plan]
                    self.conversation.ask(rec.speaker, Question("repair", goal, rec.meta(), plan=tuple(plan)))
            return V.Status.FAILED, V.cannot(top, V.not_believed(missing[0])), info
        if rec.cancel.is_set():
            return V.Status.CANCELLED, V.cancelled(top), info
        try:
            ran = self.call(V.SEQUENCER, "run", {"id": rec.id, "goal": str(goal), "script": found["script"],
                                                 "binding": {str(k): str(v) for k, v in binding.items()},
                                                 "as_of": found.get("since")}, timeout=RUN_TIMEOUT).body
        except MinidiarcError as e:
            return V.Status.FAILED, from_error(top, e, V.SEQUENCER), {**info, **error_reply(e)}
        info.update({k: ran.get(k) for k in RUN_FIELDS})
        status = V.Status(ran["status"])
        if status is V.Status.SUCCEEDED:
            self._effects(script.post, binding, info, "asserted")
            return status, V.succeeded(top), info
        if status is V.Status.CANCELLED:
            return status, V.cancelled(top), info
        self._effects(script.failure, binding, info, "asserted")
        reason = V.reason_of(parse_term(ran["justification"]))
        return status, V.cannot(top, reason), info

    def _effects(self, conds, binding: dict, info: dict, key: str) -> None:
        fs = [substitute(f, binding) for f in conds]
        added, removed = self.beliefs.assert_all(f for f in fs if is_ground(f))
        info[key] = [str(f) for f in added]
        info["retracted"] = [str(f) for f in removed]

    def _achieve_state(self, rec: Goal, goal: Compound):
        """A state goal: done if believed; else planned from the beliefs and each action carried out in
        turn (the first that fails ends it); unsolvable: said so, and nothing runs."""
        if not is_ground(goal):
            return None
        try:
            if self.beliefs.holds(goal):
                return V.Status.SUCCEEDED, V.succeeded(goal), {"already": True}
        except MinidiarcError:
            return None
        try:
            found = self.planner.plan([goal], self.beliefs.facts())
        except TypeCheckError as e:          # a predicate or constant no script or type declares
            if getattr(e, "kind", None) == "predicate":
                return None                  # neither a script nor a state: "I do not know how to ..."
            return V.Status.FAILED, V.cannot(goal, V.rejected(type(e).__name__)), error_reply(e)
        except PlanningError as e:
            return V.Status.FAILED, V.cannot(goal, V.rejected(type(e).__name__)), {**error_reply(e), "planner": True}
        except MinidiarcError as e:
            return V.Status.FAILED, from_error(goal, e, V.ACTIONDB), error_reply(e)
        if not found.found:
            return V.Status.FAILED, V.cannot(goal, V.NO_PLAN), {"unsolvable": True, "engine": found.engine}
        steps = [str(a) for a in found.steps]
        done: list[str] = []
        for action in found.steps:
            status, just, info = self._achieve(rec, action)
            if status is not V.Status.SUCCEEDED:
                return status, just, {**info, "plan": steps, "done": done}
            done.append(str(action))
        return V.Status.SUCCEEDED, V.succeeded(goal), {"plan": steps, "done": done}

    def _repair_plan(self, missing: list[Compound]) -> list[Compound] | None:
        """The planner's actions making every formula of ``missing`` believed; None when there is none
        (or the planner could not say)."""
        try:
            found = self.planner.plan(missing, self.beliefs.facts())
        except MinidiarcError as e:
            log.info("goals: no repair plan (%s)", e)
            return None
        return list(found.steps) if found.found and found.steps else None

    def agent_name(self) -> str:
        """The robot's name on the bus (how it is greeted)."""
        return getattr(self.bus, "agent", "") or ""

    def run_and_wait(self, goal: Compound, speaker: str, utterance: str, plan: tuple[Compound, ...]) -> Goal:
        """Queue ``goal`` (after ``plan``) for the runner like any action goal, and wait for it to finish."""
        run = Goal(f"g{next(self._ids)}", goal, speaker, utterance=utterance, plan=plan)
        with self._lock:
            self._goals[run.id] = run
        self._status(run)
        self._queue.put(run)
        try:
            run.done.result(RUN_TIMEOUT)
        except FutureTimeout:
            pass
        return run
