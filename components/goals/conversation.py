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
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from minidiarc.agent import vocabulary as V
from minidiarc.agent.errors import BusTimeoutError, MessageError, MinidiarcError
from minidiarc.agent.terms import Compound, Const, Var, is_ground, is_negation, parse_term, unify
from minidiarc.components.goals.justification import error_reply, from_error
from minidiarc.components.goals.lessons import Differences, Lesson, Sessions
from minidiarc.components.goals.roles import SUPERVISOR

if TYPE_CHECKING:
    from minidiarc.components.goals.manager import Goal, GoalManager

KEEPS_QUESTION = (V.ANSWER, V.DESCRIBE, V.QUERY, V.EXPLAIN, V.WHAT_CHANGED, V.LIST, V.KNOWS_HOW, V.GREET,
                  V.THANK, V.WHAT_DOING, V.WHERE)
"""Goals that leave a question asked of the speaker open (asking about things before answering)."""

KEEPS_DIFFERENCES = KEEPS_QUESTION + (V.DONE, V.STOP_LEARNING)
"""Goals that leave the differences being asked for open (besides the differences themselves)."""


@dataclass(frozen=True)
class Question:
    """A question the robot asked a speaker and waits to have answered (yes / no)."""
    kind: str                          # "keep": store a flagged change; "repair": do the plan, then the goal
    goal: Compound                     # the goal that asked it
    meta: dict
    outcome: dict | None = None        # keep: the modifier's pending outcome
    plan: tuple[Compound, ...] = ()    # repair: the actions to carry out first
    request: tuple[str, dict] | None = None   # keep: the modifier request to send again, confirmed


def is_conversational(goal: Compound) -> bool:
    return goal.functor in V.SPECIAL_GOALS


