"""The web console's side of the bus: one more client of a running agent.

:class:`Console` holds a :class:`~minidiarc.agent.bus.Bus` session of the agent (the launcher's own when
``minidiarc web`` starts the agent, or one joined with a zenoh config of the user's) and talks to the
components as the REPL's dialogue does: ``nl`` hears what a person says, ``goals`` runs and cancels goals
and knows beliefs and roles, ``actiondb`` holds the scripts and their history, ``body`` takes pictures.
Everything is a request over zenoh, so it works alike in one process, with ``--processes`` and across
machines.

It also keeps what a page needs between requests: the goals it has seen (from ``goals/events/status``),
and the latest picture of the scene, taken again after every step the sequencer reports and while a goal
runs. Whatever it learns it hands to its listeners as small JSON events (``goal``, ``step``,
``changed``, ``picture``), which the server streams to browsers.
"""

from __future__ import annotations

import base64
import logging
import threading
import time
from collections import OrderedDict
from typing import Any, Callable, Mapping

from minidiarc.agent import codec, vocabulary as V
from minidiarc.app.describe import diff, script_rows
from minidiarc.app.dialogue import RESET
from minidiarc.agent.bus import Bus
from minidiarc.agent.component import event_key, rpc_key
from minidiarc.agent.errors import MinidiarcError, NotFoundError, RemoteError
from minidiarc.agent.terms import Compound, parse_term

log = logging.getLogger(__name__)

KEEP_GOALS = 200
"""Goals remembered for the goals panel, newest last."""

PICTURE_SIZE = (480, 360)
MOVING_FRAME = 0.25
"""Seconds between two pictures while a goal runs (the body answers between primitives)."""

STOPPED = "Ok, I stopped before I finished."
"""A cancelled goal, in words (the language component words failures; a stop on request is none)."""

Listener = Callable[[dict], None]


def english(goal: dict) -> str:
    """A goal's outcome for people: the language component's reply when the console heard it said, else
    the justification rendered by the same generation the language component uses."""
    from minidiarc.components.nl.generation import explain
    status = goal.get("status")
    if goal.get("reply_text"):
        return goal["reply_text"]
    if status == V.Status.SUCCEEDED.value:
        return "Done."
    if status == V.Status.CANCELLED.value:
        return STOPPED
    if status == V.Status.FAILED.value and goal.get("justification"):
        try:
            return explain(parse_term(goal["justification"]), goal.get("speaker") or "someone")
        except MinidiarcError:
            return "It could not be done."
    return {"accepted": "Waiting for its turn.", "running": "Doing it now."}.get(status or "", "")


def restored(reply: dict) -> str:
    """An undo or a return to an old version, in the words the language component uses for it."""
    from minidiarc.components.nl.component import said_restore
    return "Ok. " + said_restore(reply)


