"""Generation: scripts, modifications, results and justifications in English, from the same lexicon.

Two voices: the robot's (``I`` is the robot, ``you`` the person it talks to) for descriptions,
confirmations and explanations, and the person's (``I`` is the speaker, ``you`` the robot) for
instructions, used to say a modification as the person would say it (:func:`say_modification`); what the
person's voice says, :class:`~.understanding.Understander` understands back. A step is said by its
action's first frame (or, when an object is a pronoun, the first frame where the pronoun reads well: "pick
it up"); an object said again is "it" when it is the object mentioned last. Nothing here raises on an
unknown predicate or reason: it is said as well as it can be.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable

from minidiarc.agent.decision import Decision
from minidiarc.agent.modification import (Insert, Modification, Remove,
                                          StepLocation, parse_modification)
from minidiarc.agent.operators import Change, ModResult
from minidiarc.agent.script import ActionScript
from minidiarc.agent.terms import Compound, Const, Term, Var, is_negation, substitute

from .lexicon import Action, Lexicon, Slot, Template, name_words, shipped_lexicon
from .tokens import NOT_SALIENT_AFTER

SELF = Const("self")


@dataclass
class Voice:
    """Who is "I" and who is "you", and what was said already (for pronouns)."""
    me: Term
    you: Term
    lexicon: Lexicon
    last_object: Term | None = None
    robot: bool = True

    # --- noun phrases -----------------------------------------------------------------------------

    def np(self, t: Term, case: str = "object", actor: Term | None = None, salient: bool = True) -> str:
        """A term as a noun phrase; case is "subject", "object" or "reflexive" (an argument of a generic)."""
        if t == self.me:
            return {"subject": "I", "object": "me", "reflexive": "me" if not self.robot else "myself"}[case]
        if t == self.you:
            if case == "reflexive" and self.you == SELF:
                return "yourself"
            return "you"
        if type(t) is Compound:
            if t.functor in self.lexicon.functions and len(t.args) == 1:
                word = self.lexicon.functions[t.functor][0]
                return f"{word} {self.np(t.args[0], 'object')}"
            return str(t)
        if type(t) is Var:
            return "the " + " ".join(name_words(t.name))
        typ = self.lexicon.type_of(t.name)
        words = self.lexicon.constant_words(t.name)
        if typ == "agent":
            return words[:1].upper() + words[1:]
        if typ == "object":
            if self.last_object == t:
                return "it"
            if salient:
                self.last_object = t
            return "the " + words
        if typ == "bodypart":
            owner = actor if actor is not None else SELF
            if owner == self.me:
                return "my " + words
            if owner == self.you:
                return "your " + words
            return "the " + words
        if t.name in self.lexicon.actions:
            return self.lexicon.actions[t.name].bare
        return words

    # --- verb phrases -----------------------------------------------------------------------------

    def action(self, name: str) -> Action | None:
        return self.lexicon.actions.get(name)

    def vp(self, step: Compound, form: str = "base") -> str:
        """The verb phrase of a step without its actor: "move it toward you"; form base / s / ing."""
        action = self.action(step.functor)
        if action is None or len(action.roles) != len(step.args):
            return self.generic(step, form)
        actor = step.args[0] if action.implied_actor else None
        filler = {r: a for r, a in zip(action.roles, step.args)}
        frame = self._frame(action, filler)
        words = []
        for k, item in enumerate(frame.spoken or frame.items):
            if isinstance(item, Slot):
                salient = not (words and words[-1] in NOT_SALIENT_AFTER)
                words.append(self.np(filler[item.role], "object", actor, salient))
            elif k == 0:
                words.append(self.inflect(item, form))
            else:
                words.append(item)
        return " ".join(words)

    def _frame(self, action: Action, filler: dict):
        """The first frame, unless an object said as "it" reads badly there ("pick up it")."""
        def pronoun(role):
            t = filler.get(role)
            return t is not None and self.lexicon.type_of(getattr(t, "name", "")) == "object" and t == self.last_object

        first = action.frames[0]
        for frame in action.frames:
            ok = True
            for k, item in enumerate(frame.items):
                if isinstance(item, Slot) and pronoun(item.role):
                    nxt = frame.items[k + 1] if k + 1 < len(frame.items) else None
                    if k != 1 or isinstance(nxt, Slot):
                        ok = False
            if ok:
                return frame
        return first

    def generic(self, step: Compound, form: str) -> str:
        """An action the lexicon has no frame for: "do action 0 with the ball, Andy and left"."""
        head = f"{self.inflect('do', form)} {' '.join(name_words(step.functor))}"
        if not step.args:
            return head
        return f"{head} with {join([self.np(a, 'reflexive') for a in step.args], oxford=False)}"

    def inflect(self, verb: str, form: str) -> str:
        if form == "s":
            return self.lexicon.s_form(verb)
        if form == "ing":
            return self.lexicon.ing_form(verb)
        return verb

    def clause(self, step: Compound) -> str:
        """The step as what its actor does: "I stand up", "you pass me the knife", "Andy moves it left"."""
        actor = self.actor(step)
        if actor is None or actor == self.me or actor == self.you:
            subject = "I" if actor == self.me else "you"
            if actor is None:
                subject = "I" if self.me == SELF else "you"
            return f"{subject} {self.vp(step, 'base')}"
        return f"{self.np(actor, 'subject')} {self.vp(step, 's')}"

    def order(self, step: Compound) -> str:
        """The step as an order to the robot: "move the knife up", "have Andy grab the cup"."""
        actor = self.actor(step)
        if actor is None or actor == SELF:
            return self.vp(step, "base")
        return f"have {self.np(actor, 'object')} {self.vp(step, 'base')}"

    def gerund(self, step: Compound) -> str:
        actor = self.actor(step)
        if actor is None or actor == SELF:
            return self.vp(step, "ing")
        return f"having {self.np(actor, 'object')} {self.vp(step, 'base')}"

    def actor(self, step: Compound) -> Term | None:
        action = self.action(step.functor)
        if action is None or not action.implied_actor or len(action.roles) != len(step.args):
            return None
        return step.args[0]

    # --- states -----------------------------------------------------------------------------------

    def state(self, formula: Compound, mode: str = "finite", same_subject: Compound | None = None) -> str:
        """A condition in words. mode: finite ("I am holding it"), must ("I must be holding it"), neednot
        ("I no longer need to be holding it"), gerund ("me holding it", after "instead of")."""
        negative = is_negation(formula) and type(formula.args[0]) is Compound
        f = formula.args[0] if negative else formula
        pred = self.lexicon.predicates.get(f.functor)
        if pred is None or len(pred.types) != len(f.args) or not pred.templates:
            text = f"{f} holds" if not negative else f"{f} does not hold"
            return text
        tpl = _said_template(pred)
        subject = f.args[0]
        omit = mode == "gerund" and same_subject is not None and _subject(same_subject) == subject
        subj = "" if omit else self.np(subject, "subject")
        rest = []
        for k, item in enumerate(tpl.items):
            if isinstance(item, int):
                salient = not (rest and rest[-1] in NOT_SALIENT_AFTER)
                rest.append(self.np(f.args[item], "object", actor=subject, salient=salient))
            elif not (tpl.kind == "verb" and k == 0):
                rest.append(item)
        rest_text = " ".join(rest)
        person = "1" if subj == "I" else ("2" if subj == "you" else "3")
        if tpl.kind == "be":
            be = {"1": "am", "2": "are", "3": "is"}[person]
            if mode == "must":
                aux = "must not be" if negative else "must be"
            elif mode == "neednot":
                aux = ("no longer needs to be" if person == "3" else "no longer need to be")
                if negative:
                    aux += " not"
            elif mode == "gerund":
                aux = "not being" if negative else "being"
                if tpl.items and isinstance(tpl.items[0], str) and tpl.items[0].endswith("ing"):
                    aux = "not" if negative else ""
                subj = self.np(subject, "object") if subj == "I" else subj
            else:
                aux = f"{be} not" if negative else be
            words = [subj, aux, rest_text]
        else:
            verb = tpl.items[0]
            if mode == "must":
                v = f"must not {verb}" if negative else f"must {verb}"
            elif mode == "neednot":
                v = ("no longer needs to " if person == "3" else "no longer need to ") + verb
                if negative:
                    v = ("no longer needs to not " if person == "3" else "no longer need to not ") + verb
            elif mode == "gerund":
                v = ("not " if negative else "") + self.lexicon.ing_form(verb)
                subj = self.np(subject, "object") if subj == "I" else subj
            else:
                if negative:
                    v = ("cannot " if verb == "see" else ("does not " if person == "3" else "do not ")) + verb
                else:
                    v = self.lexicon.s_form(verb) if person == "3" else verb
            words = [subj, v, rest_text]
        return " ".join(w for w in words if w)



COMPONENT_WORDS = {"actiondb": "action database", "goals": "goal manager", "nl": "language system",
                   "sequencer": "sequencer", "modifier": "modifier", "body": "body"}
"""The architecture's components in words a person knows (the bus names are for programmers)."""

