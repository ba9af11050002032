"""A conversation with a team: who each utterance is for, and who answers.

A robot's name at the start or end of an utterance addresses it ("shafer, do a squat", "do a squat
shafer"); otherwise it goes to the robot this speaker last addressed (the team's first robot before
that); "hello shafer" addresses and greets. A name at the end without a comma may be an argument
("do the dance with shafer"): it addresses only when the whole utterance is not understood and the
rest is.
While a speaker teaches a robot a lesson, a teammate named in an utterance to it is the actor of the
lesson's next step ("shafer, raise your arms": dempster records and has shafer perform raise(shafer,arms)).
"Both of you raise your arms" (a team of two; "all of you" for more) is the step done by the listener and
its teammates at the same time: together(raise(self,arms),raise(shafer,arms)).
Every reply starts with who answers ("Shafer: OK."); an order done by several at once is answered by each
("Dempster: Ok." and "Shafer: Ok.", a line each) when it went well, and by the one that led it when not. Formulas asked of the world or of beliefs name the
robot (``standing(shafer)``); each is put to that robot as ``self``.
"""

from __future__ import annotations

import re
import shutil
import tempfile
from dataclasses import replace
from pathlib import Path
from typing import Iterable, Mapping

from minidiarc.agent import vocabulary as V
from minidiarc.agent.component import Component
from minidiarc.agent.errors import MinidiarcError
from minidiarc.agent.messages import Message
from minidiarc.agent.script import ActionScript
from minidiarc.agent.terms import Compound
from minidiarc.app.addressing import address, proper
from minidiarc.app.dialogue import DialogueBase, Dialogue
from minidiarc.app.reply import Reply
from minidiarc.app.team import FRONT, Team, TeamConfig, as_robot, names_in, prepare_stores


_EVERY = re.compile(r"\s*(both\s+of\s+you|you\s+both|you\s+two|all\s+of\s+you|you\s+all|everyone|everybody|"
                    r"every\s+robot|all\s+robots|robots|team)\s*,?\s+(.+?)\s*[.!]*\s*\Z", re.I | re.S)
"""'both of you raise your arms' (a team of two), 'all of you ...', 'everyone, ...': the listener and its
teammates at once."""
_PAIR = ("both of you", "you both", "you two")
_NAMES = re.compile(r"\s*([A-Za-z][A-Za-z0-9_]*(?:\s*,\s*[A-Za-z][A-Za-z0-9_]*)*\s*,?\s+and\s+[A-Za-z][A-Za-z0-9_]*)"
                    r"\s*,\s*(.+?)\s*[.!]*\s*\Z", re.S)
"""'Dempster and Shafer, crouch': the robots named, at once."""


_CAN_NAME = re.compile(r"\s*(can|could|will|would)\s+([A-Za-z][A-Za-z0-9_]*)\s+(.+)", re.I | re.S)
"""'Can Dempster stand?': asked of Dempster, as 'Dempster, can you stand?'."""


def _at_once(order: str, mates: list[str]) -> str:
    """The order for the listener and each mate at the same time."""
    return "at the same time, " + " and ".join([order] + [f"have {m} {order}" for m in mates])


def _named_robots(text: str, robots: list[str]) -> tuple[list[str], str] | None:
    """The robots named before the order ("Dempster and Shafer, crouch"), when each is one of the team's and
    there are two or more; None otherwise."""
    m = _NAMES.match(text)
    if m is None:
        return None
    names = [n.lower() for n in re.split(r"\s*,\s*|\s+and\s+", m.group(1).strip()) if n]
    if len(names) < 2 or len(set(names)) != len(names) or any(n not in robots for n in names):
        return None
    return names, m.group(2)


