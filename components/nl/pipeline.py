"""Understanding as one pipeline: normalize, segment, read, ground, compose.

    text --normalize--> words --segment--> clauses --read--> draft --ground--> steps --compose--> Reading

1. :mod:`.normalize`: case, punctuation, contractions, text-speak, spelling (a correction is a guess).
2. :mod:`.segment`: sentences, each an instruction, a description (evidence), a question or filler.
3. Read: the lark grammar (:class:`~.understanding.Understander`) reads what it covers; :mod:`.reader`
   reads the rest by the operator's cue words into phrases with roles.
4. :mod:`.ground`: the phrases are matched to the steps of the target script (the task named by "when you
   ...", else the task just done, else the script the phrases fit), and new steps are built from them.
5. Compose (here): one modification, or a short sequence applied as one change, and whether to ask first.

**Precision first.** A reading that needed a guess (a corrected word, a target inferred from the dialogue, a
step matched by likeness, a description used as evidence) comes back with ``confirm`` set: the robot says
it back and asks, and nothing is stored without the person's yes. Only what the grammar reads exactly, as
said, is done at once. What cannot be read raises :class:`NotUnderstoodError` in plain English: what was
understood, and what is missing.
"""

from __future__ import annotations

import copy
import threading
from dataclasses import dataclass
from typing import Callable, Iterable

from minidiarc.agent import vocabulary as V
from minidiarc.agent.errors import NotUnderstoodError
from minidiarc.agent.script import ActionScript
from minidiarc.agent.terms import Compound, Const, Term, Var

from . import reader as R
from .ground import Grounder, Sense, StepRef, Vocabulary, steps_of
from .lexicon import Lexicon
from .normalize import Normalized, Normalizer, lexicon_vocabulary
from .segment import Clause, kind_of, segment
from .understanding import DialogueContext, Understander
from .wordforms import verb_lemma

ScriptLookup = Callable[[str], "ActionScript | None"]

#: words that make a bare order after a task a correction of that task
CORRECTION_CUES = frozenset(("instead", "rather", "not", "never", "should", "next", "always", "shouldnt",
                             "supposed", "ought", "must", "need", "needs", "have", "has", "sure", "future",
                             "dont", "better", "than"))

#: words without which an utterance the grammar does not read is no correction (it is refused as the
#: grammar refuses it: "walk forward" is a word not known, not a change of a skill)
CHANGE_CUES = CORRECTION_CUES | frozenset(("when", "while", "whenever", "before", "after", "first", "then",
                                           "once", "replace", "change", "skip", "without", "also", "too",
                                           "finally", "end", "beforehand", "afterwards", "stop", "until",
                                           "finish", "forgot", "forget", "missing", "add", "fix", "remember",
                                           "lastly", "last", "afterward", "didnt", "again"))


@dataclass(frozen=True)
class Reading:
    """What an utterance was understood to ask: goals done in order as one change, and whether the robot
    must ask before doing them (``confirm``), with what it guessed (``guesses``, for the question)."""
    goals: tuple[Compound, ...]
    confirm: bool = False
    guesses: tuple[str, ...] = ()
    score: float = 0.0
    """How well the robust reading's phrases fit the steps it names (0 for the grammar's readings)."""

    def line(self) -> str:
        """As ``minidiarc parse`` prints it."""
        text = " ; ".join(str(g) for g in self.goals)
        return f"confirm: {text}" if self.confirm else text