def _subject(f: Compound) -> Term | None:
    inner = f.args[0] if is_negation(f) and type(f.args[0]) is Compound else f
    return inner.args[0] if type(inner) is Compound and inner.args else None


def _said_template(pred) -> Template:
    verbs = [t for t in pred.templates if t.kind == "verb"]
    if pred.name == "see" and verbs:
        return verbs[0]
    return pred.templates[0]


def join(parts: list[str], oxford: bool = True) -> str:
    parts = [p for p in parts if p]
    if not parts:
        return ""
    if len(parts) == 1:
        return parts[0]
    if len(parts) == 2:
        return f"{parts[0]} and {parts[1]}"
    return ", ".join(parts[:-1]) + ("," if oxford else "") + " and " + parts[-1]


def _cap(s: str) -> str:
    return s[:1].upper() + s[1:] if s else s


def robot_voice(speaker: str, lexicon: Lexicon | None = None) -> Voice:
    return Voice(SELF, Const(speaker), lexicon or shipped_lexicon(), robot=True)


def person_voice(speaker: str, lexicon: Lexicon | None = None) -> Voice:
    return Voice(Const(speaker), SELF, lexicon or shipped_lexicon(), robot=False)


# --- describing a script --------------------------------------------------------------------------

def describe(script: ActionScript, goal: Compound | None, speaker: str, lexicon: Lexicon | None = None) -> str:
    """The paper's description: "To do a squat I raise my arms, I crouch down, and I stand up."."""
    v = robot_voice(speaker, lexicon)
    if goal is None or goal.functor != script.name or len(goal.args) != len(script.params):
        goal = script.head
    binding = script.binding(goal)
    intro = v.vp(goal, "base")
    if script.primitive:
        return f"{_cap(v.clause(goal))} directly; it is one of my basic actions."
    steps = [substitute(s, binding) for s in script.steps]
    if not steps:
        return f"I know the name of {intro}, but it has no steps yet."
    comma = "," if len(goal.args) > (1 if v.actor(goal) is not None else 0) else ""
    text = f"To {intro}{comma} {join([v.clause(s) for s in steps])}."
    extra = []
    for kind, lead, mode in (("pre", "Before I start,", "must"), ("operating", "While I do it,", "must"),
                             ("post", "Afterwards,", "finite"), ("failure", "If I fail,", "finite")):
        conds = [substitute(c, binding) for c in script.conditions(kind)]
        if conds:
            v.last_object = None
            extra.append(f"{lead} {join([v.state(c, mode) for c in conds])}.")
    return " ".join([text] + extra)