class TeamDialogue(DialogueBase):
    def __init__(self, team: Team, scratch: Path | None = None):
        self.team = team
        self._scratch = scratch
        self._last: dict[str, str] = {}
        self._teaching: dict[str, str] = {}
        """The robot each speaker has a lesson open with: a teammate named in it is a step of the lesson
        ("shafer, raise your arms" while teaching dempster to dance with shafer), not an order to shafer."""
        self.views = {r: Dialogue(a, Path(a.config["db"])) for r, a in team.agents.items()}
        """Each robot's own dialogue (never closed by itself: the team stops the agents)."""
        self.answered: str = team.robots[0]
        """The robot that answered last (whose store a transcript's ``script:`` check reads)."""

    @classmethod
    def open(cls, team: TeamConfig, *, scripts: Iterable[ActionScript] = (), facts: Iterable = (),
             processes: bool = False, fresh: bool = False, roles: Mapping[str, str] | None = None,
             db: str | Path | None = None, **options) -> "TeamDialogue":
        """Start the team. ``fresh``: scratch copies of the store (``db`` or the shipped scripts) with
        ``scripts`` added, removed on :meth:`close`."""
        scratch = Path(tempfile.mkdtemp(prefix="minidiarc-team-")) if fresh or scripts else None
        base = Path(db) if db is not None else (Path(team.db) if team.db else None)
        try:
            stores = prepare_stores(team, base, scratch, scripts)
            running = Team.start(team, stores, facts=facts, roles=roles, processes=processes, **options)
        except BaseException:
            if scratch is not None:
                shutil.rmtree(scratch, ignore_errors=True)
            raise
        return cls(running, scratch)

    @property
    def robots(self) -> list[str]:
        return self.team.robots

    def current(self, speaker: str) -> str:
        return self._last.get(speaker, self.robots[0])

    # --- talking ------------------------------------------------------------------------------------

    def say(self, text: str, speaker: str = "brad", robot: str | None = None) -> Reply:
        """``robot`` addresses the utterance as a name in it would (``minidiarc say --robot``)."""
        speaker = speaker.lower()
        if robot is not None and robot.lower() not in self.robots:
            return Reply(f"There is no robot called {proper(robot)} here.", None, False, "unknown-robot")
        asked = _CAN_NAME.match(text)
        if asked and asked.group(2).lower() in self.robots:
            text = f"{asked.group(2)}, {asked.group(1)} you {asked.group(3)}"
        a = address(text, self.robots)
        listener = self.current(speaker)
        named = a.robot is not None and not a.trailing
        together = _EVERY.match(a.text if named else text)
        group = _named_robots(text, self.robots) if together is None else None
        mates: list[str] = []
        if together and (" ".join(together.group(1).lower().split()) not in _PAIR or len(self.robots) == 2):
            listener = (robot.lower() if robot else None) or (a.robot if named else listener)
            mates = [r for r in self.robots if r != listener]    # "both of you raise your arms": at once
            text = _at_once(together.group(2), mates)
            a = address(text, ())
        elif group is not None:                                  # "Dempster and Shafer, crouch"
            listener, mates, order = group[0][0], list(group[0][1:]), group[1]
            text = _at_once(order, mates)
            a = address(text, ())
        to, said = None, text
        if a.unknown:
            if a.greeting or (not self._understood(listener, text, speaker)
                              and self._understood(listener, a.text, speaker)):
                return Reply(f"There is no robot called {proper(a.unknown)} here.", None, False, "unknown-robot")
        elif a.robot and a.trailing and (self._mentions(listener, text, speaker, a.robot)
                                         or not self._understood(a.robot, a.text, speaker)):
            pass   # the name is an argument: "do the dance with shafer" (not "thank you shafer")
        elif a.robot and a.robot != listener and a.text and self._teaching.get(speaker) == listener:
            said = f"have {a.robot} {a.text}"   # a teammate's step of the lesson open at the listener
        elif a.robot or a.greeting:
            to, said = a.robot, a.text
        to = (robot.lower() if robot else None) or to or listener
        self._last[speaker] = to
        self.answered = to
        if a.greeting and not a.unknown:
            return Reply(f"{proper(to)}: Hello, {proper(speaker)}.", None, True, V.Status.SUCCEEDED.value, robot=to)
        reply = self.views[to].say(said, speaker)
        if reply.status == "error":    # its language component or goal manager did not answer
            return Reply(f"{proper(to)} is not responding.", None, False, "not-responding", robot=to)
        if (reply.session or {}).get("learning"):
            self._teaching[speaker] = to
        elif self._teaching.get(speaker) == to:
            del self._teaching[speaker]
        text = f"{proper(to)}: {reply.text}"
        if reply.ok and mates and to == listener:    # each robot that did its part at once says so
            text += "".join(f"\n{proper(m)}: Ok." for m in mates)
        return replace(reply, text=text, robot=to)

    def _understood(self, robot: str, text: str, speaker: str) -> bool:
        return self._goal(robot, text, speaker) is not None

    def _mentions(self, robot: str, text: str, speaker: str, name: str) -> bool:
        """Whether ``text``, understood by ``robot``, is a goal with ``name`` among its terms: a name the
        understanding passes over ("thank you shafer" is thank(self)) addresses rather than takes part."""
        goal = self._goal(robot, text, speaker)
        return goal is not None and re.search(rf"[(,]{re.escape(name)}[),]", goal) is not None

    def _goal(self, robot: str, text: str, speaker: str) -> str | None:
        try:
            return self.team.agent(robot).call(V.NL, "parse", {"speaker": speaker, "text": text},
                                               timeout=5.0).body.get("goal")
        except MinidiarcError:
            return None

    def cancel(self) -> None:
        for r in self.robots:
            try:
                self.team.agent(r).call(V.GOALS, "cancel", {})
            except MinidiarcError:
                pass

    # --- looking ----------------------------------------------------------------------------------------

    def _who(self, formula: Compound) -> tuple[str, Compound]:
        named = names_in(formula, self.robots)
        robot = named[0] if named else self.answered
        return robot, as_robot(formula, robot)

    def holds(self, formula: Compound) -> bool:
        robot, f = self._who(formula)
        return self.team.agent(robot).world(f)

    def believes(self, formula: Compound) -> bool:
        robot, f = self._who(formula)
        return self.team.agent(robot).believes(f)

    def script(self, name: str, robot: str | None = None) -> ActionScript | None:
        return self.views[robot or self.answered].script(name)

    def scene_names(self) -> list[str]:
        """A team shares one scene, laid out as its file says: none to choose by name."""
        return []

    def __getattr__(self, name: str):
        """The other views (scripts, versions, history, last change, beliefs, facts, snapshot) are those
        of the robot that answered last."""
        if name.startswith("_") or name in ("views", "answered", "team"):
            raise AttributeError(name)
        return getattr(self.views[self.answered], name)

    def _stop(self) -> None:
        self.team.stop()


class TeamFront(Component):
    """A running team's door for one-off utterances (``minidiarc say``): ``say`` {``text``, ``speaker``,
    ``robot`` (optional)} -> {``text``, ``robot``, ``ok``, ``status``, ``goal``}, with the team's addressing
    (who each speaker last addressed is remembered here)."""

    name = FRONT
    workers = 16

    def __init__(self, dialogue: TeamDialogue, name: str | None = None):
        super().__init__(name)
        self.dialogue = dialogue

    def requests(self):
        return {"say": self.say}

    def say(self, msg: Message):
        robot = msg.field("robot", (str, type(None)), None)
        reply = self.dialogue.say(msg.text("text"), msg.field("speaker", str, "brad") or "brad", robot)
        return {"text": reply.text, "robot": reply.robot, "ok": reply.ok, "status": reply.status,
                "goal": str(reply.goal) if reply.goal is not None else None}
