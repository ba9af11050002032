"""Generation: the speech acts — describing a script, confirming a change, explaining a failure, asking,
offering, answering — each a sentence built from the phrases of :mod:`.voice`.

The robot's voice says descriptions, confirmations and explanations; the person's voice says a
modification as the person would (:func:`say_modification`), and what it says,
:class:`~.understanding.Understander` understands back. Nothing here raises on an unknown predicate or
reason: it is said as well as it can be.
"""

from __future__ import annotations

import re
from typing import Iterable

from minidiarc.agent.decision import Decision
from minidiarc.agent.errors import PlannerFailedError, PlannerTimeoutError, PlannerUnavailableError, UnknownNameError
from minidiarc.agent import vocabulary as V
from minidiarc.agent.modification import (Insert, Modification, Remove, Replace,
                                          StepLocation, parse_modification)
from minidiarc.agent.operators import Change, ModResult
from minidiarc.agent.script import ActionScript
from minidiarc.agent.terms import Compound, Const, Term, Var, is_negation, parse_term, substitute

from .lexicon import Lexicon, name_words, shipped_lexicon
from minidiarc.agent.vocabulary import SELF

from .voice import Voice, cap, join, person_voice, robot_voice


COMPONENT_WORDS = {"actiondb": "action database", "goals": "goal manager", "nl": "language system",
                   "sequencer": "sequencer", "modifier": "modifier", "body": "body"}
"""The architecture's components in words a person knows (the bus names are for programmers)."""


# --- describing a script --------------------------------------------------------------------------

def describe(script: ActionScript, goal: Compound | None, speaker: str, lexicon: Lexicon | None = None) -> str:
    """The paper's description: "To do a squat I raise my arms, I crouch down, and I stand up."."""
    v = robot_voice(speaker, lexicon)
    if goal is None or goal.functor != script.name or len(goal.args) != len(script.params):
        goal = script.head
    if script.params and script.params[0].type == "agent" and type(goal.args[0]) is Var:
        goal = Compound(goal.functor, (SELF, *goal.args[1:]))    # how the robot does it: "I ..."
    binding = script.binding(goal)
    v.unnamed = _unnamed(script, goal)
    v.introducing = True
    intro = v.vp(goal, "base")
    if script.primitive:
        return f"{cap(v.clause(goal))} directly; it is one of my basic actions."
    v.introducing = False
    steps = [substitute(s, binding) for s in script.steps]
    if not steps:
        return f"I know the name of {intro}, but it has no steps yet."
    comma = "," if len(goal.args) > (1 if v.actor(goal) is not None else 0) else ""
    clauses = [_step_clause(v, s) for s in steps]
    if any(s.functor == V.TOGETHER for s in steps):    # "A and B" inside a step: the steps joined by "then"
        text = f"To {intro}{comma} {', then '.join(clauses)}."
    else:
        text = f"To {intro}{comma} {join(clauses)}."
    extra = []
    for kind, lead, mode in (("pre", "Before I start,", "must"), ("operating", "While I do it,", "must"),
                             ("post", "Afterwards,", "finite"), ("failure", "If I fail,", "finite")):
        conds = [substitute(c, binding) for c in script.conditions(kind)]
        if conds:
            v.last_object = None
            extra.append(f"{lead} {join([v.state(c, mode) for c in conds])}.")
    return " ".join([text] + extra)


def _unnamed(script: ActionScript, goal: Compound) -> dict:
    """The goal's variables (parameters it leaves open), each with its type and how many of that type
    come before it."""
    out: dict = {}
    for p, a in zip(script.params, goal.args):
        if type(a) is Var and a not in out:
            out[a] = (p.type, sum(1 for typ, _ in out.values() if typ == p.type))
    return out