# --- saying a modification as the person would ----------------------------------------------------

_CLAUSE_WORD = {"pre": "Before", "operating": "While", "post": "After", "failure": "If"}


def say_modification(modification: Modification | Compound | str, speaker: str,
                     lexicon: Lexicon | None = None) -> str:
    """A modification predicate as an instruction in the person's words (understood back by Understander)."""
    mod = modification if isinstance(modification, Modification) else parse_modification(modification)
    v = person_voice(speaker, lexicon)
    op, loc = mod.op, mod.location
    if mod.is_like:
        new, base = v.order(mod.target), v.order(mod.base)
        return _cap(f"{new} is like {base}, but {_like_op(v, op, loc)}.")
    if isinstance(loc, StepLocation):
        target = v.clause(mod.target)
        if isinstance(op, Insert):
            body = v.order(op.item)
        elif isinstance(op, Remove):
            body = f"do not {v.order(op.item)}"
        else:
            old = v.order(op.old)
            body = f"replace {old} with {v.order(op.new)}"
        if loc.anchor is not None:
            body += f" {loc.side} {v.clause(loc.anchor)}"
        elif isinstance(op, Insert):
            body += " at the end"
        return f"When {target}, {body}."
    kind = loc.kind
    if kind == "failure":
        actor = v.actor(mod.target)
        if actor is None or actor == SELF:
            clause = f"If you fail to {v.vp(mod.target, 'base')}"
        else:
            clause = f"If {v.np(actor, 'subject')} fails to {v.vp(mod.target, 'base')}"
    else:
        clause = f"{_CLAUSE_WORD[kind]} {v.clause(mod.target)}"
        if kind == "post":
            clause += " successfully"
    finite = kind in ("post", "failure")
    if isinstance(op, Insert):
        body = v.state(op.item, "finite" if finite else "must")
    elif isinstance(op, Remove):
        if finite:
            body = f"do not assume that {v.state(op.item, 'finite')}"
        elif is_negation(op.item):
            v.last_object = None
            target = v.clause(mod.target)
            return (f"When {target}, remove the {'pre-condition' if kind == 'pre' else 'operating condition'} "
                    f"that {v.state(op.item, 'finite')}.")
        else:
            body = v.state(op.item, "neednot")
    else:
        new = v.state(op.new, "finite" if finite else "must")
        body = f"{new} instead of {v.state(op.old, 'gerund', same_subject=op.new)}"
    return f"{clause}, {body}."


