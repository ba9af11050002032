"""The language component on the bus: what a person says in, what the robot says back out.

``hear`` takes ``{speaker, text}``: the utterance is understood into a goal predicate (with one
dialogue context per speaker, so "it" and "why?" follow that person's conversation), submitted to the
goal manager over the bus, and the result — its justification and reply payload — is rendered in
English from the same lexicon. ``parse`` only understands. An utterance that is not understood changes
nothing anywhere and is answered with the reason.

Requests:

=========  ====================================  ==========================================================
``hear``   ``speaker``, ``text``, ``timeout``     ``text`` (the robot's reply), ``goal`` (canonical or null),
                                                 ``status``, ``justification``, ``ok``, ``reply`` (payload);
                                                 ``orders`` (their goals) when it said several in turn
``parse``  ``speaker``, ``text``                  ``goal``; or an error reply (``NotUnderstoodError``)
=========  ====================================  ==========================================================
"""

from __future__ import annotations

import difflib
import logging
import threading
from typing import Any, Iterable

from minidiarc.agent import codec, vocabulary as V
from minidiarc.agent.component import Component
from minidiarc.agent.decision import Decision
from minidiarc.agent.errors import MinidiarcError, NotUnderstoodError
from minidiarc.agent.messages import Message
from minidiarc.agent.modification import Insert, parse_modification
from minidiarc.agent.operators import ModResult, change_from_dict
from minidiarc.agent.script import ActionScript
from minidiarc.agent.terms import NAME_RE, Compound, parse_term, substitute

from .generation import (acknowledge, answer_query, bare_name, changed, confirm, describe, doing, explain,
                         keep_question, kept_as_it_was, knows_how, lapsed_lesson, lesson_said, list_actions,
                         offer, plain_message, proposal, said_plan, social, told, trusted, where,
                         you_are_welcome)
from .voice import robot_voice
from .lexicon import Lexicon, Slot, action_entry, phrasing_entry, shipped_lexicon
from .orders import orders
from .pipeline import Pipeline, Reading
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


def phrasing_kept(goal: Compound, reply: dict) -> bool:
    """Whether a modification kept the changed script's name, parameters and phrasing (a step or a
    condition changed), so the lexicon needs no reading of the skills again."""
    before, after = reply.get("before"), reply.get("after")
    return (goal.functor == V.MODIFY and type(before) is dict and type(after) is dict
            and all(before.get(k) == after.get(k) for k in ("name", "params", "say")))


