"""The conversational goals: answered at once on a request thread, also while an action goal runs.

The vocabulary of :mod:`minidiarc.agent.vocabulary` — describe, modify, learn, list, query, explain, what
changed, undo, use an old version, answer, cancel — is handled here, apart from carrying out goals (the
manager's runner). A :class:`Conversation` belongs to one :class:`~.manager.GoalManager` and reaches the
other components through it. It keeps what a dialogue needs between turns: the question asked of each
speaker (:class:`Question`) and the last change made.

Trust: the admin goals (modify, teach, undo, use an old version) are refused unless the speaker is a
supervisor (:class:`~.roles.Roles`), with ``cannot(G,because(not(hasRole(S,supervisor))))``; a change the
modifier's consistency check flags is not stored but asked about (``asked(keepChange(NAME))``), and
``answer(yes)`` stores it, ``answer(no)`` drops it.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from minidiarc.agent import vocabulary as V
from minidiarc.agent.errors import BusTimeoutError, MessageError, MinidiarcError
from minidiarc.agent.terms import Compound, Const, Var, is_ground, is_negation, parse_term, unify
from minidiarc.components.goals.justification import error_reply, from_error

if TYPE_CHECKING:
    from minidiarc.components.goals.manager import Goal, GoalManager

KEEPS_QUESTION = (V.ANSWER, V.DESCRIBE, V.QUERY, V.EXPLAIN, V.WHAT_CHANGED, V.LIST)
"""Goals that leave a question asked of the speaker open (asking about things before answering)."""


@dataclass(frozen=True)
class Question:
    """A question the robot asked a speaker and waits to have answered (yes / no)."""
    kind: str                          # "keep": store a flagged change; "repair": do the plan, then the goal
    goal: Compound                     # the goal that asked it
    meta: dict
    outcome: dict | None = None        # keep: the modifier's pending outcome
    plan: tuple[Compound, ...] = ()    # repair: the actions to carry out first


def is_conversational(goal: Compound) -> bool:
    return goal.functor in V.SPECIAL_GOALS


class Conversation:
    def __init__(self, manager: "GoalManager"):
        self.manager = manager
        self._questions: dict[str, Question] = {}
        self._lock = threading.Lock()
        self.last_change: dict | None = None

    # --- questions ------------------------------------------------------------------------------

    def ask(self, speaker: str, question: Question) -> None:
        """Keep ``question`` for ``speaker``; it replaces one left unanswered."""
        with self._lock:
            self._questions[speaker] = question

    def take_question(self, speaker: str) -> Question | None:
        with self._lock:
            return self._questions.pop(speaker, None)

    def pending_question(self, speaker: str) -> Question | None:
        with self._lock:
            return self._questions.get(speaker)

    def moving_on(self, goal: Compound, speaker: str) -> None:
        """A new goal from ``speaker``: an unanswered question lapses unless the goal only asks about things."""
        if goal.functor not in KEEPS_QUESTION:
            self.take_question(speaker)

    # --- answering ------------------------------------------------------------------------------

    def answer(self, rec: "Goal"):
        """``(status, justification, reply)`` for the conversational goal of ``rec``."""
        goal = rec.goal
        handler = {V.DESCRIBE: self._describe, V.MODIFY: self._modify, V.LEARN: self._learn,
                   V.LIST: self._list, V.QUERY: self._query, V.EXPLAIN: self._explain,
                   V.WHAT_CHANGED: self._what_changed, V.UNDO: self._undo, V.USE_OLD: self._use_old,
                   V.ANSWER: self._answer, V.CANCEL: self._cancel_goal}[goal.functor]
        roles = self.manager.roles
        if goal.functor in V.ADMIN_GOALS and not roles.may_change(rec.speaker):
            return (V.Status.FAILED, V.cannot(goal, V.not_permitted(rec.speaker)),
                    {"error": "NotPermitted", "speaker": rec.speaker, "role": roles.role(rec.speaker),
                     "message": f"only a supervisor may change skills; {rec.speaker or 'this speaker'} is "
                                f"a {roles.role(rec.speaker)}"})
        try:
            return handler(goal, rec)
        except MinidiarcError as e:
            return V.Status.FAILED, V.cannot(goal, V.rejected(type(e).__name__)), error_reply(e)

    def _call(self, component: str, kind: str, body: dict | None = None, timeout: float = 5.0) -> dict:
        return self.manager.call(component, kind, body, timeout=timeout).body

    def _ok(self, goal: Compound, reply: dict):
        return V.Status.SUCCEEDED, V.succeeded(goal), reply

    def _fail(self, goal: Compound, e: MinidiarcError, component: str, name: str | None = None):
        return V.Status.FAILED, from_error(goal, e, component, name), error_reply(e)

    @staticmethod
    def _args(goal: Compound, n: tuple[int, ...]) -> tuple:
        if len(goal.args) not in n:
            raise MessageError(f"{goal.functor} takes {' or '.join(map(str, n))} argument(s), {goal} has "
                               f"{len(goal.args)}")
        return goal.args

    def _describe(self, goal: Compound, rec: "Goal"):
        _, what = self._args(goal, (2,))
        if type(what) is Var:
            raise MessageError(f"describeAction needs the action to describe, found {what}")
        name = what.name if type(what) is Const else what.functor
        body: dict[str, Any] = {"name": name}
        if type(what) is Compound and what.args:
            body = {"goal": str(what), "partial": True}
        try:
            found = self._call(V.ACTIONDB, "lookup", body)
        except MinidiarcError as e:
            return self._fail(goal, e, V.ACTIONDB, name)
        if not found.get("found"):
            return V.Status.FAILED, V.cannot(goal, V.not_know_how(name)), {"why": found.get("why", "")}
        return self._ok(goal, {"script": found["script"], "goal": str(what), "binding": found.get("binding", {}),
                               "version": found.get("version"), "primitive": found.get("primitive")})

    def _modify(self, goal: Compound, rec: "Goal"):
        return self._change(goal, rec, "modify", goal.args[0].functor
                            if goal.args and type(goal.args[0]) is Compound else None)

    def _learn(self, goal: Compound, rec: "Goal"):
        return self._change(goal, rec, "learn", None)

    def _change(self, goal: Compound, rec: "Goal", kind: str, target: str | None):
        name = target
        if kind == "modify" and len(goal.args) == 4 and type(goal.args[1]) is Compound:
            name = goal.args[1].functor  # "like": the base must be known
        try:
            out = dict(self._call(V.MODIFIER, kind, {"predicate": str(goal), "meta": rec.meta()}, timeout=30.0))
        except MinidiarcError as e:
            return self._fail(goal, e, V.MODIFIER, name)
        if out.get("pending"):        # the check found problems: nothing stored, ask first
            self.ask(rec.speaker, Question("keep", goal, rec.meta(), outcome=out))
            return V.Status.SUCCEEDED, V.asked(V.keep_change(out["name"])), out
        if out.get("changed"):
            self.last_change = {"goal": str(goal), "outcome": out}
        return self._ok(goal, out)

    def _list(self, goal: Compound, rec: "Goal"):
        try:
            return self._ok(goal, dict(self._call(V.ACTIONDB, "list")))
        except MinidiarcError as e:
            return self._fail(goal, e, V.ACTIONDB)

    def _query(self, goal: Compound, rec: "Goal"):
        _, f = self._args(goal, (2,))
        if type(f) is not Compound:
            raise MessageError(f"queryState needs a formula such as holding(self,?x), found {f}")
        beliefs = self.manager.beliefs
        inner = f.args[0] if is_negation(f) else f
        reply: dict[str, Any] = {"formula": str(f)}
        world_known = None
        try:
            world_known = inner.functor in self._call(V.BODY, "info", timeout=2.0).get("predicates", ())
        except MinidiarcError as e:
            reply["world_error"] = str(V.not_responding(V.BODY)) if isinstance(e, BusTimeoutError) else str(e)
        reply["world_known"] = bool(world_known)
        if is_ground(f):
            reply["believed"] = beliefs.holds(f)
            reply["world"] = None
            if world_known:
                try:
                    reply["world"] = self._call(V.BODY, "holds", {"formula": str(f)}, timeout=5.0)["value"]
                except MinidiarcError as e:
                    reply["world_error"] = str(e)
            return self._ok(goal, reply)
        if is_negation(f):
            raise MessageError(f"a query with variables must be positive, found {f}")
        reply["believed"] = [str(b) for b in beliefs.query(f)]
        reply["world"] = None
        if world_known:
            try:
                facts = self._call(V.BODY, "facts", timeout=5.0)["facts"]
                reply["world"] = [t for t in facts if unify(f, parse_term(t)) is not None]
            except MinidiarcError as e:
                reply["world_error"] = str(e)
        return self._ok(goal, reply)

    def _explain(self, goal: Compound, rec: "Goal"):
        last = self.manager.last_failure
        if last is None:
            return self._ok(goal, {"failure": None})
        return V.Status.SUCCEEDED, parse_term(last["justification"]), {"failure": last}

    def _what_changed(self, goal: Compound, rec: "Goal"):
        return self._ok(goal, {"change": self.last_change})

    def _undo(self, goal: Compound, rec: "Goal"):
        args = self._args(goal, (1, 2))
        body = {"meta": rec.meta()}
        name = None
        if len(args) == 2:
            name = args[1].name if type(args[1]) is Const else getattr(args[1], "functor", None)
            if name is None:
                raise MessageError(f"undo needs the name of an action, found {args[1]}")
            body["name"] = name
        try:
            out = dict(self._call(V.ACTIONDB, "undo", body))
        except MinidiarcError as e:
            return self._fail(goal, e, V.ACTIONDB, name)
        self.last_change = {"goal": str(goal), "outcome": out}
        return self._ok(goal, out)

    def _use_old(self, goal: Compound, rec: "Goal"):
        _, what = self._args(goal, (2,))
        name = what.name if type(what) is Const else getattr(what, "functor", None)
        if name is None:
            raise MessageError(f"useOldVersion needs the name of an action, found {what}")
        try:
            out = dict(self._call(V.ACTIONDB, "use_version", {"name": name, "meta": rec.meta()}))
        except MinidiarcError as e:
            return self._fail(goal, e, V.ACTIONDB, name)
        if not out.get("unchanged"):
            self.last_change = {"goal": str(goal), "outcome": out}
        return self._ok(goal, out)

    def _answer(self, goal: Compound, rec: "Goal"):
        (what,) = self._args(goal, (1,))
        question = self.take_question(rec.speaker)
        if question is None:
            return (V.Status.FAILED, V.cannot(goal, V.NOTHING_TO_CONFIRM), {"message": "nothing to confirm"})
        if what != V.YES:
            dropped = {"answered": question.kind, "dropped": True, "goal": str(question.goal)}
            if question.outcome is not None:
                dropped["name"] = question.outcome.get("name")
            return self._ok(goal, dropped)
        if question.kind == "keep":
            meta = {**question.meta, "confirmed_by": rec.speaker, "answer": rec.id}
            try:
                out = dict(self._call(V.MODIFIER, "modify", {"predicate": str(question.goal), "meta": meta,
                                                             "confirmed": True}, timeout=30.0))
            except MinidiarcError as e:
                return self._fail(goal, e, V.MODIFIER, question.outcome.get("name") if question.outcome else None)
            if out.get("changed"):
                self.last_change = {"goal": str(question.goal), "outcome": out}
            return self._ok(goal, {"answered": "keep", "goal": str(question.goal), "outcome": out})
        # a repair: the plan, then the goal, on the runner like any action goal
        run = self.manager.run_and_wait(question.goal, rec.speaker, rec.utterance, question.plan)
        reply = {"answered": "repair", "goal": str(question.goal), "plan": [str(a) for a in question.plan],
                 "run": run.id, **(run.reply or {})}
        return run.status, run.justification, reply

    def _cancel_goal(self, goal: Compound, rec: "Goal"):
        return self._ok(goal, {"cancelled": self.manager.cancel_goals(None)})