def _step_clause(v: Voice, step: Compound) -> str:
    """A step as a clause; ``together(A,B)``: "at the same time I raise my arms and Shafer raises the arms"."""
    if step.functor == V.TOGETHER and step.args:
        return "at the same time " + join([v.clause(p) for p in step.args], oxford=False)
    return v.clause(step)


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
        return cap(f"{new} is like {base}, but {_like_op(v, op, loc)}.")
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
            return f"{cap(clause)}, I no longer assume that {v.state(old)}."
        return f"{cap(clause)}, {v.state(old, 'neednot')}."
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
        who = cap(lex.constant_words(speaker.name) if lex.type_of(speaker.name) else speaker.name)
    return f"Sorry, {who}, only a supervisor can change how I do things." if who else \
        "Sorry, only a supervisor can change how I do things."


def _is_refusal(r) -> bool:
    return (type(r) is Compound and is_negation(r) and type(r.args[0]) is Compound
            and r.args[0].functor == "hasRole" and len(r.args[0].args) == 2)


# --- explaining a failure -------------------------------------------------------------------------

def explain(justification: Compound, speaker: str, lexicon: Lexicon | None = None,
            details: dict | None = None) -> str:
    """A justification predicate as an apology with its reason:
    ``cannot(handOver(self,brad,knife),because(not(holding(self,knife))))`` ->
    "Sorry, I cannot hand you the knife because I am not holding the knife.". ``details`` (the goal's
    reply: the error's kind, and the steps a change looked among) make a refused change specific."""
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
                lesson = _lesson_reason(v, r)
                if lesson is not None:
                    return lesson
                if _is_know_how(r):
                    if goal.functor in V.SPECIAL_GOALS:
                        return f"Sorry, I do not know how to {_bare(v, r.args[0].args[1])}."
                    return f"Sorry, I do not know how to {v.vp(goal)}."
                if type(r) is Compound and r.functor == "rejected":
                    return refused_change(v, goal, str(r.args[0]) if r.args else "Error", details or {})
                if r == V.NO_PLAN:
                    return no_way(goal, speaker, lexicon)
            if goal.functor in V.SPECIAL_GOALS:
                why = join([_reason(v, r, None) for r in reasons], oxford=False)
                return f"Sorry, I cannot {_request(v, goal)}" + (f" because {why}." if why else ".")
            state_goal = goal.functor in v.lexicon.predicates and goal.functor not in v.lexicon.actions
            what = _causative(v, goal) if state_goal else v.vp(goal)
            v.last_object = None
            why = join([_reason(v, r, goal) for r in reasons], oxford=False)
            return f"Sorry, I cannot {what}" + (f" because {why}." if why else ".")
    if type(justification) is Compound:
        return f"Sorry, I cannot do that because {_reason(v, justification, None)}."
    return "Sorry, I cannot do that."


def _request(v: Voice, goal: Compound) -> str:
    """What a person asked for with a conversational goal, in words: "change how I pass you the knife"."""
    f, args = goal.functor, goal.args
    if f == V.MODIFY and args and type(args[0]) is Compound:
        if len(args) == 4:
            return f"learn how to {v.vp(args[0])}"
        return f"change how I {v.vp(args[0])}"
    if f in (V.LEARN, V.BEGIN_LEARNING, V.LIKE) and len(args) > 1 and type(args[1]) is Compound:
        return f"learn how to {v.vp(args[1])}"
    if f == V.FORGET and len(args) > 1:
        return f"forget how to {_bare(v, args[1])}"
    if f == V.USE_OLD and len(args) > 1:
        return f"go back to the old way to {_bare(v, args[1])}"
    if f == V.DESCRIBE and len(args) > 1 and type(args[1]) is Compound:
        return f"describe how to {v.vp(args[1])}"
    if f not in V.SPECIAL_GOALS:
        return v.vp(goal)
    return {V.UNDO: "undo that", V.END_LEARNING: "finish the lesson", V.DONE: "finish",
            V.LIST: "list what I know"}.get(f, "do that")