class Language(Component):
    """Understanding and generation as a component; one dialogue context per speaker."""

    name = NL
    workers = 2

    def __init__(self, name: str | None = None, people: Iterable[str] = ()):
        super().__init__(name)
        names = {p.lower(): "agent" for p in people if NAME_RE.match(p.lower())}
        self._base = shipped_lexicon().extended(constants=names) if names else shipped_lexicon()
        self.lexicon = self._base
        self.understander = Understander(self.lexicon)
        self._contexts: dict[str, DialogueContext] = {}
        self._lock = threading.Lock()
        self._phrasing_stale = True
        self._entries: dict = {}
        self._speech: dict[tuple, Lexicon] = {}
        """Lexicons extended with a dialogue's own words, by (lexicon, words): made once, not per reply."""
        self._pipeline: Pipeline | None = None

    @property
    def pipeline(self) -> Pipeline:
        """The understanding pipeline over the current understander (made anew when that changes)."""
        p = self._pipeline
        if p is None or p.u is not self.understander:
            p = self._pipeline = Pipeline(self.understander)
        return p

    def start(self, bus) -> None:
        super().start(bus)
        from .wordforms import warm
        threading.Thread(target=warm, name="nl-wordforms", daemon=True).start()

    # --- the words of the robot's skills ------------------------------------------------------------

    def refresh_phrasing(self) -> bool:
        """The lexicon with the phrasing the stored scripts carry (their ``say`` frames), and the speaker as
        a person: read from the action database at the first utterance, after every change of skills, and
        when an utterance is not understood (a teammate sharing the store may have been taught a skill).
        True when the phrasing changed."""
        try:
            listed = self.call(V.ACTIONDB, "list", timeout=10.0).body.get("scripts", [])
        except MinidiarcError as e:
            log.info("nl: the skills' phrasing is not available (%s)", e)
            return False
        entries = {}
        for item in listed:
            script = item.get("script") or {}
            params = [next(iter(p.items())) for p in script.get("params") or ()]
            entry = phrasing_entry(script.get("name", ""), params, script.get("say"))
            if entry is not None:
                entries[script["name"]] = entry
        while True:
            with self._lock:
                base = self._base
                if entries == self._entries and not self._phrasing_stale:
                    return False
            lexicon = base.extended(actions=entries) if entries else base
            understander = Understander(lexicon)
            with self._lock:
                if self._base is base:        # else a person was met meanwhile: again, with them
                    self.lexicon, self.understander = lexicon, understander
                    self._phrasing_stale, self._entries = False, entries
                    return True

    def _know_speaker(self, speaker: str) -> None:
        """A speaker is a person the robot can be told about ("pass the knife to ravenna")."""
        if speaker and NAME_RE.match(speaker) and self.lexicon.type_of(speaker) is None:
            with self._lock:                  # the person alone is added: nothing else is read again
                person = {speaker: "agent"}
                self._base = self._base.with_constants(person)
                lexicon = self.lexicon.with_constants(person)
                if lexicon is not self.lexicon:
                    self.lexicon, self.understander = lexicon, self.understander.with_constants(lexicon, person)
            try:                              # and the action database types them as agents too
                self.call(V.ACTIONDB, "meet", {"names": [speaker]}, timeout=2.0)
            except MinidiarcError as e:
                log.info("nl: the action database did not meet %s (%s)", speaker, e)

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
        if self._phrasing_stale:
            self.refresh_phrasing()
        reading = self._read(msg.text("text"), speaker, self.context(speaker))
        out: dict[str, Any] = {"goal": str(reading.goals[0]), "goals": [str(g) for g in reading.goals]}
        if reading.confirm:
            out["confirm"] = True
        return out

    def _read(self, text: str, speaker: str, ctx: DialogueContext) -> Reading:
        try:
            return self.pipeline.read(text, speaker, ctx)
        except NotUnderstoodError:
            if not self.refresh_phrasing():
                raise
            return self.pipeline.read(text, speaker, ctx)

    def hear(self, msg: Message) -> dict:
        speaker = (msg.field("speaker", str, "brad") or "brad").lower()
        text = msg.text("text")
        timeout = msg.field("timeout", (int, float), 600.0)
        self._know_speaker(speaker)
        if self._phrasing_stale:
            self.refresh_phrasing()
        return self._hear(text, speaker, timeout, whole=True)

    def _hear(self, text: str, speaker: str, timeout: float, whole: bool = False) -> dict:
        """One utterance understood, submitted and answered; ``whole``: an utterance not understood as
        one order may be several said in a row ("raise your arms and then crouch")."""
        ctx = self.context(speaker)
        pending, ctx.proposal = ctx.proposal, None
        try:
            reading = self._read(text, speaker, ctx)
        except NotUnderstoodError as e:
            parts = orders(self.understander, text, speaker, ctx) if whole else None
            if parts:
                return self._hear_in_turn(parts, speaker, timeout)
            return {"text": str(e), "goal": None, "status": "not-understood", "justification": None,
                    "ok": False, "reply": {}}
        first = reading.goals[0]
        if pending is not None and len(reading.goals) == 1 and first.functor == V.ANSWER:
            if first.args and first.args[0] == V.YES:          # "yes": what was proposed, as one change
                return self._in_turn([str(g) for g in pending], speaker, timeout, text)
            return {"text": "Ok, I will leave it as it is.", "goal": str(first), "status": "succeeded",
                    "justification": None, "ok": True, "reply": {"declined": [str(g) for g in pending]}}
        if reading.confirm:                                    # a guess: said back and asked, nothing done
            ctx.proposal = reading.goals
            return {"text": proposal(reading.goals, speaker, self.lexicon_for(ctx)), "goal": str(first),
                    "status": "asked", "justification": None, "ok": True,
                    "reply": {"proposal": [str(g) for g in reading.goals]}}
        if len(reading.goals) > 1:
            return self._in_turn([str(g) for g in reading.goals], speaker, timeout, text)
        return self._submit(first, text, speaker, timeout, ctx)

    def _in_turn(self, goals: list[str], speaker: str, timeout: float, text: str) -> dict:
        """Goals already understood, submitted in turn until one is not done."""
        ctx = self.context(speaker)
        replies = []
        for g in goals:
            replies.append(self._submit(parse_term(g), text, speaker, timeout, ctx))
            if not replies[-1]["ok"]:
                break
        last = replies[-1]
        return {**last, "text": " ".join(dict.fromkeys(r["text"] for r in replies)),
                "ok": all(r["ok"] for r in replies), "orders": [r["goal"] for r in replies]}

    def _submit(self, goal: Compound, text: str, speaker: str, timeout: float, ctx: DialogueContext) -> dict:
        """One goal understood: submitted to the goal manager, its outcome said in English."""
        body = {"goal": str(goal), "speaker": speaker, "timeout": timeout, "utterance": text}
        say = self._new_phrasing(goal, ctx)
        if say:
            body["say"] = say
        try:
            result = self.call(V.GOALS, "submit", body, timeout=timeout + 5.0).body
        except MinidiarcError as e:
            just = V.cannot(goal, V.not_responding(V.GOALS))
            ctx.note_failure(just)
            return {"text": explain(just, speaker, self.lexicon), "goal": str(goal), "status": "failed",
                    "justification": str(just), "ok": False, "reply": {"error": str(e)}}
        status = result.get("status")
        justification = parse_term(result["justification"]) if result.get("justification") else None
        reply = dict(result.get("reply") or {})
        ok = status == V.Status.SUCCEEDED.value
        session = reply.get("session") or {}
        lost = lost_sessions(ctx.session, session, goal, reply)
        ctx.session = session
        ctx.differences = tuple(parse_term(g) for g in session["differences"]) if session.get("differences") \
            else None
        if ok and (goal.functor in V.ADMIN_GOALS or goal.functor in (V.ANSWER, V.DONE)) \
                and not phrasing_kept(goal, reply):
            self.refresh_phrasing()
        if ok:
            words = self.render_success(goal, justification, reply, speaker, ctx)
        else:
            words = self.render_failure(goal, justification, reply, speaker, status, ctx)
            if justification is not None:
                ctx.note_failure(justification)
        if lost:                      # the goal manager no longer has them (it was restarted)
            reply = {**reply, "lapsed": [*(reply.get("lapsed") or ()), *lost]}
        if reply.get("lapsed"):
            words = f"{lapsed_lesson(reply['lapsed'], speaker, self.lexicon_for(ctx))} {words}"
        if (reply.get("lesson") or {}).get("recorded") is None and "recorded" in (reply.get("lesson") or {}):
            words += " I did not add that to the lesson."
        return {"text": words, "goal": str(goal), "status": status,
                "justification": str(justification) if justification is not None else None, "ok": ok,
                "reply": reply}

    def _hear_in_turn(self, parts: list[str], speaker: str, timeout: float) -> dict:
        """Each order heard in turn, until one is not done; the replies said together (one "Ok." for
        several), the last one's goal and status."""
        replies = []
        for part in parts:
            replies.append(self._hear(part, speaker, timeout))
            if not replies[-1]["ok"]:
                break
        last = replies[-1]
        return {**last, "text": " ".join(dict.fromkeys(r["text"] for r in replies)),
                "ok": all(r["ok"] for r in replies), "orders": [r["goal"] for r in replies]}

    def _new_phrasing(self, goal: Compound, ctx: DialogueContext) -> list[str]:
        """The frames of a word the utterance itself defined ("offer me the mug is like ..."), by argument
        position (``offer {1} {2}``), for the goal manager to store with the new skill."""
        name = new_action_name(goal)
        action = ctx.learned.actions.get(name) if name else None
        if action is None or name in self._base.actions:
            return []
        return [" ".join(str(i) if not isinstance(i, Slot) else "{%d}" % action.roles.index(i.role)
                         for i in (f.spoken or f.items)) for f in action.frames]

    def render_failure(self, goal: Compound, justification, reply: dict, speaker: str, status,
                       ctx: DialogueContext | None = None) -> str:
        if justification is None:
            return "Sorry, I could not do that."
        lex = self.lexicon_for(ctx)
        said = plain_message(reply.get("message", ""), self.lexicon)
        if goal.functor in (V.UNDO, V.USE_OLD) and said and reply.get("error") in ("StoreError", "NotFoundError"):
            return f"Sorry, {said}."          # "Sorry, there is no change to undo."
        if reply.get("offer"):          # a repair the robot could make: "Shall I pick it up first?"
            return offer(justification, [parse_term(a) for a in reply["offer"]], speaker, lex)
        if reply.get("error") == "NoMatchError" and goal.functor == V.MODIFY:
            reply = {**reply, **self.nearest_step(goal, ctx)}
        return explain(justification, speaker, lex, details=reply) + after_failure(reply, speaker, lex)

    def nearest_step(self, goal: Compound, ctx: DialogueContext | None) -> dict:
        """For a change whose step was not there: whether the anchor or the step itself was missing, and
        the real step nearest to the one looked for (to offer it: "Did you mean after I raise my arms?")."""
        try:
            mod = parse_modification(goal)
        except MinidiarcError:
            return {}
        where = mod.base if mod.is_like else mod.target
        if ctx is not None and ctx.differences is not None and where.functor == ctx.differences[0].functor:
            where = ctx.differences[1]                 # the new script is not stored yet: its base is
        script = self._lookup(where.functor)
        loc = mod.location
        if script is None or len(script.params) != len(where.args) or not hasattr(loc, "anchor"):
            return {}
        steps = [substitute(s, script.binding(where)) for s in script.steps]
        op = mod.op
        looked = getattr(op, "old", None) or getattr(op, "item", None)
        if loc.anchor is not None and (loc.anchor not in steps or isinstance(op, Insert)):
            missing, wanted = "anchor", loc.anchor
        else:
            missing, wanted = "item", looked
        if missing == "item" and wanted in steps and loc.anchor is not None:      # there, on the other side
            return {"missing": "place", "side": "before" if loc.side == "after" else "after"}
        if wanted is None or wanted in steps:
            return {"missing": missing}
        near = nearest(wanted, steps)
        return {"missing": missing, "nearest": [str(near)] if near is not None else []}

    # --- rendering ----------------------------------------------------------------------------------

    def lexicon_for(self, ctx: DialogueContext | None) -> Lexicon:
        """The lexicon to speak with: the skills' words, and those the dialogue used for actions not (or no
        longer) stored ("do you know how to juggle?")."""
        lex = self.lexicon
        if ctx is None:
            return lex
        extra = {n: a for n, a in {**ctx.guesses, **ctx.learned.actions}.items() if n not in lex.actions}
        if not extra:
            return lex
        key = (lex, tuple(sorted(extra.items(), key=lambda item: item[0])))
        with self._lock:
            hit = self._speech.get(key)
        if hit is None:
            hit = lex.extended(actions={n: action_entry(a) for n, a in extra.items()})
            with self._lock:
                if len(self._speech) >= 32:
                    self._speech.clear()
                self._speech[key] = hit
        return hit

    def render_success(self, goal: Compound, justification, reply: dict[str, Any], speaker: str,
                       ctx: DialogueContext | None = None) -> str:
        kind = goal.functor
        lex = self.lexicon_for(ctx)
        if reply.get("differences") == "asked":
            return "What are the differences?"
        if reply.get("difference"):
            return "Ok. Any other differences?"
        if kind in (V.BEGIN_LEARNING, V.STOP_LEARNING) or (reply.get("lesson") or {}).get("begun"):
            return lesson_said(kind, reply, speaker, lex)
        if kind == V.DONE and "open" in reply and reply["open"] is None:
            return "Ok. I was not learning anything, so there is nothing to finish."
        if kind in (V.END_LEARNING, V.DONE, V.LIKE) or (kind == V.ANSWER and "decision" in reply):
            if reply.get("pending"):
                return keep_question(outcome_result(reply), reply.get("problems") or (), speaker, lex)
            return say_outcome(reply, speaker, lex) if "decision" in reply else "Ok."
        if kind == V.KNOWS_HOW:
            return knows_how(parse_term(reply["goal"]), bool(reply.get("knows")), speaker, lex,
                             primitive=bool(reply.get("primitive")), known=bool(reply.get("known")))
        if kind == V.FORGET:
            return f"Ok. {said_restore(reply, lex)}"
        if kind == V.GREET:
            return social(reply.get("social") or "hello", speaker, lex, robot=reply.get("robot"))
        if kind == V.THANK:
            return you_are_welcome(speaker, lex)
        if kind == V.RESET_SCENE:
            return "Ok. Everything is back where it was at the start."
        if kind == V.DESCRIBE:
            script = codec.from_dict(reply["script"])
            target = parse_term(reply["goal"]) if reply.get("goal") else None
            return describe(script, target if type(target) is Compound else None, speaker, lex)
        if kind in (V.MODIFY, V.LEARN):
            if reply.get("pending"):          # the consistency check found problems: ask first
                return keep_question(outcome_result(reply), reply.get("problems") or (), speaker, lex)
            return say_outcome(reply, speaker, lex)
        if kind == V.WHERE:
            return where(parse_term(reply["object"]), [parse_term(f) for f in reply.get("facts") or ()], speaker, lex)
        if kind == V.TOLD:
            return told(parse_term(reply["told"]), bool(reply.get("added") or reply.get("retracted")), speaker, lex,
                        seen=reply.get("seen"))
        if kind == V.PERFORM_LEARNING:
            return ("Ok, I will do each step as you teach it." if reply.get("perform") else
                    "Ok, I will only remember the steps you teach me, without doing them.")
        if kind == V.TRUSTS:
            return trusted(reply, speaker, lex)
        if kind == V.WHAT_DOING:
            return doing(parse_term(reply["doing"]) if reply.get("doing") else None, reply.get("for"), speaker, lex)
        if kind == V.WHAT_CHANGED:
            last = reply.get("change")
            if not last:
                return "I have not changed anything yet."
            return say_outcome(last["outcome"], speaker, lex, confirming=False)
        if kind == V.LIST:
            names = [s["name"] if isinstance(s, dict) else s for s in reply.get("scripts", reply.get("names", []))]
            return list_actions(names, lex)
        if kind == V.QUERY:
            query = goal.args[1]
            facts = reply.get("world") if reply.get("world") is not None else reply.get("believed")
            if isinstance(facts, bool):
                return "Yes." if facts else "No."
            return answer_query(query, [parse_term(f) for f in facts or ()], speaker, lex)
        if kind == V.EXPLAIN:
            failure = reply.get("failure")
            if not failure:
                return "Nothing has gone wrong."
            return explain(parse_term(failure["justification"]), speaker, lex, details=failure.get("reply"))
        if kind in (V.UNDO, V.USE_OLD):
            return "Ok. " + said_restore(reply, lex)
        if kind == V.CANCEL:
            return "Ok, I stopped."
        if kind == V.ANSWER:
            if reply.get("dropped"):
                return kept_as_it_was(reply.get("name")) if reply.get("answered") == "keep" else "Ok, I will not."
            if reply.get("answered") == "keep":
                return say_outcome(reply["outcome"], speaker, lex)
            return "Ok."
        if reply.get("plan"):                 # a state goal planned and carried out: the plan said back
            return said_plan([parse_term(a) for a in reply["plan"]], speaker)
        return acknowledge(goal)


