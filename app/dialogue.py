"""A conversation with a running robot: what the REPL and the transcript player talk to.

:class:`Dialogue` owns an :class:`~minidiarc.app.launcher.Robot` (all components, in one process or
many) and a store directory, and offers the person's side of it: :meth:`say` (text in, English out,
through the language component on the bus) and read-only views (scripts, versions, the last change,
beliefs, the world, a picture). It adds nothing to the architecture: every answer comes from a component.
"""

from __future__ import annotations

import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Mapping

from minidiarc.agent import codec, vocabulary as V
from minidiarc.agent.errors import MinidiarcError
from minidiarc.app.launcher import Robot
from minidiarc.agent.script import ActionScript
from minidiarc.agent.store import ScriptStore, copy_store, shipped_db_path
from minidiarc.agent.terms import Compound, parse_term
from minidiarc.app.reply import Reply


RESET = "Ok. Everything is back where it was at the start."
"""The scene laid out again (:meth:`Dialogue.reset_scene`), in words: the REPL's ``/reset`` and the web
console's button say it."""



@dataclass(frozen=True)
class VersionInfo:
    """One version of a script: how it came to be (``event``: import, create, overwrite, retain), who asked
    and what they said (``meta``: speaker, utterance, predicate, time), and whether it is live now."""
    number: int
    event: str
    meta: dict
    script: ActionScript
    live: bool = False
    current: bool = False
    seq: int = 0

    @property
    def speaker(self) -> str:
        return self.meta.get("speaker", "")

    @property
    def utterance(self) -> str:
        return self.meta.get("utterance", "")

    @property
    def predicate(self) -> str:
        return self.meta.get("predicate", "")

    @property
    def time(self) -> float | None:
        return self.meta.get("time")