class Pipeline:
    """Utterance + speaker + dialogue context -> :class:`Reading`. Build once per lexicon."""

    def __init__(self, understander: Understander, extra_words: Iterable[str] = ()):
        self.u = understander
        lexicon = understander.lexicon
        vocab, content = lexicon_vocabulary(lexicon, [*extra_words, *R.cue_words()])
        self.normalize = Normalizer(vocab, content)
        self.vocab = Vocabulary(lexicon)
        self.grounder = Grounder(self.vocab)
        self.verbs = frozenset(self.vocab.verb_actions) | frozenset(self.vocab.verb_of)
        self._turn = threading.local()
        """What one reading keeps while it runs (phrases read, clauses, the script lookup): per thread, since
        the language component reads several speakers' utterances at once with one pipeline."""

    @property
    def lexicon(self) -> Lexicon:
        return self.u.lexicon

    # --- the pipeline ---------------------------------------------------------------------------

    def read(self, text: str, speaker: str, ctx: DialogueContext) -> Reading:
        try:
            return self._read(text, speaker, ctx)
        except NotUnderstoodError as e:
            if _plain(str(e)):
                raise
            raise NotUnderstoodError(e.utterance if hasattr(e, "utterance") else text, UNREAD) from None

    def _read(self, text: str, speaker: str, ctx: DialogueContext) -> Reading:
        self._turn.orders = {}              # phrases read as orders in this utterance (read once each)
        if not isinstance(text, str):
            raise NotUnderstoodError(repr(text), "Sorry, I don't understand: that is not something said.")
        norm = self.normalize(text)
        task = self._task_done(ctx)
        strict_error: NotUnderstoodError | None = None
        for said, guessed in ((text, ()), (norm.text, tuple(f"{a} -> {b}" for a, b in norm.corrections))):
            try:
                scratch = _scratch(ctx) if said is not text else ctx
                goal = self.u.understand(said, speaker, scratch)
            except NotUnderstoodError as e:
                strict_error = strict_error or e
                if said == norm.text or norm.text == text:
                    break
                continue
            if said is not text:
                _adopt(ctx, scratch)
            if goal.functor == V.MODIFY and not self._applies(goal, ctx):
                try:                             # the grammar's reading names no step there: read it again
                    return self._robust(norm, speaker, ctx, task or goal.args[0], strict_error)
                except NotUnderstoodError:
                    pass
            if task is not None and self._is_correction(goal, task, norm):
                try:
                    return self._robust(norm, speaker, ctx, task)
                except NotUnderstoodError:
                    pass
            return Reading((goal,), bool(guessed), guessed)
        asked = self._asks(norm, speaker, ctx)
        if asked is not None:
            return asked
        return self._robust(norm, speaker, ctx, task, strict_error)

    def _clauses(self, norm: Normalized) -> list:
        """The utterance's clauses (stage 2), made once per utterance."""
        cached = getattr(self._turn, "segmented", None)
        if cached is None or cached[0] is not norm:
            cached = self._turn.segmented = (norm, segment(norm, self.verbs))
        return cached[1]

    # --- questions the grammar does not read ----------------------------------------------------

    def _asks(self, norm: Normalized, speaker: str, ctx: DialogueContext) -> Reading | None:
        """A sentence that asks how the robot does a skill, or whether it knows one, said in one of the
        lexicon's ``asks`` ways ("talk me through how you pass the knife"); or the one sentence of several
        that is not politeness, read by the grammar alone ("Thanks, that's great." is thanks)."""
        clauses = [c for c in self._clauses(norm) if c.kind != "filler"]
        pieces = [Clause(p, kind_of(p, False, self.verbs)) for c in clauses for p in R._pieces(c.words)]
        if len(pieces) > len(clauses):                   # "Thanks, that's great.": the parts between commas
            kept = [p for p in pieces if p.kind != "filler" and not _pleasantry(p.words)]
            if len(kept) == 1 and len(pieces) > 1:
                clauses = kept
            elif not kept:                                 # only politeness: "thanks, that's great"
                for p in pieces:
                    try:
                        goal = self.u.understand(" ".join(p.words), speaker, _scratch(ctx))
                    except NotUnderstoodError:
                        continue
                    if goal.functor in V.SPECIAL_GOALS:
                        return Reading((goal,))
        for c in clauses:
            words = tuple(w for w in c.words if w != ",")
            while words and words[0] in ("please", "ok", "okay", "so", "hey", "and", "now", "robot"):
                words = words[1:]
            for opener in (("could", "you"), ("can", "you"), ("would", "you"), ("will", "you"), ("please",)):
                if words[:len(opener)] == opener:
                    words = words[len(opener):]
            for kind, pattern in self._ask_patterns:
                x = _slot(words, pattern)
                if x is None:
                    continue
                goal = self._skill(x, speaker, ctx, kind)
                if goal is not None:
                    return Reading((goal,), False, tuple(f"{a} -> {b}" for a, b in norm.corrections))
        if len(clauses) == 1 and (len(self._clauses(norm)) > 1 or "," in norm.words):   # the rest: politeness
            for c in clauses:
                text = " ".join(w for w in c.words if w != ",")
                try:
                    goal = self.u.understand(text, speaker, _scratch(ctx))
                except NotUnderstoodError:
                    continue
                if goal.functor == V.MODIFY:
                    return None
                return Reading((goal,), bool(norm.corrections) or goal.functor not in V.SPECIAL_GOALS,
                               tuple(f"{a} -> {b}" for a, b in norm.corrections))
        return None

    @property
    def _ask_patterns(self) -> list[tuple[str, tuple[str, ...]]]:
        if not hasattr(self, "_asks_cache"):
            asks = self.lexicon.data.get("asks") or {}
            pats = [(kind, tuple(p.split())) for kind, ps in asks.items() for p in ps]
            self._asks_cache = sorted(pats, key=lambda kp: -len(kp[1]))
        return self._asks_cache

    #: the grammar's own form of each kind of ask, the skill said after it
    ASKED = {"describe": ("describe how to", V.DESCRIBE), "knows_how": ("do you know how to", V.KNOWS_HOW)}

    def _skill(self, words: tuple[str, ...], speaker: str, ctx: DialogueContext, kind: str) -> Compound | None:
        """The ask of ``kind`` about a skill said as an order or a gerund ("handing over the cup"), read by
        the grammar in its own form of the ask, with what follows the skill dropped if need be ("... the cup
        you are holding"); what the person leaves open stays open ("pass the knife": to someone)."""
        lead, functor = self.ASKED[kind]
        words = R.strip_openers(tuple(w for w in words if w not in ("how", "you", "to")) if words[:2] in (
            ("how", "you"), ("how", "to")) else words)
        for n in range(len(words), 0, -1):
            part = words[:n]
            text = " ".join((lead, verb_lemma(part[0])) + part[1:])
            try:
                goal = self.u.understand(text, speaker, _scratch(ctx))
            except NotUnderstoodError:
                continue
            if goal.functor == functor:
                return goal
        return None

    def _applies(self, goal: Compound, ctx: DialogueContext) -> bool:
        """A step modification whose steps are steps the robot could take ("not on the other fork" read as
        the second fork on itself is not); one naming a step its target does not have is taken as read, for
        the modifier to say so ("When I pass you the knife I never pick it up")."""
        from minidiarc.agent.modification import Replace, StepLocation, parse_modification
        try:
            mod = parse_modification(goal)
        except Exception:
            return True
        if mod.is_like or not isinstance(mod.location, StepLocation) or ctx.scripts is None:
            return True
        target = ctx.scripts(mod.target.functor) if type(mod.target) is Compound else None
        if target is not None and target.primitive:      # "put your arms down when you stand up": standing up
            return False                                 # has no steps; the task just done has
        op = mod.op
        steps = [op.new, op.old] if isinstance(op, Replace) else [op.item]
        if mod.location.anchor is not None:
            steps.append(mod.location.anchor)
        return all(_vars(st) or self._sound(st, ctx.scripts) for st in steps if type(st) is Compound)

    def _places(self, words: tuple[str, ...]) -> bool:
        """The words say a direction or a place ("towards me!!", "left of the plate"): after a task, a
        fragment like that corrects it."""
        v = self.vocab
        tables = [v.toward_me, v.away, v.toward, [r for r, _ in v.relations]]
        return any(tuple(words[i:i + len(p)]) == p for t in tables for p in t for i in range(len(words))
                   if len(p) > 1 or p[0] not in ("to", "in", "on", "by", "at", "with", "for", "from", "out",
                                                  "off", "where", "over", "near", "up"))

    def _task_done(self, ctx: DialogueContext) -> Compound | None:
        self._turn.scripts = ctx.scripts or (lambda name: None)
        last = ctx.last_order
        if last is None or ctx.scripts is None or (ctx.session or {}).get("learning"):
            return None                    # in a lesson an order is a step taught, not a correction
        script = ctx.scripts(last.functor)
        return last if script is not None and not script.primitive else None

    def _is_correction(self, goal: Compound, task: Compound, norm: Normalized) -> bool:
        """An order read exactly, said right after a task, that corrects the task: it has a correction's
        words ("instead", "should", "next time"), or it is a step of the task done otherwise."""
        if goal.functor in V.SPECIAL_GOALS or goal.functor == task.functor:
            return False
        if CORRECTION_CUES & set(norm.words):
            return True
        return any(self._same_family(goal.functor, r.step.functor) for r in steps_of(task, self._turn.scripts))

    # --- the robust path ------------------------------------------------------------------------

    def _robust(self, norm: Normalized, speaker: str, ctx: DialogueContext, task: Compound | None,
                strict_error: NotUnderstoodError | None = None) -> Reading:
        clauses = self._clauses(norm)
        said_change = bool(CHANGE_CUES & set(norm.words)) or (
            task is not None and any(c.kind == "description" for c in clauses) and len(clauses) > 1) or (
            task is not None and self._places(norm.words))
        if not said_change or (ctx.session or {}).get("learning") or norm.names:   # "Kasper, ...": whom?
            if strict_error is not None:
                raise strict_error
            raise NotUnderstoodError(norm.text, "Sorry, I didn't hear anything I could understand.")
        draft = R.read(clauses)
        if not draft.phrases:
            raise self._refusal(norm, strict_error, draft)
        scripts = ctx.scripts or (lambda name: None)
        targets = self._targets(draft, speaker, ctx, task, scripts)
        if not targets:
            raise self._refusal(norm, strict_error, draft, no_task=True)
        best: tuple[float, list[Compound]] | None = None
        problem: str | None = None
        for k, target in enumerate(targets):
            try:
                score, mods = self._plan(draft, target, speaker, ctx, scripts)
            except _Unread as e:
                problem = problem or e.reason
                continue
            score += 0.5 if k == 0 else 0
            if best is None or score > best[0]:
                best = (score, mods)
        if best is None:
            raise self._refusal(norm, strict_error, draft, problem=problem, target=targets[0])
        guesses = tuple(f"{a} -> {b}" for a, b in norm.corrections) + ("read by likeness",)
        return Reading(tuple(best[1]), True, guesses, best[0])

    def _targets(self, draft: R.Draft, speaker: str, ctx: DialogueContext, task: Compound | None,
                 scripts: ScriptLookup) -> list[Compound]:
        """The tasks the correction may be of: those its "when" phrases name, then the task just done."""
        out: list[Compound] = []
        for p in list(draft.phrases):
            if p.role == "when" and len(p.words) > 2:      # "when you pass the knife please move it toward me"
                for n in range(len(p.words) - 1, 1, -1):
                    head = self._order(p.words[:n], speaker, ctx, task)
                    script = scripts(head.functor) if head is not None else None
                    if script is not None and not script.primitive:
                        rest = R._clean(p.words[n:])
                        if rest:
                            p.words = p.words[:n]
                            draft.phrases.insert(draft.phrases.index(p) + 1, R.Phrase("new", rest))
                        break
        news = [p for p in draft.phrases if p.role == "new"]
        whens = any(p.role == "when" for p in draft.phrases)
        for p in draft.phrases:
            if p.role != "when" and p.role != "new":
                continue
            goal = self._order(p.words, speaker, ctx, task)
            if goal is None:
                continue
            script = scripts(goal.functor)
            if script is None or script.primitive or goal in out:
                continue
            # a phrase said as an order names the task only when it is the task just done, or it opens the
            # sentence before what to change ("next time you pass me the knife, move it ..."); else it is
            # what to do ("hand it to me, not ...")
            if p.role == "new" and not (task is not None and goal.functor == task.functor) and not (
                    not whens and news and p is news[0] and len(news) > 1):
                continue
            if task is not None and goal.functor == task.functor:
                goal = task if _vars(goal) else goal
            out.append(goal)
            p.role = "target"
        if task is not None and task not in out:
            out.append(task)
        return out

    def _order(self, words: tuple[str, ...], speaker: str, ctx: DialogueContext,
               task: Compound | None) -> Compound | None:
        """The phrase read by the grammar as an order ("handing me the knife" as "hand me the knife")."""
        key = (words, speaker, task, ctx.last_object)
        memo = getattr(self._turn, "orders", None)
        if memo is not None and key in memo:
            return memo[key]
        goal = self._read_order(words, speaker, ctx, task)
        if memo is not None:
            memo[key] = goal
        return goal

    def _read_order(self, words: tuple[str, ...], speaker: str, ctx: DialogueContext,
                    task: Compound | None) -> Compound | None:
        words = R.strip_openers(words)
        if not words:
            return None
        if words[0] in ("are", "is", "am"):
            words = words[1:]
        if not words:
            return None
        first = verb_lemma(words[0])
        text = " ".join((first,) + words[1:])
        scratch = _scratch(ctx)
        if task is not None:
            objs = [a for a in task.args if type(a) is Const and self.lexicon.type_of(a.name) == "object"]
            if objs:
                scratch.last_object = objs[0]
        try:
            goal = self.u.understand(text, speaker, scratch)
        except NotUnderstoodError:
            return None
        if goal.functor in V.SPECIAL_GOALS or goal.functor in self.lexicon.predicates:
            return None
        known = goal.functor in self.lexicon.actions or goal.functor in ctx.learned.actions or (
            ctx.scripts is not None and ctx.scripts(goal.functor) is not None)
        return goal if known else None          # a word guessed to be an action is no skill to ground in

    def _plan(self, d: R.Draft, target: Compound, speaker: str, ctx: DialogueContext,
              scripts: ScriptLookup) -> tuple[float, list[Compound]]:
        refs = steps_of(target, scripts)
        if not refs:
            raise _Unread("it has no steps to change")
        actor = target.args[0] if target.args else Const("self")
        agents = [a for a in target.args[1:] if type(a) is Const and self.lexicon.type_of(a.name) == "agent"]
        recipient = agents[0] if agents else Const(speaker)
        objs = [a for a in target.args if type(a) is Const and self.lexicon.type_of(a.name) == "object"]
        groups = {k: v for k, v in self.lexicon.groups.items()}
        container = self._container(refs)
        it = objs[0] if objs else None
        if it is None:                       # "take them off", "put them down": what the person spoke of before
            for words in [*d.evidence, *(p.words for p in d.phrases)]:
                said = self.grounder.sense(words, speaker, recipient, None)
                self._complete(said, None)
                found = [o for o in said.objects if o != container] or ([said.bodypart] if said.bodypart else [])
                if found:
                    it = found[0]
                    break

        subject = self.grounder.sense(d.subject, speaker, recipient, it) if d.subject else None
        if subject is not None:
            self._complete(subject, None)
        about = subject.objects[0] if subject is not None and subject.objects else it

        kinds = [k for k, members in self.grounder.kinds().items() if len(members) > 1 and any(
            Const(m) in r.step.args for r in refs for m in members)]
        kind = kinds[0] if len(kinds) == 1 else None

        def sense(p: R.Phrase) -> Sense:
            s = self.grounder.sense(p.words, speaker, recipient, about, kind)
            if subject is not None and not s.objects and subject.objects and p.role in ("new", "old"):
                s.objects = list(subject.objects) + s.objects
                s.bare |= subject.bare & set(subject.objects)
            if subject is not None and subject.bodypart is not None and s.bodypart is None:
                s.bodypart = subject.bodypart
            if p.role in ("new", "old") and not s.objects and about is not None and s.bodypart is None \
                    and (s.relation or s.verbs) and self.lexicon.type_of(_name_of(about)) == "object":
                s.objects, s.pronouns = [about], s.pronouns | {about}   # "it should be placed left of ..."
            self._complete(s, container)
            s.strict = self._order(p.words, speaker, ctx, target)
            if s.strict is not None and s.strict.functor == target.functor:
                s.target = True                  # "good squat!": the task itself, no step of it
            if s.strict is not None and (s.strict.functor == target.functor or not self._sound(s.strict, scripts)):
                s.strict = None
            return s

        evidence = [self.grounder.sense(w, speaker, recipient, it) for w in d.evidence]

        def best(s: Sense, pool: list[StepRef]) -> tuple[StepRef, float]:
            scored = sorted(((self.grounder.match(s, r, groups) + 0.3 * sum(
                self.grounder.match(e, r, groups) > 3 for e in evidence) - 0.2 * r.depth, i)
                for i, r in enumerate(pool)), reverse=True)
            if not scored or scored[0][0] < 2.5:
                raise _Unread("no step of it is like what you said")
            if len(scored) > 1 and scored[1][0] >= scored[0][0] - 0.05 \
                    and pool[scored[1][1]].step != pool[scored[0][1]].step:
                raise _Unread("what you said is like more than one of its steps")
            return pool[scored[0][1]], scored[0][0]

        def build(s: Sense, template: Compound | None) -> Compound:
            step = self.grounder.build(s, template, actor, it, scripts, lambda lm: self._free_side(lm, refs, s))
            if step is None or not self._sound(step, scripts):
                raise _Unread("I could not tell what to do instead")
            return step

        whens = [sense(p) for p in d.of("when")]
        anchors = []
        for p in d.of("anchor"):
            a = sense(p)
            if getattr(a, "target", False):      # "after the squat": at the end of it
                d.last, d.first = (True, d.first) if p.side == "after" else (d.last, True)
                continue
            anchors.append((a, p.side))
        for s in whens:
            if not getattr(s, "target", False):
                anchors.append((s, "after"))
        olds = [sense(p) for p in d.of("old")]
        news = [sense(p) for p in d.of("new")]
        firsts = [sense(p) for p in d.of("then_first")]
        seconds = [sense(p) for p in d.of("then_second")]
        news = [s for s in news if not s.empty and not getattr(s, "target", False)]
        olds = [s for s in olds if not s.empty]
        states = [s for s in olds if s.state is not None or not (s.verbs or s.strict is not None or s.direction
                                                                    or s.relation)]
        olds = [s for s in olds if s not in states]      # "don't keep your arms up": what went wrong, not a step
        evidence = evidence + states
        if len(news) > 1 and any(s.verbs for s in news):
            news = [s for s in news if s.verbs or s.strict is not None]
        own = [r for r in refs if r.depth == 0]
        mods: list[Compound] = []
        score = 0.0
        if firsts or seconds:                                  # "X then Y": one of them is there already
            for a, b in zip(firsts, seconds):
                try:
                    ra, sa = best(a, refs)
                    if build(a, ra.step) == ra.step:
                        news.append(b)
                        anchors.append((a, "after"))
                        continue
                except _Unread:
                    pass
                best(b, refs)                    # the second must be a step there, else nothing fits
                news.append(a)
                anchors.append((b, "before"))
        if olds and not news and any(s.direction is not None or s.relation is not None for s in olds) \
                and d.replace_cue:
            raise _Unread("I could not tell what to do instead")
        if news and olds and anchors:
            try:
                self._old(olds[0], news[0], refs, best, build)
            except _Unread:                      # "don't throw the cutlery away, take it off before ...":
                evidence = evidence + olds       # what not to do is what went wrong; the rest is an insert
                olds = []
        if news and olds:
            s_new = news[0]
            old_ref, sc = self._old(olds[0], s_new, refs, best, build)
            new = build(s_new, old_ref.step)
            if new == old_ref.step:
                raise _Unread("what you said to do is what I do already")
            if self._same_family(new.functor, old_ref.step.functor):
                mods.append(_mod(target, Compound("replace", (new, old_ref.step)), Compound("step", ())))
            else:                                # "instead of dumping it all, take the cutlery off first"
                new = build(s_new, None)
                mods.append(_mod(target, Compound("insert", (new,)),
                                 Compound("step", (Compound("before", (old_ref.step,)),))))
            score += sc + 1
        elif news and anchors:
            paired = self._pairs(d, news, anchors, sense)
            for s_new in news:
                a_sense, side = paired.get(id(s_new), anchors[0])
                a_ref, sc = best(a_sense, refs)
                new = build(s_new, None)
                siblings = [r for r in refs if r.path == a_ref.path]
                k = a_ref.index + (1 if side == "after" else -1)
                if any(r.index == k and r.step == new for r in siblings):
                    raise _Unread("that is what I do already")
                loc = Compound("step", (Compound(side, (a_ref.step,)),))
                mods.append(_mod(target, Compound("insert", (new,)), loc))
                score += sc
        elif news:
            for s_new in news:
                m, sc = self._edit_or_insert(s_new, d, target, refs, own, best, build, evidence, groups)
                mods.append(m)
                score += sc
        elif olds and any(s.verbs for s in olds):
            ref, sc = best(olds[0], refs)
            mods.append(_mod(target, Compound("remove", (ref.step,)), Compound("step", ())))
            score += sc
        else:
            raise _Unread("I could not tell what to change")
        kept: list[Compound] = []
        for m in mods:                            # the same change said twice is one; the task is no step of itself
            step = m.args[1].args[0]
            if m in kept or (type(step) is Compound and step.functor == target.functor):
                continue
            kept.append(m)
        if not kept:
            raise _Unread("I could not tell what to change")
        return score, kept

    def _sound(self, step: Compound, scripts: ScriptLookup) -> bool:
        """A step the robot could take: a known action, its arguments of the parameters' types, no thing
        put on, taken off or moved toward itself."""
        script = scripts(step.functor)
        if script is None or len(script.params) != len(step.args):
            return False
        for p, a in zip(script.params, step.args):
            if type(a) is Const:
                typ = self.lexicon.type_of(a.name)
                if typ is not None and typ != p.type and not (p.type == "thing" and typ in ("agent", "object")):
                    return False
        things = [a for a in step.args[1:] if type(a) is Const and self.lexicon.type_of(a.name) == "object"]
        return len(things) == len(set(things))

    def _container(self, refs: list[StepRef]) -> Term | None:
        """The thing the task handles most (the plate of clearing the plate): what "off" is off when the
        person does not say."""
        count: dict[Term, int] = {}
        for r in refs:
            if r.depth == 0:
                for a in r.step.args[1:]:
                    if type(a) is Const and self.lexicon.type_of(a.name) == "object":
                        count[a] = count.get(a, 0) + 1
        return max(count, key=count.get) if count else None

    def _complete(self, s: Sense, container: Term | None) -> None:
        """Objects said together are their smallest group ("the fork and the knife": the cutlery); "take X
        off" or "remove X" with no place is off the task's container."""
        groups = self.lexicon.groups
        plain = [o for o in s.objects if type(o) is Const]
        names = {o.name for o in plain}
        joined = bool({"and", "&", "n", "both", "plus"} & set(s.words))      # "the fork and the knife"
        if len(names) >= 2 and joined:
            fits = [g for g, members in groups.items() if names <= members]
            if fits:
                g = min(fits, key=lambda g: len(groups[g]))
                s.objects = [Const(g)] + [o for o in s.objects if type(o) is not Const]
        together = any(tuple(s.words[i:i + len(p)]) == p for p in (("side", "by", "side"), ("each", "other"),
                                                                   ("together",), ("one", "another"))
                       for i in range(len(s.words)))
        if together and s.objects and (s.landmark is None or s.landmark == s.objects[0]):
            kind = self.grounder._kind_of(s.objects[0])       # "put the forks side by side": the later one
            members = self.grounder.kinds().get(kind or "", [])    # beside the first
            if len(members) == 2:                 # "on top of each other" keeps its "on"
                s.objects, s.landmark = [Const(members[1])], Const(members[0])
                s.relation = s.relation or "next_to"
        if s.landmark is not None and s.objects and s.landmark == s.objects[0] and container is not None:
            s.landmark = container
        takes = "take" in s.verbs or s.relation == "off"
        if takes and container is not None and s.landmark is None and s.relation in (None, "off") \
                and any(o != container for o in s.objects):
            s.relation, s.landmark = "off", container
        if s.relation == "off" and s.objects and s.objects[0] == container and s.landmark == container:
            s.objects = s.objects[1:]

    @staticmethod
    def _pairs(d: R.Draft, news: list[Sense], anchors: list, sense) -> dict:
        """Each new step with the anchor said right after it, or else right before it ("take the cutlery off
        before emptying, and put it back after"), by the order the phrases were said."""
        order = [p for p in d.phrases if p.role in ("new", "anchor")]
        by_words_new = {s.words: s for s in news}
        by_words_anchor = {a.words: (a, side) for a, side in anchors}
        out = {}
        for k, p in enumerate(order):
            s = by_words_new.get(p.words)
            if s is None:
                continue
            after = order[k + 1] if k + 1 < len(order) else None
            before = order[k - 1] if k > 0 else None
            for q in (after, before):
                if q is not None and q.role == "anchor" and q.words in by_words_anchor:
                    out[id(s)] = by_words_anchor[q.words]
                    break
        return out

    def _old(self, s_old: Sense, s_new: Sense, refs, best, build):
        """The step not to do: the phrase alone ("pushing it forward"), or a direction or place only ("not
        forward", "not on the fork") said of a step like the new one."""
        bare = not s_old.verbs and not s_old.objects and s_old.strict is None
        if bare:
            like = [r for r in refs if (s_old.direction is not None and s_old.direction in r.step.args)
                    or (s_old.landmark is not None and s_old.landmark in r.step.args)]
            if s_new.objects:
                narrowed = [r for r in like if any(o in r.step.args for o in s_new.objects)]
                like = narrowed or like
            if len({r.step for r in like}) == 1:
                return like[0], 6.0
        return best(s_old, refs)

    def _edit_or_insert(self, s: Sense, d: R.Draft, target, refs, own, best, build, evidence, groups):
        """A new step said alone: a change of the step it is like ("put the second fork next to the plate"
        edits where the second fork is put), else a step added where the person said, or at the end."""
        candidates = []
        for r in refs:
            try:
                new = build(s, r.step)
            except _Unread:
                continue
            if new == r.step or not self._same_family(new.functor, r.step.functor):
                continue
            shared = [o for o in s.objects if o in r.step.args] or (not s.objects and s.direction is not None)
            if not shared:
                continue
            sc = self.grounder.match(s, r, groups) + 0.3 * sum(self.grounder.match(e, r, groups) >= 3
                                                                 for e in evidence) - 0.2 * r.depth
            if s.direction is not None and s.direction.__class__ is Compound and any(
                    type(a) is Const and a.name in ("up", "down") for a in r.step.args):
                sc -= 2
            candidates.append((sc, r, new))
        candidates.sort(key=lambda c: -c[0])
        if candidates and (len(candidates) == 1 or candidates[0][0] > candidates[1][0] + 0.05
                           or candidates[0][2] == candidates[1][2]):
            sc, r, new = candidates[0]
            if sc >= (2 if s.verbs else 0):          # "toward me": a direction alone edits the step it fits
                return _mod(target, Compound("replace", (new, r.step)), Compound("step", ())), sc
        new = build(s, None)
        if any(r.step == new for r in refs):
            raise _Unread("what you said to do is what I do already")
        loc = Compound("step", ())
        evidence = [e for e in evidence if e.verbs]          # a step blamed is one the person said was done
        if (d.first or evidence) and not d.last:
            acting = [r for r in own if r.step.functor not in self.vocab.perceive]
            shared = [r for r in acting if set(new.args[1:]) & set(r.step.args[1:])]
            blamed = sorted(((sum(self.grounder.match(e, r, groups) for e in evidence), i)
                             for i, r in enumerate(shared or acting)), reverse=True)
            if (shared or acting) and (d.first or blamed and blamed[0][0] > 3):
                pick = (shared or acting)[blamed[0][1]] if blamed and blamed[0][0] > 3 else (shared or acting)[0]
                # a step blamed goes after the new one only when the new one takes something off what the
                # blamed one handles (the cutlery off the plate that is emptied); else the person said first
                takes_off = len(new.args) > 2 and len(pick.step.args) > 1 and new.args[2] == pick.step.args[1]
                if d.first or takes_off:
                    loc = Compound("step", (Compound("before", (pick.step,)),))
        return _mod(target, Compound("insert", (new,)), loc), 2.0

    def _same_family(self, a: str, b: str) -> bool:
        if a == b:
            return True
        fam = self.vocab.relation_actions
        places = set().union(*(fam.get(k, set()) for k in ("on", "left of", "right of")))
        return a in places and b in places

    def _free_side(self, landmark: Term, refs: list[StepRef], s: Sense) -> str:
        """"next to X": the side of X where this kind of thing already goes, else the side X itself went,
        else the side nothing else takes, else left."""
        sides = {"placeLeftOf": "left of", "placeRightOf": "right of"}
        mine = s.objects[0] if s.objects else None
        kind = (lambda t: self.lexicon.constant_words(t.name).split()[-1]) if mine is not None else None
        used: dict[str, list[Term]] = {}
        for r in refs:
            side = sides.get(r.step.functor)
            if side is None or len(r.step.args) < 3:
                continue
            obj, dest = r.step.args[1], r.step.args[2]
            if obj == landmark:
                return side
            if dest == landmark:
                used.setdefault(side, []).append(obj)
        if mine is not None:
            for side, objs in used.items():
                if any(type(o) is Const and kind(o) == kind(mine) for o in objs):
                    return side
        for side in ("left of", "right of"):
            if side not in used:
                return side
        return "left of"

    # --- refusing like a person -----------------------------------------------------------------

    def _refusal(self, norm: Normalized, strict_error: NotUnderstoodError | None, draft: R.Draft,
                 no_task: bool = False, problem: str | None = None, target: Compound | None = None):
        from .voice import robot_voice
        text = norm.text
        if target is not None:
            v = robot_voice("brad", self.lexicon)
            task = v.vp(target, "ing") if target.functor in self.lexicon.actions else "that"
            reason = (f"Sorry, I understood that you want me to change how I go about {task}, but {problem or 'not what to do'}."
                      " Could you say it another way, for example 'instead of ..., ...' or '... before ...'?")
            return NotUnderstoodError(text, reason)
        if no_task and draft.phrases and not (strict_error is not None and _plain(str(strict_error))):
            return NotUnderstoodError(text, "Sorry, I understood that you want me to change something, but not which "
                                            "task; say 'when you ...' with the task.")
        if draft.evidence and not draft.phrases:
            return NotUnderstoodError(text, "Sorry, I understood what went wrong, but not what you want me to do "
                                            "instead; tell me what to do, for example 'next time, ... instead of ...'.")
        if strict_error is not None and _plain(str(strict_error)):
            return strict_error
        return NotUnderstoodError(text, "Sorry, I didn't hear anything I could understand.")


