"""The language component on the bus: what a person says in, what the robot says back out.

``hear`` takes ``{speaker, text}``: the utterance is understood into a goal predicate (with one
dialogue context per speaker, so "it" and "why?" follow that person's conversation), submitted to the
goal manager over the bus, and the result — its justification and reply payload — is rendered in
English from the same lexicon. ``parse`` only understands. An utterance that is not understood changes
nothing anywhere and is answered with the reason.

Requests:

=========  ====================================  ==========================================================
``hear``   ``speaker``, ``text``, ``timeout``     ``text`` (the robot's reply), ``goal`` (canonical or null),
                                                 ``status``, ``justification``, ``ok``, ``reply`` (payload)
``parse``  ``speaker``, ``text``                  ``goal``; or an error reply (``NotUnderstoodError``)
=========  ====================================  ==========================================================
"""

from __future__ import annotations

import logging
import threading
from typing import Any

from minidiarc.agent import codec, vocabulary as V
from minidiarc.agent.component import Component
from minidiarc.agent.decision import Decision
from minidiarc.agent.errors import MinidiarcError, NotUnderstoodError
from minidiarc.agent.messages import Message
from minidiarc.agent.modification import parse_modification
from minidiarc.agent.operators import ModResult, change_from_dict
from minidiarc.agent.script import ActionScript
from minidiarc.agent.terms import Compound, Var, parse_term

from .generation import (acknowledge, answer_query, changed, confirm, describe, explain, keep_question,
                         kept_as_it_was, list_actions, offer, said_plan)
from .understanding import DialogueContext, Understander

log = logging.getLogger(__name__)

NL = "nl"


def outcome_result(outcome: dict) -> ModResult:
    """The modifier's outcome payload as the kernel's result value, for generation."""
    predicate = outcome.get("predicate")
    mod = parse_modification(predicate) if predicate and predicate.startswith(V.MODIFY) else None
    before = codec.from_dict(outcome["before"]) if outcome.get("before") else None
    after = codec.from_dict(outcome["after"])
    binding = {parse_term(k): parse_term(v) for k, v in (outcome.get("binding") or {}).items()}
    return ModResult(mod, before, after, tuple(change_from_dict(c) for c in outcome.get("changes") or ()),
                     tuple(outcome.get("path") or (after.name,)), binding)