class Console:
    """A client of the agent named ``bus.agent``; :meth:`close` it (it does not close the bus it was
    given unless ``owns_bus``)."""

    def __init__(self, bus: Bus, owns_bus: bool = False, picture_size: tuple[int, int] = PICTURE_SIZE,
                 timeout: float = 600.0):
        self.bus = bus
        self.owns_bus = owns_bus
        self.timeout = timeout
        self.picture_size = picture_size
        self._listeners: list[Listener] = []
        self._lock = threading.Lock()
        self._goals: OrderedDict[str, dict] = OrderedDict()
        self._said: dict[str, str] = {}                  # speaker -> what they said, awaiting its goal's id
        self._replies: dict[tuple[str, str], tuple[str, str]] = {}   # (speaker, goal) -> (said, reply) before its event
        self._picture: dict | None = None
        self._picture_seq = 0
        self._wake = threading.Event()
        self._closed = threading.Event()
        self._subscriptions = [
            bus.subscribe(event_key(V.GOALS, "status"), self._on_status),
            bus.subscribe(event_key(V.SEQUENCER, "step"), self._on_step),
            bus.subscribe(event_key(V.ACTIONDB, "changed"), self._on_changed),
        ]
        self._painter = threading.Thread(target=self._paint, name="web-pictures", daemon=True)
        self._painter.start()
        self._wake.set()

    # --- requests -------------------------------------------------------------------------------

    def call(self, component: str, kind: str, body: Mapping[str, Any] | None = None,
             timeout: float = 10.0) -> dict:
        return dict(self.bus.request(rpc_key(component), kind, body, timeout=timeout,
                                     require_alive=component).body)

    def say(self, speaker: str, text: str) -> dict:
        """What ``speaker`` says, heard by the language component; the reply in English, the goal's
        status, and whether it went well."""
        with self._lock:
            self._said[speaker] = text
        try:
            out = self.call(V.NL, "hear", {"speaker": speaker, "text": text, "timeout": self.timeout},
                            timeout=self.timeout + 10.0)
        except BaseException:
            with self._lock:
                self._said.pop(speaker, None)
            raise
        if out.get("status") == V.Status.CANCELLED.value:
            out["text"] = STOPPED
        self._attach_reply(speaker, out.get("goal"), text, out.get("text", ""))
        return {"text": out.get("text", ""), "ok": bool(out.get("ok")), "status": out.get("status", ""),
                "goal": out.get("goal"), "changed": _changed_name(out), "forbidden": _not_permitted(out, speaker)}

    def stop(self) -> list[str]:
        """Cancel the running goal and the queue."""
        return list(self.call(V.GOALS, "cancel", {}).get("cancelled") or [])

    def reset(self) -> dict:
        """Lay the scene out again as it was at the start, as a transcript's ``reset: true`` does (the
        running goal and the queue are cancelled first; skills and beliefs stay)."""
        cancelled = self.stop()
        facts = self.call(V.BODY, "reset", {}, timeout=60.0).get("facts") or []
        self._wake.set()
        return {"text": RESET, "cancelled": cancelled, "facts": len(facts)}

    def role(self, speaker: str) -> dict:
        return self.call(V.GOALS, "role", {"speaker": speaker})

    def restore(self, speaker: str, name: str, how: str) -> dict:
        """Undo the last change to ``name`` (``how="undo"``) or go back to its old version
        (``"use-old"``), as ``speaker``; the goal manager checks the role again."""
        functor, words = {"undo": (V.UNDO, f"undo the last change to {name}"),
                          "use-old": (V.USE_OLD, f"use the old version of {name}")}[how]
        goal = Compound(functor, (V.SELF, parse_term(name)))
        result = self.call(V.GOALS, "submit", {"goal": str(goal), "speaker": speaker, "wait": True,
                                               "timeout": 60.0, "utterance": f"{words} (web console)"},
                           timeout=70.0)
        ok = result.get("status") == V.Status.SUCCEEDED.value
        reply = dict(result.get("reply") or {})
        if ok:
            text = restored(reply)
        elif reply.get("error") in ("StoreError", "NotFoundError") and reply.get("message"):
            text = f"Sorry, {reply['message'].rstrip('.')}."
        else:
            text = english({**result, "speaker": speaker})
        self._attach_reply(speaker, str(goal), f"{words} (web console)", text, result.get("id"))
        return {"text": text, "ok": ok, "status": result.get("status", ""), "goal": str(goal)}

    def scripts(self) -> list[dict]:
        rows = self.call(V.ACTIONDB, "list").get("scripts") or []
        return [{"name": r["name"], "head": r.get("head", ""), "primitive": bool(r.get("primitive")),
                 "performable": bool(r.get("performable")), "steps": r.get("steps", 0),
                 "versions": r.get("versions", 1)} for r in rows]

    def versions(self, name: str) -> dict:
        try:
            return self.call(V.ACTIONDB, "versions", {"name": name, "all": True})
        except RemoteError as e:
            if e.kind == "NotFoundError":
                raise NotFoundError(f"there is no script called {name}") from None
            raise

    def script(self, name: str, version: int | None = None) -> dict:
        """One version (default: the current one) laid out as the paper's table, with which steps call
        scripts (to expand) and which primitives."""
        body = self.versions(name)
        versions = body.get("versions") or []
        if not versions:
            raise NotFoundError(f"there is no script called {name}")
        number = version if version is not None else body.get("current")
        chosen = next((v for v in versions if v["number"] == number), None)
        if chosen is None:
            known = ", ".join(str(v["number"]) for v in versions)
            raise NotFoundError(f"{name} has no version {number}; its versions are {known}")
        script = codec.from_dict(chosen["script"])
        known = {s["name"]: s for s in self.scripts()}
        steps = []
        for step in script.steps:
            callee = known.get(step.functor) if type(step) is Compound else None
            steps.append({"text": str(step), "calls": step.functor if callee and not callee["primitive"] else None})
        return {"name": name, "version": chosen["number"], "current": body.get("current"),
                "event": chosen.get("event", ""), "live": bool(chosen.get("live")),
                "primitive": script.primitive, "rows": [{"label": label, "lines": lines}
                                                        for label, lines in script_rows(script)],
                "steps": steps, "versions": [v["number"] for v in versions]}

    def history(self, name: str) -> dict:
        """Every version of ``name`` (oldest first, with how it came to be) and the journal of what
        happened to it, oldest first: each change, undo and return to an old version, who asked, what they
        said, the version that was current after it, and the before/after diff of the current version."""
        body = self.versions(name)
        versions = body.get("versions") or []
        by_number = {v["number"]: v for v in versions}
        by_seq = {v["seq"]: v for v in versions}
        out = [{"number": v["number"], "event": v.get("event", ""), "live": bool(v.get("live")),
                "current": v["number"] == body.get("current"), "speaker": (v.get("meta") or {}).get("speaker", ""),
                "utterance": (v.get("meta") or {}).get("utterance", "")} for v in versions]
        records, current = [], None
        for r in self.call(V.ACTIONDB, "history", {"name": name}).get("records") or []:
            meta = dict(r.get("meta") or {})
            version = by_seq.get(r.get("seq"))
            if r.get("live") is not None:          # a restore: the last live version is current after it
                version = by_number.get(r["live"][-1][0]) if r["live"] else None
            after = codec.from_dict(version["script"]) if version is not None else None
            records.append({"event": r.get("event", ""), "what": _what_happened(r, version),
                            "version": version["number"] if version is not None else None,
                            "speaker": meta.get("speaker", ""), "utterance": meta.get("utterance", ""),
                            "time": meta.get("time"),
                            "diff": diff(current, after) if current is not None and after is not None else []})
            current = after
        return {"name": name, "current": body.get("current"), "versions": out, "records": records}

    def beliefs(self) -> list[str]:
        return sorted(self.call(V.GOALS, "beliefs").get("facts") or [])

    def goals(self) -> list[dict]:
        with self._lock:
            return [dict(g, english=english(g)) for g in self._goals.values()]

    def picture(self, wait: float = 5.0) -> dict | None:
        """The latest picture: ``png`` (bytes), ``labels``, ``width``, ``height``, ``seq``."""
        deadline = time.monotonic() + wait
        while self._picture is None and time.monotonic() < deadline and not self._closed.is_set():
            self._wake.set()
            time.sleep(0.05)
        return self._picture

    # --- listeners ------------------------------------------------------------------------------

    def listen(self, listener: Listener) -> Callable[[], None]:
        """Call ``listener(event)`` for every event from now on (on a bus thread: hand it over quickly);
        returns the function that stops it."""
        with self._lock:
            self._listeners.append(listener)

        def forget() -> None:
            with self._lock:
                if listener in self._listeners:
                    self._listeners.remove(listener)
        return forget

    def _emit(self, event: dict) -> None:
        with self._lock:
            listeners = list(self._listeners)
        for listener in listeners:
            try:
                listener(event)
            except Exception:
                log.exception("web console: a listener failed")

    # --- events ---------------------------------------------------------------------------------

    def _on_status(self, key: str, message) -> None:
        body = dict(message.body)
        gid = body.get("id")
        if not gid:
            return
        with self._lock:
            record = self._goals.get(gid)
            if record is None:
                record = self._goals[gid] = {"id": gid, "utterance": "", "reply_text": ""}
                speaker = body.get("speaker") or ""
                said, reply = self._replies.pop((speaker, body.get("goal") or ""), (None, ""))
                if said is None:
                    said = self._said.pop(speaker, None)
                record.update(utterance=said or "", reply_text=reply)
            record.update({k: body.get(k) for k in ("goal", "speaker", "status", "justification")})
            while len(self._goals) > KEEP_GOALS:
                self._goals.popitem(last=False)
            event = dict(record, english=english(record))
        self._emit({"type": "goal", "goal": event})
        self._wake.set()

    def _attach_reply(self, speaker: str, goal: str | None, said: str, reply: str, gid: str | None = None) -> None:
        """Remember what was said and answered with the goal it became; its status event may come before
        or after this (events and replies travel apart)."""
        with self._lock:
            if goal is None:          # not understood: no goal will come of it
                self._said.pop(speaker, None)
                return
            target = self._goals.get(gid) if gid else None
            if target is None:
                target = next((g for g in reversed(self._goals.values())
                               if g.get("speaker") == speaker and g.get("goal") == goal and not g["reply_text"]), None)
            if target is None:
                self._replies[(speaker, goal)] = (said, reply)
                while len(self._replies) > KEEP_GOALS:
                    self._replies.pop(next(iter(self._replies)))
                return
            target["reply_text"] = reply
            target["utterance"] = target["utterance"] or said
            event = dict(target, english=english(target))
        self._emit({"type": "goal", "goal": event})

    def _on_step(self, key: str, message) -> None:
        body = dict(message.body)
        self._emit({"type": "step", "id": body.get("id"), "step": body.get("step"), "status": body.get("status")})
        if body.get("status") != "started":
            self._wake.set()

    def _on_changed(self, key: str, message) -> None:
        body = dict(message.body)
        meta = dict(body.get("meta") or {})
        self._emit({"type": "changed", "name": body.get("name"), "version": body.get("version"),
                    "decision": body.get("decision"), "speaker": meta.get("speaker", "")})

    # --- pictures -------------------------------------------------------------------------------

    def _moving(self) -> bool:
        with self._lock:
            return any(g.get("status") == V.Status.RUNNING.value for g in self._goals.values())

    def _paint(self) -> None:
        width, height = self.picture_size
        while not self._closed.is_set():
            woken = self._wake.wait(MOVING_FRAME if self._moving() else 2.0)
            if self._closed.is_set():
                return
            if not woken and not self._moving() and self._picture is not None:
                continue
            self._wake.clear()
            try:
                shot = self.call(V.BODY, "snapshot", {"width": width, "height": height}, timeout=30.0)
            except MinidiarcError as e:
                log.debug("web console: no picture: %s", e)
                self._closed.wait(0.5)
                continue
            png = base64.b64decode(shot.get("png") or "")
            if self._picture is not None and png == self._picture["png"]:
                continue
            self._picture_seq += 1
            self._picture = {"png": png, "labels": list(shot.get("labels") or []), "width": width,
                             "height": height, "seq": self._picture_seq}
            self._emit({"type": "picture", "seq": self._picture_seq, "labels": self._picture["labels"],
                        "width": width, "height": height})

    # --- closing --------------------------------------------------------------------------------

    def close(self) -> None:
        self._closed.set()
        self._wake.set()
        for sub in self._subscriptions:
            try:
                sub.close()
            except MinidiarcError as e:
                log.debug("web console: closing a subscription: %s", e)
        self._painter.join(5.0)
        if self.owns_bus:
            self.bus.close()