UNREAD = ("Sorry, I did not understand that. You can tell me to do something, as in 'pass me the knife'; change "
          "how I do it, as in 'when you pass me the knife, move it toward me instead of forward'; or ask me what "
          "I can do.")


def _plain(reason: str) -> bool:
    """A refusal of the grammar's that a person can read: it names a word or a thing, not where a parse
    stopped."""
    return not any(w in reason for w in ("stops too early", "' after '", "at the start", "' before '"))


class _Unread(Exception):
    def __init__(self, reason: str):
        self.reason = reason


def _mod(target: Compound, op: Compound, loc: Compound) -> Compound:
    return Compound(V.MODIFY, (target, op, loc))


def _pleasantry(words: tuple[str, ...]) -> bool:
    """"that is great", "good job", "well done": said in passing."""
    return len(words) <= 4 and bool(set(words) & {"great", "good", "nice", "perfect", "awesome", "cool", "fine",
                                                  "lovely", "done", "job", "okay", "ok"}) and \
        not set(words) & {"not", "wrong", "bad"}


def _slot(words: tuple[str, ...], pattern: tuple[str, ...]) -> tuple[str, ...] | None:
    """The words standing for X when ``words`` fit ``pattern`` (one X), else None."""
    k = pattern.index("X")
    head, tail = pattern[:k], pattern[k + 1:]
    if len(words) <= len(head) + len(tail) or words[:len(head)] != head:
        return None
    if tail and words[len(words) - len(tail):] != tail:
        return None
    return words[len(head):len(words) - len(tail)]


