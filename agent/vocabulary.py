"""The goal and justification vocabulary: the predicates the components and the language component share.

Goals reach the goal manager as canonical predicates; what it answers carries a *justification*, one
more predicate, which the language component turns into English. This module is the one place where
these names are spelled, with a builder per justification so that no component writes them by hand:

==========================================  =====================================================
``succeeded(GOAL)``                          the goal was achieved
``cancelled(GOAL)``                          the goal was cancelled before it finished
``cannot(GOAL,because(REASON))``             it failed; REASON is one of the following
``not(F)``                                   a pre-condition F is not believed (the paper's case 4)
``not(knowHow(self,NAME))``                  no script or primitive NAME fits the goal
``failed(STEP,R)``                           a step failed; R is the body's reason
``violated(F)``                              an operating condition F stopped holding
``notResponding(COMPONENT)``                 a component (``body``, ``actiondb`` ...) is gone
``not(capable(self,NAME))``                  the body has no such primitive
``rejected(ERROR)``                          a modification or teaching was refused; ERROR names
                                             the kernel's error class (``NoMatchError``)
``nothingToConfirm``                         ``answer(yes)`` with no question pending
``not(hasRole(SPEAKER,supervisor))``         an admin goal (modify, teach, undo, use an old
                                             version) from a speaker without the role
==========================================  =====================================================

A goal answered with a question carries ``asked(QUESTION)`` instead of ``succeeded(GOAL)``:
``asked(keepChange(NAME))`` when a modification would break something and waits for ``answer(yes)`` /
``answer(no)``.

The design choice: justifications are plain terms (printable, parseable, comparable), not classes, so
they travel over the bus as canonical text and the tests compare them with ``==``.
"""

from __future__ import annotations

import enum
import re

from .terms import Compound, Const, Term, negate, parse_term

SELF = Const("self")

# --- component names (the bus keys ``minidiarc/<agent>/<name>/...``) ---------------------------------

ACTIONDB = "actiondb"
MODIFIER = "modifier"
GOALS = "goals"
SEQUENCER = "sequencer"
BODY = "body"
NL = "nl"
COMPONENTS = (ACTIONDB, MODIFIER, GOALS, SEQUENCER, BODY, NL)

# --- goal functors the goal manager handles itself -----------------------------------------------------

DESCRIBE = "describeAction"
MODIFY = "modifyAction"
LEARN = "learnAction"
LIST = "listActions"
QUERY = "queryState"
EXPLAIN = "explainFailure"
WHAT_CHANGED = "whatChanged"
UNDO = "undo"
USE_OLD = "useOldVersion"
ANSWER = "answer"
CANCEL = "cancel"
BEGIN_LEARNING = "beginLearning"
"""``beginLearning(self,GOAL)``: "I will teach you how to nod" — the following instructions are its steps."""
END_LEARNING = "endLearning"
"""``endLearning(self,GOAL)``: "that is how you nod" — the lesson's steps are taught as GOAL."""
STOP_LEARNING = "stopLearning"
"""``stopLearning(self)``: "never mind", "stop teaching" — the open lesson or list of differences is dropped."""
LIKE = "likeAction"
"""``likeAction(self,NEW,BASE)``: "X is like Y" said without a difference: the differences are asked for."""
DONE = "done"
"""``done(self)``: "that is all" — the differences (or the lesson) are complete."""
KNOWS_HOW = "knowsHow"
"""``knowsHow(self,GOAL)``: "do you know how to X", "can you X"."""
FORGET = "forgetAction"
"""``forgetAction(self,NAME)``: "forget how to X"."""
RESET_SCENE = "resetScene"
"""``resetScene(self)``: "put everything back" — the body lays its scene out again as at the start; skills
and beliefs stay."""
GREET = "greet"
THANK = "thank"
WHERE = "whereIs"
"""``whereIs(self,OBJ)``: "where is the knife?" — what is believed of where it is, or who holds it."""
LOCATIONS = ("on", "in", "left_of", "right_of")
"""The relations that say where an object is (the object first)."""
WHAT_DOING = "whatDoing"
"""``whatDoing(self)``: "what are you doing?" — the action goal being carried out, if any."""
TOLD = "toldThat"
"""``toldThat(self,F)``: "the knife is on the table", "you are holding the knife" — a fact a person tells the
robot, believed at once; ``toldThat(self,not(F))`` ("forget that ...") is no longer believing F."""
TRUSTS = "trusts"
"""``trusts(self)``: "do you trust me?" — whether the robot believes the speaker and may be changed by them;
``trusts(self,P)``: the same of person P ("do you trust Andy?"); ``trusts(self,?x)``: "who do you trust?"."""
PERFORM_LEARNING = "performWhileLearning"
"""``performWhileLearning(self,yes|no)``: "do each step as I teach it" / "just remember the steps" — whether a
lesson's steps are performed as they are taught (by default) or only recorded."""
TOGETHER = "together"
"""A script step ``together(S1,...,Sn)``: its parts (steps for different robots) at the same time."""
SPECIAL_GOALS = (DESCRIBE, MODIFY, LEARN, LIST, QUERY, EXPLAIN, WHAT_CHANGED, UNDO, USE_OLD, ANSWER, CANCEL,
                 BEGIN_LEARNING, END_LEARNING, STOP_LEARNING, LIKE, DONE, KNOWS_HOW, FORGET, GREET, THANK,
                 WHAT_DOING, WHERE, TOLD, TRUSTS, PERFORM_LEARNING, RESET_SCENE)