def after_failure(reply: dict, speaker: str, lexicon: Lexicon | None = None) -> str:
    """What the body did to be safe after a failed task, and what it still holds: " I put the knife down on
    the table." / " I am still holding the knife." (the sequencer's ``put_down`` and ``holding``)."""
    v = robot_voice(speaker, lexicon)
    out = ""
    put = reply.get("put_down")
    if isinstance(put, dict) and isinstance(put.get("object"), str):
        thing = v.np(parse_term(put["object"]), salient=False)
        where = f" on {v.np(parse_term(put['on']), salient=False)}" if isinstance(put.get("on"), str) else ""
        out += f" I put {thing} down{where}."
    held = [h for h in reply.get("holding") or () if isinstance(h, str)]
    if held:
        out += f" I am still holding {' and '.join(v.np(parse_term(h), salient=False) for h in held)}."
    return out


def say_outcome(outcome: dict, speaker: str, lexicon: Lexicon | None = None, confirming: bool = True) -> str:
    """A stored change in one sentence ("Ok. When I ..."), with the scripts it reaches; an undo or a return
    to an old version as what it restored. ``confirming``: the reply to the change itself (else the
    answer to "what did you change?", without "Ok.")."""
    if outcome.get("kind") in ("undo", "use_version", "forget"):
        text = said_restore(outcome, lexicon)
        return "Ok. " + text if confirming else text
    result = outcome_result(outcome)
    decision = Decision(outcome["decision"]) if outcome.get("decision") else None
    users, kept = outcome.get("affected") or (), outcome.get("kept") or ()
    if result.modification is None:   # taught: "Ok. Now I know how to ..."; recalled: "I learned how to ..."
        text = changed_taught(result, speaker, lexicon, decision if confirming else None)
        return "Ok. " + text if confirming else text.replace("Now I know", "The last thing I learned was", 1)
    if confirming:
        return confirm(result, decision, speaker, lexicon, users=users, kept=kept)
    return changed(result, decision, speaker, lexicon, users=users, kept=kept)