def _what_happened(record: dict, version: dict | None) -> str:
    event = record.get("event", "")
    number = f"version {version['number']}" if version is not None else "no version"
    if event == "import":
        return f"loaded from {(record.get('meta') or {}).get('file') or 'a file'} ({number})"
    if event == "restore":
        if (record.get("meta") or {}).get("undo") is not None:
            return f"undid a change; {number} is current again" if version else "undid the teaching; forgotten"
        return f"went back to {number}"
    if event == "create":
        return f"made as a new script ({number})"
    if event in ("overwrite", "retain"):
        kept = {"overwrite": "replacing the old one", "retain": "keeping the old one too"}[event]
        return f"changed into {number}, {kept}"
    return f"{event} ({number})"


def _not_permitted(out: dict, speaker: str) -> bool:
    """Whether the goal manager refused the goal because of the speaker's role."""
    just = out.get("justification")
    return bool(just) and V.reason_of(parse_term(just)) == V.not_permitted(speaker)


def _changed_name(out: dict) -> str | None:
    """The script a reply says was changed, so the page can show its diff."""
    goal = out.get("goal") or ""
    reply = out.get("reply") or {}
    if not out.get("ok") or not goal.startswith((V.MODIFY, V.LEARN, V.UNDO, V.USE_OLD, V.ANSWER)):
        return None
    for source in (reply, reply.get("outcome") or {}):
        after = source.get("after") or source.get("script")
        if isinstance(after, dict) and after.get("name"):
            return after["name"]
        if source.get("name"):
            return source["name"]
    return None