def _like_op(v: Voice, op, loc) -> str:
    if isinstance(op, Remove):
        text = f"without {v.gerund(op.item)}"
    elif isinstance(op, Insert):
        text = v.order(op.item)
    else:
        return f"{v.order(op.new)} instead of {v.gerund(op.old)}"
    if isinstance(loc, StepLocation) and loc.anchor is not None:
        return f"{text} {loc.side} {v.clause(loc.anchor)}"
    return text + (" at the end" if isinstance(op, Insert) else "")


# --- confirming a modification --------------------------------------------------------------------

def confirm(result: ModResult, decision: Decision | None, speaker: str, lexicon: Lexicon | None = None,
            users: Iterable[str] = (), kept: Iterable[str] = ()) -> str:
    """One sentence saying what a modification changed: "Ok. When I pass you the knife I will now move it
    toward you instead of forward."; a modification that changed nothing: "I already do that.". With
    ``users`` (the scripts that will run the new version) and ``kept`` (those that keep the original), a
    second sentence says which scripts the change reaches (:func:`impact`)."""
    if not (result.changes or result.created):
        return "I already do that." if result.modification.on_steps else "I already know that."
    return f"Ok. {changed(result, decision, speaker, lexicon, users, kept)}"


def impact(users: Iterable[str] = (), kept: Iterable[str] = ()) -> str:
    """Which other scripts a change reaches: "The script exercise now uses the new version." (it will run
    the new version: an overwrite), "The script serve still uses the old one." (it keeps the original: a
    retain); both when some do and some do not; "" when no other script uses the changed one."""
    def names(xs):
        return list(dict.fromkeys(xs))

    def lead(ns):
        return f"The script{'s' if len(ns) > 1 else ''} {join(ns)}"

    new, old = names(users), [n for n in names(kept) if n not in set(users)]
    out = []
    if new:
        out.append(f"{lead(new)} now {'use' if len(new) > 1 else 'uses'} the new version.")
    if old:
        out.append(f"{lead(old)} still {'use' if len(old) > 1 else 'uses'} the old one.")
    return " ".join(out)


def changed(result: ModResult, decision: Decision | None, speaker: str, lexicon: Lexicon | None = None,
            users: Iterable[str] = (), kept: Iterable[str] = ()) -> str:
    """What a modification changed, in one sentence (no "Ok."), for "what did you change?"; and, with
    ``users``/``kept``, which other scripts it reaches (:func:`impact`)."""
    text = _changed(result, decision, speaker, lexicon)
    extra = impact(users, kept) if result.changes else ""
    return f"{text} {extra}" if extra else text


def _changed(result: ModResult, decision: Decision | None, speaker: str, lexicon: Lexicon | None = None) -> str:
    v = robot_voice(speaker, lexicon)
    mod = result.modification
    if not result.changes and not result.created:
        return "I changed nothing: I already did that."
    binding = result.binding or {}
    script = result.script
    head = substitute(script.head, binding) if binding else (mod.target if mod.base is None else mod.target)
    if mod.is_like:
        head = mod.target
    g = lambda t: substitute(t, binding) if (t is not None and binding) else t  # noqa: E731
    if mod.is_like:
        new = v.vp(head)
        base = v.gerund(mod.base)
        change = result.changes[0] if result.changes else None
        return f"Now I know how to {new}: like {base}{_like_change(v, change, g)}."
    sentences = []
    for change in result.changes:
        v.last_object = None
        sentences.append(_change_sentence(v, change, head, g))
    text = " ".join(sentences)
    if decision is Decision.RETAIN:
        text += " I kept the old version too."
    return text