def said_restore(reply: dict, lexicon: Lexicon | None = None) -> str:
    """An undo, a return to an old version or a forgetting: "I undid the last change to pass; it is as it
    was before."."""
    name = bare_name(reply.get("name"), lexicon) if reply.get("name") else "it"
    if reply.get("kind") == "forget":
        return f"I no longer know how to {name}."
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


def changed_taught(result: ModResult, speaker: str, lexicon: Lexicon | None = None,
                   decision: Decision | None = None) -> str:
    """A skill taught; one taught anew over a skill the robot had says what became of the old way."""
    v = robot_voice(speaker, lexicon)
    head = result.script.head
    head = substitute(head, result.binding) if result.binding else head
    if result.original is not None and decision is Decision.OVERWRITE:
        return f"Now I {v.vp(head)} the way you showed me, instead of the way I did it before."
    if result.original is not None and decision is Decision.RETAIN:
        return f"Now I know a new way to {v.vp(head)}; I kept the old one too."
    return f"Now I know how to {v.vp(head)}."


def nearest(wanted: Compound, steps: list[Compound]) -> Compound | None:
    """The step most like ``wanted``: the same action with the most arguments in common, else the closest
    in words; None when none is close."""
    same = [s for s in steps if type(s) is Compound and s.functor == wanted.functor and len(s.args) == len(wanted.args)]
    if same:
        return max(same, key=lambda s: sum(a == b for a, b in zip(s.args, wanted.args)))
    scored = [(difflib.SequenceMatcher(None, str(s), str(wanted)).ratio(), i) for i, s in enumerate(steps)]
    best = max(scored, default=None)
    return steps[best[1]] if best is not None and best[0] >= 0.6 else None


