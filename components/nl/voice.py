"""The voice: terms, steps and states realised as English phrases, from the lexicon.

A :class:`Voice` knows who is "I" and who is "you" — the robot's voice (``I`` the robot, ``you`` the person)
or the person's (``I`` the speaker, ``you`` the robot) — and what was said already, for pronouns. A step
is said by its action's first frame (or, when an object is a pronoun, the first frame where the pronoun
reads well: "pick it up"), unless a frame fixes roles to just the step's arguments: raising the head is
"look up"; an object said again is "it" when it is the object mentioned last. Nothing
here raises on an unknown predicate: it is said as well as it can be. The speech acts that use these
phrases (descriptions, confirmations, explanations ...) are in :mod:`.generation`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from minidiarc.agent.terms import Compound, Const, Term, Var, is_negation
from minidiarc.agent.vocabulary import SELF

from .lexicon import Action, Lexicon, Slot, Template, name_words, shipped_lexicon
from .tokens import NOT_SALIENT_AFTER


@dataclass
class Voice:
    """Who is "I" and who is "you", and what was said already (for pronouns)."""
    me: Term
    you: Term
    lexicon: Lexicon
    last_object: Term | None = None
    robot: bool = True
    unnamed: dict[Var, tuple[str, int]] = field(default_factory=dict)
    """Parameters a description leaves open: their type, and how many of that type come before them. While
    ``introducing``, one is "someone" or "something" (the next "someone else"); after, "that person", "it"
    ("the other person"): never its variable's name."""
    introducing: bool = False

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
            if t in self.unnamed:
                return self._unnamed(t, salient)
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

    def _unnamed(self, t: Var, salient: bool) -> str:
        typ, other = self.unnamed[t]
        if typ == "agent":
            return ("someone else" if other else "someone") if self.introducing else \
                ("the other person" if other else "that person")
        if typ == "object":
            said = ("something else" if other else "something") if self.introducing else \
                "it" if self.last_object == t else ("the other thing" if other else "that thing")
            if salient:
                self.last_object = t
            return said
        words = " ".join(name_words(typ))
        return (f"another {words}" if other else f"a {words}") if self.introducing else \
            (f"the other {words}" if other else f"that {words}")

    # --- verb phrases -----------------------------------------------------------------------------

    def action(self, name: str) -> Action | None:
        return self.lexicon.actions.get(name)

    def vp(self, step: Compound, form: str = "base") -> str:
        """The verb phrase of a step without its actor: "move it toward you"; form base / s / ing."""
        if step.functor == "together" and len(step.args) > 1 and all(type(a) is Compound for a in step.args):
            rest = join([self.clause(a) for a in step.args[1:]], oxford=False)
            return f"{self.vp(step.args[0], form)} while {rest}"    # "raise my arms while Shafer raises ..."
        action = self.action(step.functor)
        if action is None or len(action.roles) != len(step.args):
            return self.generic(step, form)
        actor = step.args[0] if action.implied_actor else None
        filler = {r: a for r, a in zip(action.roles, step.args)}
        frame = self._frame(action, filler)
        if frame is None:
            return self.generic(step, form)
        words = []
        for k, item in enumerate(frame.spoken or frame.items):
            if isinstance(item, Slot) and item.value is not None:
                continue
            if isinstance(item, Slot):
                salient = not (words and words[-1] in NOT_SALIENT_AFTER)
                words.append(self.np(filler[item.role], "object", actor, salient))
            elif k == 0:
                words.append(self.inflect(item, form))
            else:
                words.append(item)
        return " ".join(words)

    def _frame(self, action: Action, filler: dict):
        """The first frame that fixes roles to just these arguments ("look up"); else the first frame of those
        that fix none, unless an object said as "it" reads badly there ("pick up it"); None when no frame fits."""
        def pronoun(role):
            t = filler.get(role)
            return t is not None and self.lexicon.type_of(getattr(t, "name", "")) == "object" and t == self.last_object

        for frame in action.frames:
            fixed = frame.fixed
            if fixed and all(filler.get(r) == Const(v) for r, v in fixed.items()):
                return frame
        general = [f for f in action.frames if not f.fixed]
        if not general:
            return None
        first = general[0]
        for frame in general:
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
        ("I no longer need to be holding it"), gerund ("me holding it", after "instead of"), complement
        (what follows the subject said before: "on the table", "sees the cup")."""
        negative = is_negation(formula) and type(formula.args[0]) is Compound
        f = formula.args[0] if negative else formula
        pred = self.lexicon.predicates.get(f.functor)
        if pred is None or len(pred.types) != len(f.args) or not pred.templates:
            text = f"{f} holds" if not negative else f"{f} does not hold"
            return text
        tpl = _said_template(pred)
        subject = f.args[0]
        omit = mode == "complement" or (mode == "gerund" and same_subject is not None
                                        and _subject(same_subject) == subject)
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
        if mode == "complement":
            if tpl.kind == "be":
                return ("not " if negative else "") + rest_text
            person = "1" if subject == self.me else ("2" if subject == self.you else "3")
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


def cap(s: str) -> str:
    return s[:1].upper() + s[1:] if s else s


def robot_voice(speaker: str, lexicon: Lexicon | None = None) -> Voice:
    return Voice(SELF, Const(speaker), lexicon or shipped_lexicon(), robot=True)


def person_voice(speaker: str, lexicon: Lexicon | None = None) -> Voice:
    return Voice(Const(speaker), SELF, lexicon or shipped_lexicon(), robot=False)