def _name_of(t: Term) -> str:
    return t.name if type(t) is Const else ""


def _vars(t: Term) -> bool:
    return type(t) is Var or (type(t) is Compound and any(_vars(a) for a in t.args))


def _scratch(ctx: DialogueContext) -> DialogueContext:
    """A copy of the context to read a guess with: what the reading learns stays in the copy unless the
    reading is kept (:func:`_adopt`). The script lookup is shared, not copied."""
    out = copy.copy(ctx)
    out.learned = copy.deepcopy(ctx.learned)
    out.guesses = dict(ctx.guesses)
    out.session = dict(ctx.session)
    return out


def _adopt(ctx: DialogueContext, scratch: DialogueContext) -> None:
    for name in ("last_object", "last_agent", "last_part", "last_order", "learned", "guesses"):
        setattr(ctx, name, getattr(scratch, name))


# --- minidiarc parse ---------------------------------------------------------------------------------

_ROBOT_SCRIPTS: dict[str, dict[str, ActionScript]] = {}


def robot_scripts(robot: str | None) -> ScriptLookup:
    """The shipped scripts of ``robot`` (its own folder's over the common ones), read once per process."""
    key = robot or ""
    if key not in _ROBOT_SCRIPTS:
        from minidiarc.agent import codec
        from minidiarc.agent.store import shipped_db_path
        root = shipped_db_path()
        found: dict[str, ActionScript] = {}
        for folder in [root] + ([root / robot] if robot else []):
            for path in sorted(folder.glob("*.yaml")):
                if path.name != "types.yaml":
                    script = codec.load(path)
                    found[script.name] = script
        _ROBOT_SCRIPTS[key] = found
    table = _ROBOT_SCRIPTS[key]
    return table.get