def lost_sessions(before: dict, now: dict, goal: Compound, reply: dict) -> list[dict]:
    """Lessons and differences the goal manager had for the speaker at their last turn and has no more,
    though nothing closed or dropped them (a goal manager that crashed and came back): to be said."""
    if goal.functor in (V.END_LEARNING, V.STOP_LEARNING, V.DONE, V.ANSWER) or not before:
        return []
    told = {lapse.get("goal") for lapse in reply.get("lapsed") or ()}
    lost = [{"kind": "lesson", "goal": g, "why": "lost"} for g in before.get("learning", ())
            if g not in now.get("learning", ()) and g not in told]
    if before.get("differences") and before["differences"] != now.get("differences") \
            and before["differences"][0] not in told:
        lost.append({"kind": "differences", "goal": before["differences"][0], "why": "lost"})
    return lost


def new_action_name(goal: Compound) -> str | None:
    """The action a goal creates, when it creates one: the new name of "X is like Y", the action taught."""
    if goal.functor == V.MODIFY and len(goal.args) == 4 and type(goal.args[0]) is Compound:
        return goal.args[0].functor
    if goal.functor in (V.LEARN, V.BEGIN_LEARNING, V.LIKE) and len(goal.args) >= 2 \
            and type(goal.args[1]) is Compound:
        return goal.args[1].functor
    return None