def _lesson_reason(v: Voice, r) -> str | None:
    if r == V.NOT_LEARNING:
        return "I was not learning anything; to teach me, say 'I will teach you how to ...'."
    if type(r) is Compound and r.functor == "stillLearning" and r.args and type(r.args[0]) is Compound:
        what = v.vp(r.args[0])
        return f"I am still learning how to {what}; say 'that is how you {_person_vp(v, r.args[0])}' first."
    if type(r) is Compound and r.functor == "noSteps" and r.args and type(r.args[0]) is Compound:
        return f"You have not shown me any steps of how to {v.vp(r.args[0])} yet."
    return None


def _person_vp(v: Voice, goal: Compound) -> str:
    """A goal as the person would say it to the robot ("pass me the knife")."""
    return Voice(v.you, v.me, v.lexicon, robot=False).vp(goal)


REFUSALS = {
    "UnknownActionError": "I do not know that action",
    "NotFoundError": "I do not know that action",
    "ArgumentTypeError": "the action does not fit what it is done with",
    "ArityError": "the action does not take that many things",
    "UnknownNameError": "I do not know one of the names in it",
    "TypeCheckError": "the action does not fit what it is done with",
    "MalformedModificationError": "that is not a change I can make",
    "ScriptError": "that would not be a script I could carry out",
    "StoreError": "my action database would not take it",
    "MessageError": "I could not make sense of the request",
    "MalformedTogether": "steps done at the same time must be two or more, each by a different robot",
}
"""A refused change's error kind as a reason a person understands (the kernel's message is for programmers)."""


def plain_message(message: str, lexicon: Lexicon | None = None) -> str | None:
    """A store's message ("pickUp is as it was first stored; there is nothing to undo") with its names in
    words; None when it is not plain English (it quotes a formula or a variable)."""
    if not message or "(" in message or "?" in message or "{" in message or "'" in message:
        return None
    lex = lexicon or shipped_lexicon()
    words = [bare_name(w, lex) if re.fullmatch(r"[a-z]+(?:[A-Z0-9_]\w*)+", w) else w for w in message.split()]
    return " ".join(words).rstrip(".")


def refused_change(v: Voice, goal: Compound, kind: str, details: dict) -> str:
    """A change the kernel refused, in words: nothing matched is said as what was looked for and where,
    with the nearest real step offered ("Did you mean after I raise my arms?")."""
    if kind == "NoMatchError" and goal.functor == V.MODIFY:
        said = _no_match(v, goal, details)
        if said is not None:
            return said
    if kind == "AlreadyKnownError":
        new = goal.args[1] if goal.functor == V.LIKE and len(goal.args) > 1 else goal.args[0]
        if type(new) is Compound:
            return (f"Sorry, I already know how to {v.vp(new)}, so I will not make it again from another action. "
                    f"To change it, say 'when you {_person_vp(v, new)}, ...'.")
    if kind == "ModificationError":
        return f"Sorry, I cannot {_request(v, goal)}: it would change one of my basic actions."
    if kind in ("StoreError", "NotFoundError"):
        said = plain_message(details.get("message", ""), v.lexicon)
        if said:
            return f"Sorry, I cannot {_request(v, goal)}: {said}."
    reason = REFUSALS.get(kind, "something in it does not fit what I know")
    return f"Sorry, I cannot {_request(v, goal)}: {reason}."