ADMIN_GOALS = (MODIFY, LEARN, UNDO, USE_OLD, BEGIN_LEARNING, END_LEARNING, LIKE, FORGET)
"""Goals that change the robot's skills: only a supervisor may give them (DIARC's admin goals)."""
YES = Const("yes")
NO = Const("no")


class Status(str, enum.Enum):
    """Where a goal is; published on ``goals/events/status``."""

    ACCEPTED = "accepted"
    """Received and queued behind the goal that is running."""
    RUNNING = "running"
    """Being carried out."""
    SUCCEEDED = "succeeded"
    """Done; its success post-conditions are believed."""
    FAILED = "failed"
    """Not done; the justification says why."""
    CANCELLED = "cancelled"
    """Stopped on request."""

    @property
    def final(self) -> bool:
        return self in (Status.SUCCEEDED, Status.FAILED, Status.CANCELLED)


# --- justifications ----------------------------------------------------------------------------------

def _c(name: str) -> Const:
    return Const(name)


def succeeded(goal: Compound) -> Compound:
    return Compound("succeeded", (goal,))


def cancelled(goal: Compound) -> Compound:
    return Compound("cancelled", (goal,))


def cannot(goal: Compound, reason: Term) -> Compound:
    """``cannot(GOAL,because(REASON))``."""
    return Compound("cannot", (goal, Compound("because", (reason,))))


def not_believed(formula: Compound) -> Compound:
    """The reason for a pre-condition that is not believed: ``not(F)`` (``F`` for ``not(F)``)."""
    return negate(formula)


def not_know_how(name: str) -> Compound:
    return Compound("not", (Compound("knowHow", (SELF, _c(name))),))


def not_capable(name: str) -> Compound:
    return Compound("not", (Compound("capable", (SELF, _c(name))),))


def failed(step: Compound, reason: Compound) -> Compound:
    return Compound("failed", (step, reason))


def violated(formula: Compound) -> Compound:
    return Compound("violated", (formula,))


def not_responding(component: str) -> Compound:
    return Compound("notResponding", (_c(component),))


_ERROR_NAME = re.compile(r"[A-Za-z0-9_]+\Z")


def rejected(error_kind: str) -> Compound:
    """``rejected(NoMatchError)``: a modification or teaching was refused by the kernel."""
    return Compound("rejected", (_c(error_kind if _ERROR_NAME.match(error_kind or "") else "Error"),))


def not_permitted(speaker: str, role: str = "supervisor") -> Compound:
    """``not(hasRole(andy,supervisor))``: the reason an admin goal from ``speaker`` is refused."""
    who = speaker.lower() if speaker and _NAME.match(speaker.lower()) else "someone"
    return Compound("not", (Compound("hasRole", (_c(who), _c(role))),))


def asked(question: Compound) -> Compound:
    """``asked(Q)``: the goal was answered with a question the person has to answer (yes / no)."""
    return Compound("asked", (question,))


def keep_change(name: str) -> Compound:
    return Compound("keepChange", (_c(name),))


_NAME = re.compile(r"[a-z][A-Za-z0-9_]*\Z")

NOTHING_TO_CONFIRM = Const("nothingToConfirm")
NOT_LEARNING = Const("notLearning")
"""The reason "that is how you nod" fails when no lesson is open."""


def still_learning(goal: Compound) -> Compound:
    """``stillLearning(G)``: a lesson ended by another name while G's is open."""
    return Compound("stillLearning", (goal,))


def no_steps(goal: Compound) -> Compound:
    """``noSteps(G)``: a lesson ended before any step was shown."""
    return Compound("noSteps", (goal,))


NO_PLAN = Const("noPlan")
"""The reason a state goal fails when the planner finds no way to make it true: ``cannot(F,because(noPlan))``."""
CANCELLED_REASON = Const("cancelled")
"""The reason a step carries when it was stopped by a cancel (the goal's justification is ``cancelled(G)``)."""


def reason_of(justification: Term) -> Term | None:
    """REASON of ``cannot(G,because(REASON))``, else None."""
    if (type(justification) is Compound and justification.functor == "cannot" and len(justification.args) == 2
            and type(justification.args[1]) is Compound and justification.args[1].functor == "because"
            and len(justification.args[1].args) == 1):
        return justification.args[1].args[0]
    return None


def parse(text: str) -> Term:
    """A justification or goal from its canonical text."""
    return parse_term(text)