def _like_change(v: Voice, change: Change | None, g) -> str:
    if change is None:
        return ""
    if change.op == "remove":
        return f", but without {v.gerund(g(change.old))}"
    if change.op == "insert":
        if change.part == "steps":
            where = " at the end" if change.anchor is None else f" {change.side} {v.clause(g(change.anchor))}"
            return f", but I also {v.vp(g(change.new))}{where}"
        return f", but {v.state(g(change.new))}"
    return f", but I {v.vp(g(change.new))} instead of {v.gerund(g(change.old))}"


def _change_sentence(v: Voice, change: Change, head: Compound, g) -> str:
    new, old, anchor = g(change.new), g(change.old), g(change.anchor)
    if change.part == "steps":
        when = f"When {v.clause(head)}"
        if change.op == "replace":
            ell = _ellipsis(old, new)
            if ell is not None:
                return f"{when} I will now {v.vp(new)} instead of {v.np(ell, 'object')}."
            return f"{when} I will now {v.vp(new)} instead of {v.gerund(old)}."
        if change.op == "insert":
            if anchor is not None:
                return f"{when} I will now also {v.vp(new)} {change.side} {v.clause(anchor)}."
            if change.index == 0:
                return f"{when} I will now {v.vp(new)} first."
            return f"{when} I will now also {v.vp(new)} at the end."
        return f"{when} I will no longer {v.vp(old)}."
    lead = {"pre": "before", "operating": "while", "post": "after", "failure": "if I fail to"}[change.part]
    clause = f"if I fail to {v.vp(head)}" if change.part == "failure" else f"{lead} {v.clause(head)}"
    finite = change.part in ("post", "failure")
    if change.op == "insert":
        return f"Now I know that {clause}, {v.state(new, 'finite' if finite else 'must')}."
    if change.op == "remove":
        if finite:
            return f"{_cap(clause)}, I no longer assume that {v.state(old)}."
        return f"{_cap(clause)}, {v.state(old, 'neednot')}."
    said_new = v.state(new, 'finite' if finite else 'must')
    return f"Now I know that {clause}, {said_new} instead of {v.state(old, 'gerund', same_subject=new)}."


def _ellipsis(old: Compound | None, new: Compound | None) -> Term | None:
    """The old argument when two steps differ in exactly one, the last one: "toward you instead of forward"."""
    if old is None or new is None or old.functor != new.functor or len(old.args) != len(new.args):
        return None
    diff = [i for i, (a, b) in enumerate(zip(old.args, new.args)) if a != b]
    if len(diff) == 1 and diff[0] == len(old.args) - 1:
        return old.args[diff[0]]
    return None


# --- asking before a change that breaks something --------------------------------------------------

def keep_question(result: ModResult, problems: Iterable, speaker: str, lexicon: Lexicon | None = None) -> str:
    """What a flagged change would break, one sentence per problem, and the question: "If I lower my arms
    at the end of squat, I will no longer have my arms raised while I do exercise. Keep the change?".
    ``problems`` are the consistency check's, grounded (objects with kind, script, step, condition,
    breaker), or their dict form."""
    sentences = []
    for p in problems:
        sentence = problem_sentence(result, p, speaker, lexicon)
        if sentence not in sentences:
            sentences.append(sentence)
    if not sentences:
        sentences.append(f"That change to {_name(result.script.name)} may break something.")
    return " ".join(sentences) + " Keep the change?"


def problem_sentence(result: ModResult, problem, speaker: str, lexicon: Lexicon | None = None) -> str:
    """One problem of the consistency check in English: the change as a condition, then what breaks."""
    v = robot_voice(speaker, lexicon)
    p = _problem_fields(problem)
    change = result.changes[0] if result.changes else None
    cond = p["condition"]
    if change is not None:
        v.last_object = None
        lead = f"If {_change_clause(v, result, change)}, "
    else:
        lead = f"If I change {_name(result.script.name)} that way, "
    where = _name(p["script"])
    if p["kind"] == "post" and p["breaker"] is None:
        return f"{lead}I can no longer be sure that {v.state(cond)} at the end of {where}."
    consequence = _will_break(v, cond)
    if p["kind"] == "post":
        return f"{lead}{consequence} at the end of {where}."
    if p["kind"] == "pre" or p["step"] is not None:
        return f"{lead}{consequence} when I {_step_vp(v, p['step'])} in {where}."
    return f"{lead}{consequence} while I do {where}."