def _no_match(v: Voice, goal: Compound, details: dict) -> str | None:
    from minidiarc.agent.errors import MinidiarcError
    try:
        mod = parse_modification(goal)
    except MinidiarcError:
        return None
    target = mod.base if mod.is_like else mod.target
    lead = f"When I {v.vp(target)}"
    op, loc = mod.op, mod.location
    if not isinstance(loc, StepLocation):
        v.last_object = None
        item = op.old if isinstance(op, Replace) else getattr(op, "item", None)
        if item is None:
            return None
        return f"Sorry, {v.vp(target)} has no such condition: {v.state(item)} is not one of them."
    nearest = [parse_term(s) for s in details.get("nearest") or ()]
    anchor_missing = loc.anchor is not None and details.get("missing") == "anchor"
    if isinstance(op, Insert) or anchor_missing:
        if loc.anchor is None:
            return None
        text = f"{lead} I never {_clause_vp(v, loc.anchor)}, so I do not know where that goes."
        if nearest:
            text += f" Did you mean {loc.side} {v.clause(nearest[0])}?"
        return text
    looked = op.old if isinstance(op, Replace) else op.item
    where = f" {loc.side} {v.clause(loc.anchor)}" if loc.anchor is not None else ""
    what = "remove" if isinstance(op, Remove) else "replace"
    text = f"{lead} I never {_clause_vp(v, looked)}{where}, so there was nothing to {what}."
    if details.get("side") in ("before", "after") and loc.anchor is not None:
        v.last_object = None
        text += f" Did you mean {details['side']} {v.clause(loc.anchor)}?"
    elif nearest:
        near = nearest[0]
        text += f" Did you mean {v.gerund(near)}?" if loc.anchor is None else \
            f" Did you mean {loc.side} {v.clause(near)}?"
    return text


def _clause_vp(v: Voice, step: Compound) -> str:
    actor = v.actor(step)
    if actor is None or actor == v.me:
        return v.vp(step)
    return f"have {v.np(actor, 'object')} {v.vp(step)}"


def _is_know_how(r) -> bool:
    return type(r) is Compound and is_negation(r) and type(r.args[0]) is Compound and r.args[0].functor == "knowHow"


def _grip_not_taken(step: Compound, why: Term) -> bool:
    """A grasp that failed for want of its own effect (the hand closed, nothing held): "I cannot grab it:
    I am not holding it" says nothing, so this is said as a grip not taken."""
    return (step.functor == "graspObj" and len(step.args) == 2 and type(why) is Compound and is_negation(why)
            and why.args[0] == Compound("holding", step.args))


def _reason(v: Voice, r: Term, goal: Compound | None) -> str:
    if type(r) is not Compound:
        return f"of {' '.join(name_words(str(getattr(r, 'name', r))))}" if type(r) is Const else "something went wrong"
    if r.functor == "failed" and len(r.args) >= 1 and type(r.args[0]) is Compound:
        step = r.args[0]
        if goal is not None:
            for a in goal.args:
                if type(a) is Const and v.lexicon.type_of(a.name) == "object":
                    v.last_object = a
        if len(r.args) > 1 and _grip_not_taken(step, r.args[1]):
            who = "I" if v.actor(step) in (None, v.me) else v.np(v.actor(step), "subject")
            return f"{who} could not get a grip on {v.np(step.args[1], 'object')}"
        inner = _reason(v, r.args[1], step) if len(r.args) > 1 else None
        if step == goal and inner:          # the goal itself failed: its reason, not "I cannot" twice
            return inner
        actor = v.actor(step)
        who = "I" if actor is None or actor == v.me else v.np(actor, "subject")
        return f"{who} cannot {v.vp(step)}" + (f": {inner}" if inner else "")
    if is_negation(r) and type(r.args[0]) is Compound:
        f = r.args[0]
        if f.functor == "knowHow" and len(f.args) == 2:
            return f"I do not know how to {_bare(v, f.args[1])}"
        if f.functor == "capable" and len(f.args) == 2:
            if f.args[1] == goal:                           # the step explained: its body cannot
                owner = "my" if f.args[0] == v.me else f"{v.np(f.args[0], 'subject')}'s"
                return f"{owner} body has no way to do that"
            who = v.np(f.args[0], "subject")
            be = "am" if who == "I" else ("are" if who == "you" else "is")
            step = f.args[1]
            what = v.vp(step) if type(step) is Compound and step.args else _bare(v, step)
            return f"{who} {be} not able to {what}"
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
        if str(what) not in COMPONENT_WORDS and str(what) in v.lexicon.constants:   # a teammate, by name
            return f"{v.np(what, 'subject')} is not responding"
        return f"my {COMPONENT_WORDS.get(str(what)) or ' '.join(name_words(str(what)))} is not responding"
    if r.functor == "because":
        return join([_reason(v, a, goal) for a in r.args], oxford=False)
    if r.functor in v.lexicon.predicates:
        return v.state(r)
    if r.functor == "rejected":
        return REFUSALS.get(str(r.args[0]) if r.args else "", "something in it does not fit what I know")
    if r == V.CANCELLED_REASON:
        return "I was stopped"
    return "something went wrong"