_PIPELINES: dict[int, Pipeline] = {}


def default_pipeline() -> Pipeline:
    from .understanding import default_understander
    u = default_understander()
    if id(u) not in _PIPELINES:
        _PIPELINES[id(u)] = Pipeline(u)
    return _PIPELINES[id(u)]


def parse_dialogue(lines: Iterable[str], robot: str | None = None, speaker: str = "brad",
                   context: DialogueContext | None = None) -> list[str]:
    """``minidiarc parse``: one line per utterance, the lines one dialogue. A reading done at once prints its
    goal predicate(s); one the robot would ask about first prints ``confirm: `` and what it proposes; a
    refusal prints ``error: `` and the reply. "yes" after a ``confirm:`` line prints what it confirmed, and
    an order counts as the task just done for the lines after it."""
    p = default_pipeline()
    ctx = context if context is not None else DialogueContext(scripts=robot_scripts(robot))
    pending: Reading | None = None
    out = []
    for line in lines:
        try:
            reading = p.read(line.rstrip("\n"), speaker, ctx)
        except NotUnderstoodError as e:
            out.append(f"error: {e}")
            pending = None
            continue
        goal = reading.goals[0] if len(reading.goals) == 1 else None
        if goal is not None and goal.functor == V.ANSWER and pending is not None:
            yes = goal.args and goal.args[0] == V.YES
            out.append(Reading(pending.goals).line() if yes else str(goal))
            pending = None
            continue
        pending = reading if reading.confirm else None
        out.append(reading.line())
    return out