class Language(Component):
    """Understanding and generation as a component; one dialogue context per speaker."""

    name = NL
    workers = 2

    def __init__(self, name: str | None = None):
        super().__init__(name)
        self.understander = Understander()
        self._contexts: dict[str, DialogueContext] = {}
        self._lock = threading.Lock()

    def requests(self):
        return {"hear": self.hear, "parse": self.parse}

    # --- contexts -----------------------------------------------------------------------------------

    def context(self, speaker: str) -> DialogueContext:
        with self._lock:
            ctx = self._contexts.get(speaker)
            if ctx is None:
                ctx = self._contexts[speaker] = DialogueContext(scripts=self._lookup)
            return ctx

    def _lookup(self, name: str) -> ActionScript | None:
        try:
            found = self.call(V.ACTIONDB, "lookup", {"name": name}, timeout=2.0).body
        except MinidiarcError:
            return None
        return codec.from_dict(found["script"]) if found.get("found") else None

    # --- requests -----------------------------------------------------------------------------------

    def parse(self, msg: Message) -> dict:
        speaker = msg.field("speaker", str, "brad") or "brad"
        goal = self.understander.understand(msg.text("text"), speaker, self.context(speaker))
        return {"goal": str(goal)}

    def hear(self, msg: Message) -> dict:
        speaker = (msg.field("speaker", str, "brad") or "brad").lower()
        text = msg.text("text")
        timeout = msg.field("timeout", (int, float), 600.0)
        ctx = self.context(speaker)
        try:
            goal = self.understander.understand(text, speaker, ctx)
        except NotUnderstoodError as e:
            return {"text": str(e), "goal": None, "status": "not-understood", "justification": None,
                    "ok": False, "reply": {}}
        try:
            result = self.call(V.GOALS, "submit", {"goal": str(goal), "speaker": speaker, "timeout": timeout,
                                                   "utterance": text}, timeout=timeout + 5.0).body
        except MinidiarcError as e:
            just = V.cannot(goal, V.not_responding(V.GOALS))
            ctx.note_failure(just)
            return {"text": explain(just, speaker), "goal": str(goal), "status": "failed",
                    "justification": str(just), "ok": False, "reply": {"error": str(e)}}
        status = result.get("status")
        justification = parse_term(result["justification"]) if result.get("justification") else None
        reply = dict(result.get("reply") or {})
        ok = status == V.Status.SUCCEEDED.value
        if ok:
            words = self.render_success(goal, justification, reply, speaker)
        else:
            if justification is not None:
                ctx.note_failure(justification)
            if justification is None:
                words = f"I could not do that ({status})."
            elif goal.functor in (V.UNDO, V.USE_OLD) and reply.get("message") and reply.get("error") in (
                    "StoreError", "NotFoundError"):   # "Sorry, there is no change to undo."
                words = f"Sorry, {reply['message'].rstrip('.')}."
            elif reply.get("offer"):          # a repair the robot could make: "Shall I pick it up first?"
                words = offer(justification, [parse_term(a) for a in reply["offer"]], speaker)
            else:
                words = explain(justification, speaker)
        return {"text": words, "goal": str(goal), "status": status,
                "justification": str(justification) if justification is not None else None, "ok": ok,
                "reply": reply}

    # --- rendering ----------------------------------------------------------------------------------

    def render_success(self, goal: Compound, justification, reply: dict[str, Any], speaker: str) -> str:
        kind = goal.functor
        if kind == V.DESCRIBE:
            script = codec.from_dict(reply["script"])
            target = parse_term(reply["goal"]) if reply.get("goal") else None
            if target is not None and type(target) is Compound and target.functor == script.name \
                    and any(type(a) is Var for a in target.args):
                target = None
            return describe(script, target if type(target) is Compound else None, speaker)
        if kind in (V.MODIFY, V.LEARN):
            if reply.get("pending"):          # the consistency check found problems: ask first
                return keep_question(outcome_result(reply), reply.get("problems") or (), speaker)
            return say_outcome(reply, speaker)
        if kind == V.WHAT_CHANGED:
            last = reply.get("change")
            if not last:
                return "I have not changed anything yet."
            return say_outcome(last["outcome"], speaker, confirming=False)
        if kind == V.LIST:
            names = [s["name"] if isinstance(s, dict) else s for s in reply.get("scripts", reply.get("names", []))]
            return list_actions(names)
        if kind == V.QUERY:
            query = goal.args[1]
            facts = reply.get("world") if reply.get("world") is not None else reply.get("believed")
            if isinstance(facts, bool):
                return "Yes." if facts else "No."
            return answer_query(query, [parse_term(f) for f in facts or ()], speaker)
        if kind == V.EXPLAIN:
            failure = reply.get("failure")
            if not failure:
                return "Nothing has gone wrong."
            return explain(parse_term(failure["justification"]), speaker)
        if kind in (V.UNDO, V.USE_OLD):
            return "Ok. " + said_restore(reply)
        if kind == V.CANCEL:
            return "Ok, I stopped."
        if kind == V.ANSWER:
            if reply.get("dropped"):
                return kept_as_it_was(reply.get("name")) if reply.get("answered") == "keep" else "Ok, I will not."
            if reply.get("answered") == "keep":
                return say_outcome(reply["outcome"], speaker)
            return "Ok."
        if reply.get("plan"):                 # a state goal planned and carried out: the plan said back
            return said_plan([parse_term(a) for a in reply["plan"]], speaker)
        return acknowledge(goal)


def say_outcome(outcome: dict, speaker: str, confirming: bool = True) -> str:
    """A stored change in one sentence ("Ok. When I ..."), with the scripts it reaches; an undo or a return
    to an old version as what it restored. ``confirming``: the reply to the change itself (else the
    answer to "what did you change?", without "Ok.")."""
    if outcome.get("kind") in ("undo", "use_version"):
        text = said_restore(outcome)
        return "Ok. " + text if confirming else text
    result = outcome_result(outcome)
    decision = Decision(outcome["decision"]) if outcome.get("decision") else None
    users, kept = outcome.get("affected") or (), outcome.get("kept") or ()
    if result.modification is None:   # taught: "Ok. Now I know how to ..."
        text = changed_taught(result, speaker)
        return "Ok. " + text if confirming else text
    if confirming:
        return confirm(result, decision, speaker, users=users, kept=kept)
    return changed(result, decision, speaker, users=users, kept=kept)


def said_restore(reply: dict) -> str:
    """An undo or a return to an old version: "I undid the last change to pass; it is as it was before."."""
    name = reply.get("name") or "it"
    if reply.get("kind") == "undo":
        if reply.get("forgotten"):
            return f"I undid teaching me {name}; I no longer know it."
        said = ((reply.get("undone") or {}).get("meta") or {}).get("utterance")
        text = f"I undid the last change to {name}"
        if said:
            text += f' ("{said.strip()}")'
        return text + "; it is as it was before."
    if reply.get("unchanged"):
        return f"I was already using that version of {name}."
    return f"I went back to the earlier version of {name}."


def changed_taught(result: ModResult, speaker: str) -> str:
    from .generation import robot_voice
    v = robot_voice(speaker)
    head = result.script.head
    from minidiarc.agent.terms import substitute
    head = substitute(head, result.binding) if result.binding else head
    return f"Now I know how to {v.vp(head)}."