PLANNER_TROUBLE = {error.__name__: words for error, words in (
    (PlannerTimeoutError, "my planner found no answer in time"),
    (PlannerUnavailableError, "the planner I am set up to use is not installed"),
    (PlannerFailedError, "my planner stopped with an error"),
    (UnknownNameError, "I do not know one of the names in it"))}
"""Why planning a state goal could not even start or finish, in words, by the name of the error the goal
manager rejected it with (the reply carries the details)."""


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
        return _facts_said(v, facts)
    if type(f.args[0]) is Var:        # "what is on the table?": nothing is; "who has the knife?": nobody
        pred = v.lexicon.predicates.get(f.functor)
        none = "nobody" if pred is not None and pred.types[:1] == ("agent",) else "nothing"
        filler = Compound(f.functor, (Const(none), *(Const("anything") if type(a) is Var else a for a in f.args[1:])))
        return cap(v.state(filler)) + "."
    filler = Compound(f.functor, tuple(Const("anything") if type(a) is Var else a for a in f.args))
    return cap(v.state(Compound("not", (filler,)))) + "."


def _facts_said(v, facts: Iterable[Compound]) -> str:
    """Believed facts as one sentence, each with its own nouns (no "it" for the object of the one before)."""
    parts = []
    for fact in facts:
        v.last_object = None
        parts.append(v.state(fact))
    return cap(join(parts)) + "."


# --- lessons, questions about skills, and social replies -------------------------------------------

def bare_name(name: str, lexicon: Lexicon | None = None) -> str:
    """An action named without its arguments: "hand things over", "nod", "fetch"."""
    lex = lexicon or shipped_lexicon()
    action = lex.actions.get(name)
    return action.bare if action is not None else " ".join(name_words(name))


def lesson_said(kind: str, reply: dict, speaker: str, lexicon: Lexicon | None = None) -> str:
    """The reply to opening or dropping a lesson (or the differences being asked for)."""
    v = robot_voice(speaker, lexicon)
    lesson = reply.get("lesson") or {}
    if lesson.get("already"):
        steps = lesson.get("steps") or 0
        return (f"We are already on how to {v.vp(parse_term(lesson['goal']))}: "
                + (f"{'one step' if steps == 1 else f'{steps} steps'} so far; what comes next?" if steps
                   else "show me what to do first."))
    if lesson.get("begun"):
        text = f"Ok. Show me how to {v.vp(parse_term(lesson['goal']))}"
        if lesson.get("outer"):
            v.last_object = None
            text += f"; then we go on with how to {v.vp(parse_term(lesson['outer']))}"
        return text + "."
    dropped = reply.get("dropped")
    if dropped == "lesson":
        text = f"Ok, I forgot the lesson on how to {v.vp(parse_term(reply['goal']))}; I did not store any of it."
        if reply.get("outer"):
            v.last_object = None
            text += f" I am still learning how to {v.vp(parse_term(reply['outer']))}."
        return text
    if dropped == "differences":
        return f"Ok, I did not learn how to {v.vp(parse_term(reply['goal']))}."
    return "Ok."


_WHY_LAPSED = {"cancelled": "you stopped me", "idle": "it was left unfinished for too long",
               "interrupted": "you went on to something else", "lost": "my goal manager was restarted"}