class DialogueBase:
    """What a dialogue (one robot's or a team's) owns: what it started (``_stop``) and a scratch directory,
    both ended by :meth:`close`. (The goal manager's :class:`~minidiarc.components.goals.conversation.Conversation`
    is another thing: what the robot keeps of its talk with each speaker.)"""

    _scratch: Path | None = None

    def _stop(self) -> None:  # pragma: no cover - every subclass defines it
        raise NotImplementedError

    def close(self) -> None:
        try:
            self._stop()
        finally:
            if self._scratch is not None:
                shutil.rmtree(self._scratch, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class Dialogue(DialogueBase):
    def __init__(self, agent: Robot, db: Path, scratch: Path | None = None):
        self.agent = agent
        self.db = db
        self._scratch = scratch
        self._last_change: tuple[ActionScript | None, ActionScript] | None = None

    @classmethod
    def open(cls, robot: str = "pr2", db: str | Path | None = None, scene: dict | None = None,
             scripts: Iterable[ActionScript] = (), facts: Iterable[Compound] = (), processes: bool = False,
             fresh: bool = False, roles: Mapping[str, str] | None = None, **agent_options) -> "Dialogue":
        """Start the robot. ``fresh``: a scratch copy of the shipped scripts (transcripts, tests), removed
        on :meth:`close`; ``scripts`` are taught to the store before the robot starts; ``roles``
        (speaker: role, a transcript's ``roles:``) override the robot configuration's."""
        scratch = None
        if fresh or db is None and scripts:
            scratch = Path(tempfile.mkdtemp(prefix="minidiarc-"))
            db = copy_store(db, scratch / "db") if db else copy_store(shipped_db_path(), scratch / "db", robot)
        if db is not None and scripts:
            with ScriptStore.open(db) as store:
                for s in scripts:
                    store.add(s, {"source": "transcript"})
        try:
            agent = Robot.start(robot=robot, db=db, scene=scene, facts=facts, processes=processes, roles=roles,
                                **agent_options)
        except BaseException:
            if scratch is not None:
                shutil.rmtree(scratch, ignore_errors=True)
            raise
        return cls(agent, Path(agent.config["db"]), scratch)

    # --- talking ------------------------------------------------------------------------------------

    def say(self, text: str, speaker: str = "brad") -> Reply:
        try:
            out = self.agent.hear(text, speaker)
        except MinidiarcError as e:
            return Reply(f"Sorry, I cannot answer right now: {e}", None, False, "error")
        goal = parse_term(out["goal"]) if out.get("goal") else None
        just = parse_term(out["justification"]) if out.get("justification") else None
        reply = out.get("reply") or {}
        if out.get("ok") and goal is not None:
            stored = None
            if goal.functor in (V.MODIFY, V.LEARN) and not reply.get("pending"):
                stored = reply
            elif goal.functor == V.ANSWER and reply.get("answered") == "keep" and not reply.get("dropped"):
                stored = reply.get("outcome")
            elif goal.functor in (V.UNDO, V.USE_OLD) and reply.get("before"):
                stored = {"before": reply["before"], "after": reply.get("script")}
            if stored and stored.get("after") and stored.get("changed", True):
                before = codec.from_dict(stored["before"]) if stored.get("before") else None
                self._last_change = (before, codec.from_dict(stored["after"]))
        return Reply(out["text"], goal, bool(out.get("ok")), out.get("status", ""), just,
                     session=reply.get("session") or None)

    def cancel(self) -> None:
        try:
            self.agent.call(V.GOALS, "cancel", {})
        except MinidiarcError:
            pass

    # --- looking ----------------------------------------------------------------------------------------

    def holds(self, formula: Compound) -> bool:
        return self.agent.world(formula)

    def believes(self, formula: Compound) -> bool:
        return self.agent.believes(formula)

    def script(self, name: str) -> ActionScript | None:
        found = self.agent.call(V.ACTIONDB, "lookup", {"name": name}).body
        return codec.from_dict(found["script"]) if found.get("found") else None

    def scripts(self) -> list[ActionScript]:
        return [codec.from_dict(d["script"]) for d in self.agent.call(V.ACTIONDB, "list").body["scripts"]]

    def versions(self, name: str) -> list[VersionInfo]:
        try:
            body = self.agent.call(V.ACTIONDB, "versions", {"name": name, "all": True}).body
        except MinidiarcError:
            return []
        return [VersionInfo(v["number"], v.get("event", ""), v.get("meta") or {}, codec.from_dict(v["script"]),
                            bool(v.get("live")), v["number"] == body.get("current"), v.get("seq", 0))
                for v in body.get("versions", [])]

    def history(self, name: str | None = None) -> list[dict]:
        """The store's journal records (of one name, or all), oldest first: every change and every undo,
        with who asked, what they said, the predicate and when (``meta``)."""
        try:
            body = self.agent.call(V.ACTIONDB, "history", {"name": name} if name else {}).body
        except MinidiarcError:
            return []
        return list(body.get("records", []))

    def last_change(self) -> tuple[ActionScript | None, ActionScript] | None:
        return self._last_change

    def beliefs(self) -> list[Compound]:
        return sorted(self.agent.beliefs(), key=str)

    def facts(self) -> list[Compound]:
        return sorted(self.agent.world_facts(), key=str)

    def snapshot(self, path: Path) -> None:
        self.agent.snapshot(path)

    def picture(self, width: int, height: int) -> tuple[bytes, list[dict]]:
        """The body's camera picture now (PNG) and where each thing it sees shows in it."""
        import base64
        shot = self.agent.call(V.BODY, "snapshot", {"width": width, "height": height}, timeout=60.0).body
        return base64.b64decode(shot["png"]), list(shot.get("labels") or [])

    def reset_scene(self, scene: str | None = None) -> None:
        """Set the scene up again as it was at the start, or as the robot configuration's scene named
        ``scene`` lays it out (the robot's skills and beliefs stay)."""
        from minidiarc.app.launcher import named_scene
        body = {"scene": named_scene(self.agent.config["robot"], scene)} if scene else {}
        self.agent.call(V.BODY, "reset", body, timeout=60.0)

    def scene_names(self) -> list[str]:
        """The scenes :meth:`reset_scene` can lay out by name."""
        from minidiarc.app.launcher import scene_names
        return scene_names(self.agent.config["robot"])

    def _stop(self) -> None:
        self.agent.stop()