class Conversation:
    def __init__(self, manager: "GoalManager"):
        self.manager = manager
        self._questions: dict[str, Question] = {}
        self._lock = threading.Lock()
        self.last_change: dict | None = None
        self.sessions = Sessions()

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
        """A new goal from ``speaker``: an unanswered question lapses unless the goal only asks about things;
        a lesson left too long lapses; the differences being asked for lapse unless the goal is one of them;
        another speaker's order interrupts everyone else's lessons."""
        if goal.functor not in KEEPS_QUESTION:
            self.take_question(speaker)
        if self.sessions.idle(speaker):
            self.sessions.drop(speaker, "idle")
        diffs = self.sessions.current_differences(speaker)
        if diffs is not None and goal.functor not in KEEPS_DIFFERENCES and not self._is_difference(goal, diffs):
            self.sessions.drop(speaker, "interrupted", lessons=False)
        if not is_conversational(goal):
            for other in self.sessions.speakers() - {speaker}:
                self.sessions.drop(other, f"speaker:{speaker}")

    def observed(self, rec: "Goal") -> dict | None:
        """A step someone else does, said in a lesson ("I will grab it"): recorded as a step of the skill
        taught, not performed by the robot; the reply, or None when this is no such step. A teammate's step
        ("shafer, raise your arms") is no such step: it is performed (the body hands it to the teammate) and
        recorded when it succeeds, like the robot's own."""
        lesson = self.sessions.lesson(rec.speaker)
        goal = rec.goal
        if lesson is not None and goal.args and goal.args[0] == V.SELF and not self.sessions.performing(rec.speaker) \
                and not is_conversational(goal):
            return self._recorded_unperformed(lesson, goal)
        if lesson is None or is_conversational(goal) or not goal.args or goal.args[0] == V.SELF \
                or goal.functor == V.TOGETHER:
            return None
        if type(goal.args[0]) is Const and goal.args[0].name in self._teammates():
            return None
        lesson.steps.append(goal)
        lesson.touched = time.monotonic()
        return {"lesson": {"goal": str(lesson.goal), "recorded": len(lesson.steps), "observed": True}}

    def _recorded_unperformed(self, lesson: Lesson, goal: Compound) -> dict | None:
        """The robot's own step in a lesson that only records: kept when the action database knows an
        action it fits; else None, and the step is tried as usual (which says why it cannot be done)."""
        if goal.functor != V.TOGETHER:
            try:
                if not self._call(V.ACTIONDB, "lookup", {"goal": str(goal)}).get("found"):
                    return None
            except MinidiarcError:
                return None
        lesson.steps.append(goal)
        lesson.touched = time.monotonic()
        return {"lesson": {"goal": str(lesson.goal), "recorded": len(lesson.steps), "unperformed": True}}

    def _teammates(self) -> list[str]:
        """The robots the body hands steps to (none for a robot alone, or when the body does not say)."""
        try:
            return list(self._call(V.BODY, "info", timeout=2.0).get("team", ()))
        except MinidiarcError:
            return []

    def interrupted(self, why: str) -> None:
        """Every open lesson and list of differences lapses (the running goals were cancelled)."""
        for speaker in self.sessions.speakers():
            self.sessions.drop(speaker, why)

    @staticmethod
    def _is_difference(goal: Compound, diffs: Differences) -> bool:
        return (goal.functor == V.MODIFY and len(goal.args) == 3 and type(goal.args[0]) is Compound
                and goal.args[0].functor == diffs.new.functor)

    def finished(self, rec: "Goal") -> None:
        """Every goal, as it finishes: an order performed in a lesson becomes its next step; the reply says
        what lapsed since the speaker's last turn, and what is open (for reading the next utterance)."""
        lesson = self.sessions.lesson(rec.speaker)
        if lesson is not None and not is_conversational(rec.goal) and rec.plan is None and "lesson" not in rec.reply:
            if rec.status is V.Status.SUCCEEDED:
                lesson.steps.append(rec.goal)
                lesson.touched = time.monotonic()
                rec.reply = {**rec.reply, "lesson": {"goal": str(lesson.goal), "recorded": len(lesson.steps)}}
            else:
                rec.reply = {**rec.reply, "lesson": {"goal": str(lesson.goal), "recorded": None}}
        lapsed = self.sessions.take_lapsed(rec.speaker)
        if lapsed:
            rec.reply = {**rec.reply, "lapsed": [l.to_dict() for l in lapsed]}
        state = self.sessions.state(rec.speaker)
        if state:
            rec.reply = {**rec.reply, "session": state}

    # --- answering ------------------------------------------------------------------------------

    def answer(self, rec: "Goal"):
        """``(status, justification, reply)`` for the conversational goal of ``rec``."""
        goal = rec.goal
        handler = {V.DESCRIBE: self._describe, V.MODIFY: self._modify, V.LEARN: self._learn,
                   V.LIST: self._list, V.QUERY: self._query, V.EXPLAIN: self._explain,
                   V.WHAT_CHANGED: self._what_changed, V.UNDO: self._undo, V.USE_OLD: self._use_old,
                   V.ANSWER: self._answer, V.CANCEL: self._cancel_goal,
                   V.BEGIN_LEARNING: self._begin_learning, V.END_LEARNING: self._end_learning,
                   V.STOP_LEARNING: self._stop_learning, V.LIKE: self._like, V.DONE: self._done,
                   V.KNOWS_HOW: self._knows_how, V.FORGET: self._forget, V.GREET: self._greet,
                   V.THANK: self._thank, V.WHAT_DOING: self._doing, V.WHERE: self._where, V.TOLD: self._told,
                   V.TRUSTS: self._trusts, V.PERFORM_LEARNING: self._perform_learning,
                   V.RESET_SCENE: self._reset_scene}[goal.functor]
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
        diffs = self.sessions.current_differences(rec.speaker)
        if diffs is not None and self._is_difference(goal, diffs):
            return self._difference(goal, rec, diffs)
        if len(goal.args) == 4 and type(goal.args[0]) is Compound:     # "X is like Y, but ..."
            known = self._known_already(goal, goal.args[0])
            if known is not None:
                return known
        return self._change(goal, rec, "modify", {"predicate": str(goal)}, goal.args[0].functor
                            if goal.args and type(goal.args[0]) is Compound else None)

    def _learn(self, goal: Compound, rec: "Goal"):
        return self._change(goal, rec, "learn", {"predicate": str(goal)}, None)

    def _change(self, goal: Compound, rec: "Goal", kind: str, body: dict, target: str | None,
                meta: dict | None = None):
        """Send a change to the modifier: stored, or (the check found problems) asked about first."""
        name = target
        if kind == "modify" and len(goal.args) == 4 and type(goal.args[1]) is Compound:
            name = goal.args[1].functor  # "like": the base must be known
        body = {**body, "meta": meta if meta is not None else rec.meta()}
        try:
            out = dict(self._call(V.MODIFIER, kind, body, timeout=30.0))
        except MinidiarcError as e:
            return self._fail(goal, e, V.MODIFIER, name)
        if out.get("pending"):        # the check found problems: nothing stored, ask first
            self.ask(rec.speaker, Question("keep", goal, body["meta"], outcome=out, request=(kind, body)))
            return V.Status.SUCCEEDED, V.asked(V.keep_change(out["name"])), out
        if out.get("changed"):
            self.last_change = {"goal": str(goal), "outcome": out}
        return self._ok(goal, out)

    # --- teaching over several turns ------------------------------------------------------------

    def _begin_learning(self, goal: Compound, rec: "Goal"):
        _, head = self._args(goal, (2,))
        if type(head) is not Compound:
            raise MessageError(f"beginLearning needs the action to learn, found {head}")
        open_ = self.sessions.lesson_of(rec.speaker, head.functor)
        if open_ is not None:           # said again ("I am going to show you how to wave"): the same lesson
            open_.touched = time.monotonic()
            return self._ok(goal, {"lesson": {"goal": str(open_.goal), "already": True, "steps": len(open_.steps)}})
        depth = self.sessions.open_lesson(rec.speaker, Lesson(head, rec.meta()))
        outer = self.sessions.outer(rec.speaker)
        return self._ok(goal, {"lesson": {"goal": str(head), "begun": True, "depth": depth,
                                          "outer": str(outer.goal) if outer is not None else None}})

    def _end_learning(self, goal: Compound, rec: "Goal"):
        lesson = self.sessions.lesson(rec.speaker)
        said = goal.args[1] if len(goal.args) > 1 else None
        if lesson is None:
            return V.Status.FAILED, V.cannot(goal, V.NOT_LEARNING), {}
        if type(said) is Compound and said.functor != lesson.goal.functor:
            return V.Status.FAILED, V.cannot(goal, V.still_learning(lesson.goal)), {}
        if not lesson.steps:
            return V.Status.FAILED, V.cannot(goal, V.no_steps(lesson.goal)), {}
        learn = Compound(V.LEARN, (V.SELF, lesson.goal, Compound("steps", tuple(lesson.steps))))
        status, just, out = self._change(learn, rec, "learn", {"predicate": str(learn)}, None,
                                         meta={**lesson.meta, "utterance": rec.utterance or lesson.meta.get(
                                             "utterance", ""), "lesson": True})
        if status is not V.Status.SUCCEEDED:
            return status, just, out
        self.sessions.close_lesson(rec.speaker)
        outer = self.sessions.lesson(rec.speaker)
        if outer is not None:                       # the inner skill is one step of the outer one
            outer.steps.append(lesson.goal)
            outer.touched = time.monotonic()
        out = {**out, "lesson": {"goal": str(lesson.goal), "ended": True,
                                 "outer": str(outer.goal) if outer is not None else None}}
        return status, just if just.functor == "asked" else V.succeeded(goal), out

    def _stop_learning(self, goal: Compound, rec: "Goal"):
        lesson = self.sessions.close_lesson(rec.speaker)
        if lesson is not None:
            outer = self.sessions.lesson(rec.speaker)
            return self._ok(goal, {"dropped": "lesson", "goal": str(lesson.goal),
                                   "outer": str(outer.goal) if outer is not None else None})
        diffs = self.sessions.close_differences(rec.speaker)
        if diffs is not None:
            return self._ok(goal, {"dropped": "differences", "goal": str(diffs.new)})
        if self.pending_question(rec.speaker) is not None:
            return self._answer(Compound(V.ANSWER, (V.NO,)), rec)
        return self._ok(goal, {"dropped": None})

    # --- "X is like Y", and the differences asked for -------------------------------------------

    def _like(self, goal: Compound, rec: "Goal"):
        _, new, base = self._args(goal, (3,))
        if type(new) is not Compound or type(base) is not Compound:
            raise MessageError(f"likeAction needs two actions, found {goal}")
        known = self._known_already(goal, new)
        if known is not None:
            return known
        try:                                    # the base must be known, and the new side fit it
            self._call(V.MODIFIER, "like", {"target": str(new), "base": str(base), "dry_run": True}, timeout=30.0)
        except MinidiarcError as e:
            return self._fail(goal, e, V.MODIFIER, base.functor)
        self.sessions.open_differences(rec.speaker, Differences(new, base, rec.meta()))
        return V.Status.SUCCEEDED, V.asked(Compound("differences", (new,))), {"differences": "asked",
                                                                              "goal": str(new)}

    def _known_already(self, goal: Compound, new: Compound):
        """The refusal of "X is like Y" when X is already a skill ("give me the fork" is handing it over):
        making it again from Y would replace it unasked; None when X is new."""
        try:
            found = self._call(V.ACTIONDB, "lookup", {"name": new.functor})
        except MinidiarcError:
            return None                  # the change itself will meet the trouble and say it
        if not found.get("found"):
            return None
        return V.Status.FAILED, V.cannot(goal, V.rejected("AlreadyKnownError")), {
            "error": "AlreadyKnownError", "name": new.functor,
            "message": f"{new.functor} is already known; change it instead of making it again"}

    def _difference(self, goal: Compound, rec: "Goal", diffs: Differences):
        changes = [str(c) for c in diffs.changes + [goal]]
        try:
            out = self._call(V.MODIFIER, "like", {"target": str(diffs.new), "base": str(diffs.base),
                                                  "changes": changes, "dry_run": True}, timeout=30.0)
        except MinidiarcError as e:
            return self._fail(goal, e, V.MODIFIER, diffs.new.functor)
        diffs.changes.append(goal)
        diffs.touched = time.monotonic()
        return self._ok(goal, {"difference": str(goal), "count": len(diffs.changes),
                               "changes": out.get("changes", [])})

    def _done(self, goal: Compound, rec: "Goal"):
        diffs = self.sessions.current_differences(rec.speaker)
        if diffs is not None:
            self.sessions.close_differences(rec.speaker)
            like = Compound(V.LIKE, (V.SELF, diffs.new, diffs.base))
            body = {"target": str(diffs.new), "base": str(diffs.base), "changes": [str(c) for c in diffs.changes]}
            meta = {**diffs.meta, "differences": [str(c) for c in diffs.changes]}
            status, just, out = self._change(like, rec, "like", body, diffs.base.functor, meta=meta)
            return status, just if just.functor == "asked" else V.succeeded(goal), out
        if self.sessions.lesson(rec.speaker) is not None:
            return self._end_learning(Compound(V.END_LEARNING, (V.SELF,)), rec)
        return self._ok(goal, {"open": None})        # nothing was being taught: said so, nothing changes

    # --- what the robot knows -------------------------------------------------------------------

    def _knows_how(self, goal: Compound, rec: "Goal"):
        _, what = self._args(goal, (2,))
        if type(what) is not Compound:
            raise MessageError(f"knowsHow needs an action, found {what}")
        try:
            found = self._call(V.ACTIONDB, "lookup", {"goal": str(what)})
        except MinidiarcError as e:
            return self._fail(goal, e, V.ACTIONDB, what.functor)
        knows = bool(found.get("found")) and (not found.get("primitive") or bool(found.get("performable")))
        return self._ok(goal, {"knows": knows, "goal": str(what), "known": bool(found.get("known")),
                               "primitive": bool(found.get("primitive")), "why": found.get("why", "")})

    def _forget(self, goal: Compound, rec: "Goal"):
        return self._named_change(goal, rec, "forget")

    def _greet(self, goal: Compound, rec: "Goal"):
        kind = goal.args[1] if len(goal.args) > 1 and type(goal.args[1]) is Const else None
        return self._ok(goal, {"greeting": True, "robot": self.manager.agent_name(),
                               "farewell": kind == Const("goodbye"),       # greet(self,goodbye): taking leave
                               "social": kind.name if kind is not None else "hello"})

    def _thank(self, goal: Compound, rec: "Goal"):
        return self._ok(goal, {"thanked": True})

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

    def _where(self, goal: Compound, rec: "Goal"):
        """Where an object is — on, in, beside something, or held by someone — as the world shows it when
        the body can tell (as a question about a state is answered), else as believed."""
        obj = goal.args[-1]
        patterns = [Compound(p, (obj, Var("x"))) for p in V.LOCATIONS] + [Compound("holding", (Var("a"), obj))]
        facts = []
        try:
            seen = self._call(V.BODY, "facts", timeout=5.0)["facts"]
        except (MinidiarcError, KeyError, TypeError):
            seen = ()                   # a body that cannot tell (or does not answer): what is believed
        for text in seen:
            f = parse_term(text)
            if any(unify(p, f) is not None for p in patterns):
                facts.append(text)
        if not facts:
            beliefs = self.manager.beliefs
            facts = [str(f) for p in patterns for f in beliefs.query(p)]
        return self._ok(goal, {"object": str(obj), "facts": facts})

    def _told(self, goal: Compound, rec: "Goal"):
        """A fact a person tells the robot, believed at once: what the robot acts on, checks its
        pre-conditions against and explains its failures by (the world is what it sees when asked)."""
        _, f = self._args(goal, (2,))
        if type(f) is not Compound or not is_ground(f):
            raise MessageError(f"toldThat needs a fact without variables, found {f}")
        added, removed = self.manager.beliefs.assert_all([f])
        try:                            # what the robot sees of it, when its body can tell
            seen = self._call(V.BODY, "holds", {"formula": str(f)}, timeout=2.0).get("value")
        except MinidiarcError:
            seen = None
        return self._ok(goal, {"told": str(f), "added": [str(x) for x in added],
                               "retracted": [str(x) for x in removed], "seen": seen if type(seen) is bool else None})

    def _perform_learning(self, goal: Compound, rec: "Goal"):
        """Whether the speaker's lessons perform each step as it is taught (a demonstration, recorded if it
        succeeds) or only record it, once it names an action the robot knows."""
        perform = not (len(goal.args) > 1 and goal.args[1] == V.NO)
        self.sessions.set_performing(rec.speaker, perform)
        return self._ok(goal, {"perform": perform, "learning": self.sessions.lesson(rec.speaker) is not None})

    def _trusts(self, goal: Compound, rec: "Goal"):
        """Whether the robot believes the speaker, or the person asked about (it believes whoever tells it
        something), and whether they may change its skills (a supervisor); asked who: the supervisors."""
        roles = self.manager.roles
        who = goal.args[1] if len(goal.args) > 1 else Const(rec.speaker or "someone")
        if type(who) is Var:
            return self._ok(goal, {"trusts": "anyone", "supervisors": roles.supervisors(),
                                   "anyone_may_change": roles.default == SUPERVISOR})
        name = who.name if type(who) is Const else str(who)
        return self._ok(goal, {"trusts": True, "person": name, "may_change": roles.may_change(name)})

    def _doing(self, goal: Compound, rec: "Goal"):
        """The action goal the runner is carrying out now (asked while it runs), and who asked for it."""
        running = self.manager.running
        if running is None:
            return self._ok(goal, {"doing": None})
        return self._ok(goal, {"doing": str(running.goal), "for": running.speaker})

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
        return self._named_change(goal, rec, "use_version")

    def _named_change(self, goal: Compound, rec: "Goal", request: str):
        """A change of the action database's versions of one name (``GOAL(self,NAME)``): forget it, go
        back to an old version."""
        _, what = self._args(goal, (2,))
        name = what.name if type(what) is Const else getattr(what, "functor", None)
        if name is None:
            raise MessageError(f"{goal.functor} needs the name of an action, found {what}")
        try:
            out = dict(self._call(V.ACTIONDB, request, {"name": name, "meta": rec.meta()}))
        except MinidiarcError as e:
            return self._fail(goal, e, V.ACTIONDB, name)
        if not out.get("unchanged"):
            self.last_change = {"goal": str(goal), "outcome": out}
        return self._ok(goal, out)

    def _answer(self, goal: Compound, rec: "Goal"):
        (what,) = self._args(goal, (1,))
        question = self.take_question(rec.speaker)
        if question is None and self.sessions.current_differences(rec.speaker) is not None:
            if what == V.YES:            # "Any other differences?" "Yes."
                return self._ok(goal, {"differences": "asked"})
            return self._done(Compound(V.DONE, (V.SELF,)), rec)
        if question is None:
            return (V.Status.FAILED, V.cannot(goal, V.NOTHING_TO_CONFIRM), {"message": "nothing to confirm"})
        if what != V.YES:
            dropped = {"answered": question.kind, "dropped": True, "goal": str(question.goal)}
            if question.outcome is not None:
                dropped["name"] = question.outcome.get("name")
            return self._ok(goal, dropped)
        if question.kind == "keep":
            meta = {**question.meta, "confirmed_by": rec.speaker, "answer": rec.id}
            kind, body = question.request or ("modify", {"predicate": str(question.goal)})
            try:
                out = dict(self._call(V.MODIFIER, kind, {**body, "meta": meta, "confirmed": True}, timeout=30.0))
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

    def _reset_scene(self, goal: Compound, rec: "Goal"):
        """"Put everything back": what runs is stopped, then the body lays the scene out again."""
        self.manager.cancel_goals(None)
        try:
            self._call(V.BODY, "reset", {}, timeout=60.0)
        except MinidiarcError as e:
            return self._fail(goal, e, V.BODY)
        return self._ok(goal, {"reset": True})

    def _cancel_goal(self, goal: Compound, rec: "Goal"):
        self.interrupted("cancelled")
        return self._ok(goal, {"cancelled": self.manager.cancel_goals(None)})