def lapsed_lesson(lapsed: list[dict], speaker: str, lexicon: Lexicon | None = None) -> str:
    """What was dropped since the speaker's last turn: "I dropped the lesson on how to nod, because you
    stopped me; none of it was stored."."""
    v = robot_voice(speaker, lexicon)
    out = []
    for lapse in lapsed:
        why = lapse.get("why", "")
        if why.startswith("speaker:"):
            who = why.split(":", 1)[1]
            reason = f"{v.np(Const(who), 'subject') if who and who[0].isalpha() else 'someone'} asked me to do " \
                     f"something else"
        else:
            reason = _WHY_LAPSED.get(why, "I was interrupted")
        v.last_object = None
        what = v.vp(parse_term(lapse["goal"]))
        if lapse.get("kind") == "differences":
            out.append(f"I stopped asking about the differences of how to {what}, because {reason}; I did not "
                       f"learn it.")
        else:
            out.append(f"I dropped the lesson on how to {what}, because {reason}; none of it was stored.")
    return " ".join(out)


def knows_how(goal: Compound, knows: bool, speaker: str, lexicon: Lexicon | None = None, *,
              primitive: bool = False, known: bool = False) -> str:
    """The answer to "do you know how to X" / "can you X": yes, or no and why."""
    v = robot_voice(speaker, lexicon)
    if knows:
        return f"Yes, I know how to {v.vp(goal)}."
    if primitive:
        return f"No, I cannot {v.vp(goal)}: my body has no way to {bare_name(goal.functor, v.lexicon)}."
    if known:
        return f"No, I know how to {bare_name(goal.functor, v.lexicon)}, but not with those things."
    return f"No, I do not know how to {v.vp(goal)}."


def _speaker_name(speaker: str, lexicon: Lexicon | None) -> str:
    lex = lexicon or shipped_lexicon()
    if not speaker or not speaker[0].isalpha():
        return ""
    words = lex.constant_words(speaker) if lex.type_of(speaker) else " ".join(name_words(speaker))
    return cap(words)


_SOCIAL = {"hello": "Hello{who}.", "goodbye": "Goodbye{who}.", "apology": "That is all right{who}.",
           "meeting": "Nice to meet you too{who}.", "wellbeing": "I am fine, thank you{who}."}
"""The answers to the social formulas (greet(self,KIND)): a hello, taking leave, an apology, ..."""


def social(kind: str, speaker: str, lexicon: Lexicon | None = None, robot: str | None = None) -> str:
    who = _speaker_name(speaker, lexicon)
    if kind == "name":                  # "what is your name?"
        name = _speaker_name(robot, lexicon) if robot != "robot" else ""
        return f"My name is {name}." if name else "I am the robot here; I have no other name."
    return _SOCIAL.get(kind, _SOCIAL["hello"]).format(who=f", {who}" if who else "")


def you_are_welcome(speaker: str, lexicon: Lexicon | None = None) -> str:
    who = _speaker_name(speaker, lexicon)
    return f"You are welcome, {who}." if who else "You are welcome."


def doing(goal: Compound | None, asker: str | None, speaker: str, lexicon: Lexicon | None = None) -> str:
    """The answer to "what are you doing?": the goal being carried out now, said from the speaker's side
    ("I am passing you the knife", "I am making sure Andy is holding the cup"), or nothing."""
    if goal is None:
        return "I am not doing anything right now."
    v = robot_voice(speaker, lexicon)
    said = f"making sure that {v.state(goal)}" if is_negation(goal) or goal.functor in v.lexicon.predicates \
        else v.vp(goal, "ing")
    who = _speaker_name(asker, lexicon) if asker and asker != speaker else None
    return f"I am {said}, as {who} asked." if who else f"I am {said}."