def _problem_fields(problem) -> dict:
    from minidiarc.agent.terms import parse_term
    if isinstance(problem, dict):
        t = lambda k: parse_term(problem[k]) if problem.get(k) else None  # noqa: E731
        return {"kind": problem["kind"], "script": problem["script"], "step": t("step"),
                "condition": t("condition"), "breaker": t("breaker")}
    return {"kind": problem.kind, "script": problem.script, "step": problem.step, "condition": problem.condition,
            "breaker": problem.breaker}


def _name(name: str) -> str:
    return " ".join(name_words(name)) if name else "it"


def _step_vp(v: Voice, step: Compound | None) -> str:
    if step is None:
        return "do it"
    if v.action(step.functor) is None:
        return f"do {_name(step.functor)}"
    return v.vp(step)


def _will_break(v: Voice, needed: Compound) -> str:
    """What will hold instead of ``needed``: "I will no longer have my arms raised" (needed positive);
    "I will still be holding it" (needed negative: not(holding(self,knife)))."""
    negative = is_negation(needed) and type(needed.args[0]) is Compound
    if negative:
        said = v.state(needed.args[0], "must")
        return said.replace(" must ", " will still ", 1) if " must " in said else f"still, {v.state(needed.args[0])}"
    said = v.state(needed, "must")
    return said.replace(" must ", " will no longer ", 1) if " must " in said else f"no longer {said}"


def _change_clause(v: Voice, result: ModResult, change: Change) -> str:
    """The change as something the robot would do: "I lower my arms at the end of squat"."""
    binding = result.binding or {}
    g = lambda t: substitute(t, binding) if (t is not None and binding) else t  # noqa: E731
    where = _name(change.script)
    new, old, anchor = g(change.new), g(change.old), g(change.anchor)
    if change.part == "steps":
        if change.op == "insert":
            steps = result.script.steps if change.script == result.script.name else ()
            if steps and change.index == len(steps) - 1:
                return f"I {_step_vp(v, new)} at the end of {where}"
            if change.index == 0:
                return f"I {_step_vp(v, new)} at the start of {where}"
            if anchor is not None:
                return f"I {_step_vp(v, new)} {change.side} {v.clause(anchor)} in {where}"
            return f"I also {_step_vp(v, new)} in {where}"
        if change.op == "remove":
            return f"I no longer {_step_vp(v, old)} in {where}"
        return f"I {_step_vp(v, new)} instead of {v.gerund(old)} in {where}"
    if change.part in ("pre", "operating"):
        if change.op == "remove":
            return f"{where} no longer needs that {v.state(old)}"
        return f"{where} needs that {v.state(new)}"
    if change.part == "post":
        if change.op == "remove":
            return f"I no longer assume that {v.state(old)} after {where}"
        return f"{v.state(new)} after {where}"
    return f"I change what happens when {where} fails"


def kept_as_it_was(name: str | None) -> str:
    """``answer(no)`` to "Keep the change?"."""
    return f"Ok, I left {_name(name)} as it was." if name else "Ok, I left it as it was."


# --- offering a repair ------------------------------------------------------------------------------

def offer(justification: Compound, plan: Iterable[Compound], speaker: str, lexicon: Lexicon | None = None) -> str:
    """A failure and what would repair it: "Sorry, I cannot hand you the knife because I am not holding
    the knife. Shall I pick it up first?"."""
    text = explain(justification, speaker, lexicon)
    plan = list(plan)
    if not plan:
        return text
    v = robot_voice(speaker, lexicon)
    reason = _reason_formula(justification)
    if reason is not None:          # the object the explanation ended on is "it" in the offer
        for a in reason.args if type(reason) is Compound else ():
            inner = a if type(a) is not Compound else None
            if inner is not None and type(inner) is Const and v.lexicon.type_of(inner.name) == "object":
                v.last_object = inner
    phrases = [_step_vp(v, a) for a in plan]
    said = phrases[0] if len(phrases) == 1 else ", then ".join(phrases)
    return f"{text} Shall I {said} first?"


# --- plans -----------------------------------------------------------------------------------------

def said_plan(plan: Iterable[Compound], speaker: str, lexicon: Lexicon | None = None) -> str:
    """A plan said back: "I will pick up the knife and then hand it to you."."""
    v = robot_voice(speaker, lexicon)
    phrases = [v.vp(a) for a in plan]
    if not phrases:
        return "Ok, that is so already."
    return "I will " + ", then ".join(phrases[:-1]) + (" and then " if len(phrases) > 1 else "") + phrases[-1] + "."


def no_way(formula: Compound, speaker: str, lexicon: Lexicon | None = None) -> str:
    """A state goal the planner found no plan for: "I know no way to make you hold the knife."."""
    return f"I know no way to {_causative(robot_voice(speaker, lexicon), formula)}."


def _causative(v: Voice, f: Compound) -> str:
    """Making a state true: "make you hold the knife" (a verb template), else "make sure that ..."."""
    pred = v.lexicon.predicates.get(f.functor) if type(f) is Compound else None
    verbs = [t for t in pred.templates if t.kind == "verb"] if pred is not None and len(pred.types) == len(f.args) else []
    if not verbs:
        return f"make sure that {v.state(f)}" if type(f) is Compound else f"make {f} true"
    words = [] if f.args[0] == v.me else ["make", v.np(f.args[0], "object")]
    for item in verbs[0].items:
        words.append(v.np(f.args[item], "object", actor=f.args[0]) if isinstance(item, int) else item)
    return " ".join(words)


def _reason_formula(justification: Compound) -> Compound | None:
    """The condition a ``cannot(G,because(not(F)))`` failure names (F), else None."""
    from minidiarc.agent.vocabulary import reason_of
    r = reason_of(justification)
    if type(r) is Compound and is_negation(r) and type(r.args[0]) is Compound:
        return r.args[0]
    return r if type(r) is Compound else None


def refusal(speaker: Term, lexicon: Lexicon | None = None) -> str:
    """An admin goal from a speaker who is not a supervisor."""
    lex = lexicon or shipped_lexicon()
    who = ""
    if type(speaker) is Const and speaker.name != "someone":
        who = _cap(lex.constant_words(speaker.name) if lex.type_of(speaker.name) else speaker.name)
    return f"Sorry, {who}, only a supervisor can change how I do things." if who else \
        "Sorry, only a supervisor can change how I do things."


def _is_refusal(r) -> bool:
    return (type(r) is Compound and is_negation(r) and type(r.args[0]) is Compound
            and r.args[0].functor == "hasRole" and len(r.args[0].args) == 2)


# --- explaining a failure -------------------------------------------------------------------------

def explain(justification: Compound, speaker: str, lexicon: Lexicon | None = None) -> str:
    """A justification predicate as an apology with its reason:
    ``cannot(handOver(self,brad,knife),because(not(holding(self,knife))))`` ->
    "Sorry, I cannot hand you the knife because I am not holding the knife."."""
    v = robot_voice(speaker, lexicon)
    if type(justification) is Compound and justification.functor == "cannot" and justification.args:
        goal = justification.args[0]
        reasons = list(justification.args[1:])
        if len(reasons) == 1 and type(reasons[0]) is Compound and reasons[0].functor == "because":
            reasons = list(reasons[0].args)
        if type(goal) is Compound:
            for r in reasons:
                if r == Const("nothingToConfirm"):
                    return "I have not asked you anything to say yes or no to."
                if _is_refusal(r):
                    return refusal(r.args[0].args[0], lexicon)
                if _is_know_how(r):
                    return f"Sorry, I do not know how to {v.vp(goal)}."
                if r == Const("noPlan"):
                    return no_way(goal, speaker, lexicon)
            state_goal = goal.functor in v.lexicon.predicates and goal.functor not in v.lexicon.actions
            what = _causative(v, goal) if state_goal else v.vp(goal)
            v.last_object = None
            why = join([_reason(v, r, goal) for r in reasons], oxford=False)
            return f"Sorry, I cannot {what}" + (f" because {why}." if why else ".")
    if type(justification) is Compound:
        return f"Sorry, I cannot do that because {_reason(v, justification, None)}."
    return "Sorry, I cannot do that."


def _is_know_how(r) -> bool:
    return type(r) is Compound and is_negation(r) and type(r.args[0]) is Compound and r.args[0].functor == "knowHow"