def where(obj: Term, facts: Iterable[Compound], speaker: str, lexicon: Lexicon | None = None) -> str:
    """The answer to "where is the knife?": what is believed of where it is ("The knife is on the table.",
    "You are holding the knife."), or that the robot does not know."""
    v = robot_voice(speaker, lexicon)
    facts = list(facts)
    if not facts:
        who = v.np(obj, "subject")
        return f"I do not know where {who} {'am' if who == 'I' else 'are' if who == 'you' else 'is'}."
    held = [f for f in facts if f.functor == "holding"]
    if held:                                # in someone's hand: that is where it is
        return _facts_said(v, held)
    facts.sort(key=lambda f: f.functor not in _SUPPORTS)        # what holds it up first, then its sides
    first, *more = facts
    v.last_object = None
    text = v.state(first)
    if more:
        text += (", " if len(more) > 1 else " and ") + join([v.state(f, "complement") for f in more])
    return cap(text) + "."


def told(fact: Compound, changed: bool, speaker: str, lexicon: Lexicon | None = None,
         seen: bool | None = None) -> str:
    """The reply to a fact told: "Ok, now I know that the knife is on the table.", "Ok, I no longer believe
    that ...", or that it was believed already; ``seen`` False: the robot believes it though its body
    sees otherwise, and says so."""
    v = robot_voice(speaker, lexicon)
    if seen is False:
        return f"Ok, I believe you that {v.state(fact)}, though that is not what I see."
    if changed and is_negation(fact):
        return f"Ok, I no longer believe that {v.state(fact.args[0])}."
    return f"Ok, {'now I know' if changed else 'I already believed'} that {v.state(fact)}."


def trusted(reply: dict, speaker: str, lexicon: Lexicon | None = None) -> str:
    """The answer to "do you trust me?" / "do you trust Andy?" / "who do you trust?": the robot believes
    what anyone tells it; only a supervisor may change what it knows how to do."""
    v = robot_voice(speaker, lexicon)
    if reply.get("trusts") == "anyone":
        if reply.get("anyone_may_change"):
            return "I believe what anyone tells me, and anyone may change what I know how to do."
        names = [v.np(Const(s), "subject") for s in reply.get("supervisors") or () if s and s[0].isalpha()]
        if not names:
            return "I believe what anyone tells me; only a supervisor may change what I know how to do."
        return f"I believe what anyone tells me; only {join(names)} may change what I know how to do."
    person = reply.get("person") or speaker
    if person == speaker:
        name = _speaker_name(speaker, lexicon)
        text = f"Yes{', ' + name if name else ''}: I believe what you tell me"
    else:
        text = f"Yes: I believe what {v.np(Const(person), 'subject')} tells me"
    return text + ("." if reply.get("may_change") else ", but only a supervisor may change what I know how to do.")


_SUPPORTS = ("on", "in")
"""The relations that say what an object stands on or in, said before where it is beside."""


def proposal(goals: Iterable[Compound], speaker: str, lexicon: Lexicon | None = None) -> str:
    """The question the robot asks about a reading it had to guess: "When I pass you the knife, should I
    move it toward you instead of forward?"; an order read from a corrected word: "Do you want me to pass
    you the fork?". Nothing is done until the person says yes."""
    goals = list(goals)
    v = robot_voice(speaker, lexicon)
    parts = []
    for g in goals:
        if g.functor != V.MODIFY:
            return f"Do you want me to {v.vp(g)}?"
        mod = parse_modification(g)
        op, loc = mod.op, mod.location
        if mod.is_like or not isinstance(loc, StepLocation):
            return f"Do you mean: {say_modification(mod, speaker, lexicon)}"
        if isinstance(op, Insert):
            what = v.vp(op.item)
            if loc.anchor is not None:
                what += f" {loc.side} {v.clause(loc.anchor)}"
            else:
                what += " at the end"
        elif isinstance(op, Remove):
            what = f"no longer {v.vp(op.item)}"
        else:
            new, old = op.new, op.old
            gone = _ellipsis(old, new)
            what = f"{v.vp(new)} instead of " + (v.np(gone) if gone is not None else v.vp(old, "ing"))
        parts.append(what)
    target = parse_modification(goals[0]).target
    v.last_object = None
    head = v.clause(target)
    return f"When {head}, should I {join(parts, oxford=False)}?"