def _reason(v: Voice, r: Term, goal: Compound | None) -> str:
    if type(r) is not Compound:
        return f"of {r}"
    if r.functor == "failed" and len(r.args) >= 1 and type(r.args[0]) is Compound:
        step = r.args[0]
        if goal is not None:
            for a in goal.args:
                if type(a) is Const and v.lexicon.type_of(a.name) == "object":
                    v.last_object = a
        text = f"I cannot {v.vp(step)}"
        if len(r.args) > 1:
            inner = _reason(v, r.args[1], step)
            text += f": {inner}"
        return text
    if is_negation(r) and type(r.args[0]) is Compound:
        f = r.args[0]
        if f.functor == "knowHow" and len(f.args) == 2:
            return f"I do not know how to {_bare(v, f.args[1])}"
        if f.functor == "capable" and len(f.args) == 2:
            who = v.np(f.args[0], "subject")
            be = "am" if who == "I" else ("are" if who == "you" else "is")
            return f"{who} {be} not able to {_bare(v, f.args[1])}"
        return v.state(r)
    if r.functor == "violated" and len(r.args) == 1 and type(r.args[0]) is Compound:
        f = r.args[0]
        if is_negation(f):
            return v.state(f.args[0]) + " after all" if type(f.args[0]) is Compound else str(f)
        return _no_longer(v, f)
    if r.functor == "rejected" and r.args and str(r.args[0]) in PLANNER_TROUBLE:
        return PLANNER_TROUBLE[str(r.args[0])]
    if r.functor == "notResponding":
        what = r.args[0] if r.args else Const("body")
        return f"my {COMPONENT_WORDS.get(str(what)) or ' '.join(name_words(str(what)))} is not responding"
    if r.functor == "because":
        return join([_reason(v, a, goal) for a in r.args], oxford=False)
    if r.functor in v.lexicon.predicates:
        return v.state(r)
    return f"something went wrong ({r})"


PLANNER_TROUBLE = {
    "PlannerTimeoutError": "my planner found no answer in time",
    "PlannerUnavailableError": "the planner I am set up to use is not installed",
    "PlannerFailedError": "my planner stopped with an error",
    "UnknownNameError": "I do not know one of the names in it",
}
"""Why planning a state goal could not even start or finish, in words (the reply carries the details)."""


def _no_longer(v: Voice, f: Compound) -> str:
    text = v.state(f)
    for be in (" am ", " are ", " is "):
        if be in text:
            return text.replace(be, f"{be}no longer ", 1)
    words = text.split(" ", 1)
    return f"{words[0]} no longer {words[1]}" if len(words) == 2 else text


def _bare(v: Voice, t: Term) -> str:
    name = getattr(t, "name", None) or (t.functor if type(t) is Compound else str(t))
    action = v.lexicon.actions.get(name)
    if action is not None:
        return action.bare
    return " ".join(name_words(name))


# --- short replies --------------------------------------------------------------------------------

def acknowledge(goal: Compound | None = None) -> str:
    """A goal that succeeded."""
    return "Ok."


def list_actions(names: Iterable[str], lexicon: Lexicon | None = None) -> str:
    """ "what can you do?": "I know how to find, grab, ... and do a squat." """
    lex = lexicon or shipped_lexicon()
    phrases = []
    for n in names:
        a = lex.actions.get(n)
        phrases.append(a.bare if a else " ".join(name_words(n)))
    if not phrases:
        return "I do not know how to do anything yet."
    return f"I know how to {join(phrases)}."


def answer_query(query: Compound, facts: Iterable[Compound], speaker: str, lexicon: Lexicon | None = None) -> str:
    """The answer to ``queryState(self,F)`` given the believed facts that match F."""
    v = robot_voice(speaker, lexicon)
    f = query.args[-1] if type(query) is Compound and query.functor == "queryState" and query.args else query
    facts = list(facts)
    if type(f) is not Compound:
        return "I do not know."
    open_vars = [a for a in f.args if type(a) is Var]
    if not open_vars:
        if facts:
            return f"Yes, {v.state(f)}."
        return f"No, {v.state(Compound('not', (f,)))}."
    if facts:
        parts = []
        for fact in facts:
            v.last_object = None
            parts.append(v.state(fact))
        return _cap(join(parts)) + "."
    filler = Compound(f.functor, tuple(Const("anything") if type(a) is Var else a for a in f.args))
    text = v.state(Compound("not", (filler,)))
    return _cap(text.replace("anything", "anything")) + "."
