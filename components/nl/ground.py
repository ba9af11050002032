"""Stage 4 of understanding: the phrases of a correction grounded in the steps of the script it corrects.

A phrase ("bring it closer to me", "the second fork next to the plate", "pushing it forward") is read into
a :class:`Sense`: the verbs said (through the lexicon's synonyms), the things and people named, a direction,
a relation to a landmark ("left of the plate"), a body part. A sense is matched against each step of the
target script, sub-scripts included (:meth:`Grounder.match`), and a new step is built from a sense and the
step it replaces (:meth:`Grounder.build`): what the phrase leaves out is taken from that step, so "bring it
over to me" in place of ``moveObj(self,knife,forward)`` is ``moveObj(self,knife,toward(brad))``.

Every word class here comes from the lexicon (``grammars/lexicon.yaml``: frames, constants, ``synonyms``),
none from code.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Iterable

from minidiarc.agent.script import ActionScript
from minidiarc.agent.terms import Compound, Const, Term, substitute
from minidiarc.agent.vocabulary import SELF

from .lexicon import Lexicon
from .wordforms import lemma, verb_lemma

DETERMINERS = frozenset("the a an my your his her its their this that these those both each all some "
                        "any our".split())
"""Skipped before a noun ("the other fork" is read by its ordinal first)."""
ME = frozenset(("me", "i", "my", "myself", "mine"))
THING_PRONOUNS = frozenset(("it", "them", "that", "this", "one", "ones", "they"))
VERTICAL = frozenset(("up", "down"))
ORDINALS = {"first": 1, "1st": 1, "second": 2, "2nd": 2, "other": 2, "another": 2, "extra": 2, "third": 3}
NUMBERS = {"one": 1, "1": 1, "two": 2, "2": 2, "three": 3, "3": 3}


@dataclass
class Sense:
    """What one phrase says about a step."""
    words: tuple[str, ...]
    verbs: list[str] = field(default_factory=list)          # lexicon verbs (synonyms mapped)
    objects: list[Term] = field(default_factory=list)
    agents: list[Term] = field(default_factory=list)
    relation: str | None = None
    landmark: Term | None = None
    direction: Term | None = None
    bodypart: Term | None = None
    state: str | None = None                                # "up" / "down" said of a body part
    strict: Compound | None = None                          # the grammar's reading of the phrase as an order
    pronouns: set = field(default_factory=set)              # things named only by "it", "them"
    bare: set = field(default_factory=set)                  # things named by their kind alone ("the fork")

    @property
    def empty(self) -> bool:
        return not (self.verbs or self.objects or self.relation or self.direction or self.bodypart
                    or self.strict is not None)


@dataclass(frozen=True)
class StepRef:
    """A step of the target script or of a sub-script, grounded with the target's binding."""
    path: tuple[str, ...]           # the scripts from the target down to the one holding the step
    index: int
    step: Compound                  # grounded
    depth: int


class Vocabulary:
    """The lexicon's word classes as the grounder reads them (built once per lexicon)."""

    def __init__(self, lexicon: Lexicon):
        self.lexicon = lexicon
        syn = lexicon.data.get("synonyms") or {}
        self.verb_of: dict[str, str] = dict(syn.get("verbs") or {})
        self.verb_actions: dict[str, set[str]] = {}
        self.relation_actions: dict[str, set[str]] = {}
        for name, action in lexicon.actions.items():
            for frame in action.frames:
                self.verb_actions.setdefault(frame.verb, set()).add(name)
                rel = _relation_words(frame)
                if rel:
                    self.relation_actions.setdefault(rel, set()).add(name)
        self.relations: list[tuple[tuple[str, ...], str]] = []
        for key, phrases in (syn.get("relations") or {}).items():
            for ph in phrases:
                self.relations.append((tuple(ph.split()), key))
        self.relations.sort(key=lambda r: -len(r[0]))
        self.toward = sorted((tuple(p.split()) for p in syn.get("toward") or ()), key=len, reverse=True)
        self.away = sorted((tuple(p.split()) for p in syn.get("away") or ()), key=len, reverse=True)
        self.people = frozenset(syn.get("people") or ())
        self.states = sorted(((tuple(p.split()), k) for k, ps in (syn.get("states") or {}).items() for p in ps),
                             key=lambda kv: -len(kv[0]))
        self.toward_me = sorted((tuple(p.split()) for p in syn.get("toward_me") or ()), key=len, reverse=True)
        self.possessive = frozenset(syn.get("toward_possessive") or ())
        self.phrasal = sorted(((tuple(k.split()), v) for k, v in (syn.get("phrasal") or {}).items()),
                              key=lambda kv: -len(kv[0]))
        self.particles: dict[str, set[str]] = {}
        """verb -> the words its frames put after it ("stand up": up): not a direction when said with it"""
        for action in lexicon.actions.values():
            for frame in action.frames:
                words = [i for i in frame.items if isinstance(i, str)]
                self.particles.setdefault(frame.verb, set()).update(words[1:])
        for phrase, verb in self.phrasal:        # "throw the food away": the "away" of throwing away
            self.particles.setdefault(verb, set()).update(phrase[1:])
        self.perceive = frozenset(syn.get("perceive") or ())
        self.phrases = sorted(lexicon.constant_phrases.items(), key=lambda kv: -len(kv[0]))
        self.relations_at = _index(self.relations)
        self.toward_at = _index((p, None) for p in self.toward)
        self.away_at = _index((p, None) for p in self.away)
        self.toward_me_at = _index((p, None) for p in self.toward_me)
        self.states_at = _index(self.states)
        self.phrasal_at = _index(self.phrasal)
        self.phrases_at: dict[str, list[tuple[tuple[str, ...], str]]] = {}
        """first word -> the names' phrases that begin with it, longest first"""
        for phrase, name in self.phrases:
            self.phrases_at.setdefault(phrase[0], []).append((phrase, name))

    def canonical_verbs(self, word: str) -> list[str]:
        """The lexicon verbs ``word`` may stand for: itself, and what the synonyms make of it ("drop" is
        releasing a thing, and lowering a body part)."""
        base = verb_lemma(word)
        out = [base] if base in self.verb_actions else []
        for w in (base, word):
            syn = self.verb_of.get(w)
            if syn is not None and syn not in out:
                out.append(syn)
        return out

    def type_of(self, name: str) -> str | None:
        return self.lexicon.type_of(name)


def _index(pairs) -> dict[str, list]:
    """(phrase, value) pairs, longest first, indexed by the phrase's first word: a look-up at one position
    tries only the phrases that can begin there."""
    out: dict[str, list] = {}
    for phrase, value in sorted(pairs, key=lambda pv: -len(pv[0])):
        out.setdefault(phrase[0], []).append((phrase, value))
    return out


def _relation_words(frame) -> str | None:
    """The words between {object} and {destination} of a frame: "left of", "on", "off", "into"."""
    items = [i if isinstance(i, str) else getattr(i, "role", None) for i in frame.items]
    if "object" in items and "destination" in items:
        a, b = items.index("object"), items.index("destination")
        if a < b:
            words = [w for w in items[a + 1:b] if w not in ("the", "to", "of", "side", "top", "down")]
            if words and all(isinstance(w, str) for w in words):
                return " ".join(words) + (" of" if words[-1] in ("left", "right") else "")
    return None


class Grounder:
    def __init__(self, vocab: Vocabulary):
        self.v = vocab

    # --- reading a phrase -----------------------------------------------------------------------

    def sense(self, words: Iterable[str], speaker: str, recipient: Term | None, it: Term | None,
              kind: str | None = None) -> Sense:
        """``kind``: the kind of thing "the second one" is when nothing said before names one (the task's)."""
        words = tuple(words)
        self._default_kind = kind
        s = Sense(words)
        v = self.v
        i, n = 0, len(words)
        last_obj: Term | None = it
        pending_rel: str | None = None
        pending_toward = False
        implied_rel: str | None = None
        verb_at = -2
        while i < n:
            w = words[i]
            phr = self._phrasal(words, i)
            if phr is not None:                    # "get back up" is standing up; "put down" a body part lowers it
                verb, ln = phr
                if verb == "lower" or verb == "raise":
                    s.state = "down" if verb == "lower" else "up"
                s.verbs.append(verb)
                verb_at = i + ln - 1
                i += ln
                continue
            # a relation ("to the left of", "next to", "on top of") or a direction phrase
            state = self._longest(words, i, v.states_at)
            if state is not None and (s.bodypart is not None or self._bodypart_ahead(words, i)):
                s.state = state[0]                       # "your arms in the air", "arms by your sides"
                i += state[1]
                continue
            mine = self._longest_plain(words, i, v.toward_me_at)
            if mine is not None and s.direction is None:      # "over here", "in my direction", "my way"
                s.direction = Compound("toward", (Const(speaker),))
                i += mine
                continue
            if i + 2 < n and words[i + 1] == "'s" and words[i + 2] in v.possessive:   # "in Brad's direction"
                who = self._peek_np(words, i, speaker, recipient)
                if who is not None and who[0] is not None and v.type_of(_name(who[0])) == "agent":
                    s.direction = Compound("toward", (who[0],))
                    i += 3
                    continue
            tow = self._longest_plain(words, i, v.toward_at)
            if tow is None and w == "over" and i + 1 < n:
                tow2 = self._longest_plain(words, i + 1, v.toward_at)
                if tow2 is not None:
                    tow = tow2 + 1
            away = self._longest_plain(words, i, v.away_at)
            if away is not None and any(words[i] in v.particles.get(vb, ()) for vb in s.verbs) \
                    and any(vb in ("empty", "take") for vb in s.verbs):
                i += 1                                   # "throw the leftovers away": a particle
                continue
            if away is not None and away > 1 and s.direction is None:
                s.direction = Const("forward")
                i += away
                continue
            rel = self._longest(words, i, v.relations_at)
            if rel is not None and rel[1] > 0:
                key, ln = rel
                nxt = self._peek_np(words, i + ln, speaker, recipient)
                if nxt is not None and nxt[0] is not None and v.type_of(_name(nxt[0])) == "agent" \
                        and tow is not None:
                    pending_toward = True
                    i += tow
                    continue
                pending_rel = key
                i += ln
                continue
            if tow is not None:
                nxt = self._peek_np(words, i + tow, speaker, recipient)
                if i + tow < n and words[i + tow] in ("them", "him", "her") and recipient is not None:
                    s.direction = Compound("toward", (recipient,))     # "move it toward them"
                    i += tow + 1
                    continue
                if nxt is not None and nxt[0] is not None and v.type_of(_name(nxt[0])) == "agent":
                    pending_toward = True
                    i += tow
                    continue
            away = self._longest_plain(words, i, v.away_at)
            if away is not None and s.direction is None:
                s.direction = Const("forward")
                i += away
                continue
            np = self._peek_np(words, i, speaker, recipient, self._kind_of(last_obj) or self._default_kind,
                               last_obj if (s.objects or pending_rel) else None)
            if np is not None:
                term, ln = np
                pronoun = term is None
                if term is not None and ln >= 1 and self._bare_kind(words[i:i + ln], term):
                    s.bare.add(term)
                if term is None:                       # a pronoun for a thing
                    term = last_obj
                    if term is not None:
                        s.pronouns.add(term)
                if term is not None:
                    typ = v.type_of(_name(term))
                    if typ == "agent":
                        if pending_toward:
                            s.direction = Compound("toward", (term,))
                            pending_toward = False
                        elif term != SELF:
                            s.agents.append(term)
                    elif typ == "bodypart":
                        s.bodypart = term
                    elif typ == "direction":
                        if verb_at == i - 1 and any(term.name in v.particles.get(vb, ()) for vb in s.verbs[-1:]) \
                                and not (s.verbs[-1:] == ["move"]):
                            pass                       # "stand up", "pick up": a particle, not a direction
                        elif term.name in VERTICAL and s.bodypart is not None:
                            s.state = term.name
                        elif term.name in VERTICAL and i + 1 < n and words[i + 1] in ("your", "my", "the") \
                                and self._peek_np(words, i + 2, speaker, recipient) is not None:
                            s.state = term.name        # "put down your arms"
                        else:
                            s.direction = term
                    else:
                        if pending_rel == "off" and not s.objects and not pronoun:
                            s.objects.append(term)     # "take off the utensils": what is taken, off the task's thing
                            s.relation = "off"
                            pending_rel = None
                            last_obj = term
                        elif pending_rel is not None:
                            if pronoun and pending_rel == "off":
                                term = None            # "take them off it": off the task's thing
                            elif term == (s.objects[0] if s.objects else it) or words[i:i + 2] == ("each", "other"):
                                term = self._other(term) or term        # "next to it", "next to each other"
                            s.relation, s.landmark = pending_rel, term
                            pending_rel = None
                        else:
                            s.objects.append(term)
                            last_obj = term
                i += ln
                continue
            if w in ("raised", "lifted") and s.bodypart is not None:
                s.state = "up"
            elif w in ("lowered",) and s.bodypart is not None:
                s.state = "down"
            if w not in DETERMINERS:
                if v.canonical_verbs(w):
                    verb_at = i
                for vb in v.canonical_verbs(w):
                    verb, _, implied = vb.partition(" ")      # "stack: put on" puts one thing on another
                    s.verbs.append(verb)
                    if implied and implied_rel is None:
                        implied_rel = implied
            i += 1
        if pending_toward and s.direction is None:
            s.direction = Compound("toward", (Const(speaker),))
        if pending_rel == "off" and s.relation is None:      # "take it off": off what the task says
            s.relation = pending_rel
        if implied_rel is not None and s.relation is None:
            s.relation = implied_rel
        return s

    def _bare_kind(self, said: tuple[str, ...], t: Term) -> bool:
        """``said`` names ``t`` by its kind alone, where the task has several of that kind ("the fork",
        "the forks" with two forks there): which one is meant is the one of the step it is said of."""
        kind = self._kind_of(t)
        if kind is None or len(self.kinds().get(kind, ())) < 2:
            return False
        nouns = [w for w in said if w not in DETERMINERS]
        return len(nouns) == 1 and lemma(nouns[0], "NOUN") == kind

    def _kind_of(self, t: Term | None) -> str | None:
        if type(t) is not Const:
            return None
        for kind, members in self.kinds().items():
            if t.name in members:
                return kind
        return None

    def _other(self, t: Term) -> Term | None:
        """The other object of ``t``'s kind, when there are two."""
        kind = self._kind_of(t)
        members = self.kinds().get(kind or "", [])
        if len(members) == 2 and type(t) is Const:
            return Const(members[1] if members[0] == t.name else members[0])
        return None

    def _bodypart_ahead(self, words, i) -> bool:
        """A body part is said just after ("... by your sides, your arms")."""
        for j in range(i, min(len(words), i + 5)):
            for _, name in self.v.phrases_at.get(words[j], ()):
                if self.v.type_of(name) == "bodypart":
                    return True
        return False

    def _phrasal(self, words, i) -> tuple[str, int] | None:
        for phrase, verb in self.v.phrasal_at.get(verb_lemma(words[i]), ()):
            k = len(phrase)
            got = words[i:i + k]
            if len(got) == k and verb_lemma(got[0]) == phrase[0] and tuple(got[1:]) == phrase[1:]:
                return verb, k
        return None

    @staticmethod
    def _longest(words, i, index):
        """The longest phrase of ``index`` said at ``i``: (its value, its length), or None."""
        for phrase, key in index.get(words[i], ()) if i < len(words) else ():
            if tuple(words[i:i + len(phrase)]) == phrase:
                return key, len(phrase)
        return None

    @classmethod
    def _longest_plain(cls, words, i, index):
        hit = cls._longest(words, i, index)
        return None if hit is None else hit[1]

    def kinds(self) -> dict[str, list[str]]:
        """kind word -> the objects of that kind, first first ("fork" -> fork, fork2)."""
        if not hasattr(self, "_kinds"):
            out: dict[str, list[str]] = {}
            for name, (typ, phrases) in self.v.lexicon.constants.items():
                if typ == "object" and name not in self.v.lexicon.groups:
                    out.setdefault(phrases[0].split()[-1], []).append(name)
            self._kinds = {k: sorted(v, key=lambda n: (len(n), n)) for k, v in out.items()}
        return self._kinds

    def _ordinal(self, words, j, last_kind: str | None) -> tuple[Term, int] | None:
        """"the first one", "the second", "the other fork", "fork two", "fork number 2", "the extra fork"."""
        kinds = self.kinds()
        w = words[j]
        nxt = words[j + 1] if j + 1 < len(words) else None
        if w in ORDINALS:
            k = ORDINALS[w]
            if nxt in kinds:
                kind, used = nxt, 2
                if j + 2 < len(words) and words[j + 2] == "one":
                    used = 3
            elif nxt in ("one", "ones") and last_kind:
                kind, used = last_kind, 2
            elif last_kind and (nxt is None or nxt not in kinds):
                kind, used = last_kind, 1
            else:
                return None
            members = kinds.get(kind, [])
            if len(members) >= k:
                return Const(members[k - 1]), used
            return None
        if w in kinds and nxt is not None:
            rest = words[j + 1:j + 3]
            if rest and rest[0] == "number":
                rest = rest[1:]
                extra = 1
            else:
                extra = 0
            if rest and rest[0] in NUMBERS:
                members = kinds[w]
                k = NUMBERS[rest[0]]
                if len(members) >= k:
                    return Const(members[k - 1]), 2 + extra
        return None

    def _peek_np(self, words, i, speaker, recipient, last_kind: str | None = None,
                 last_obj: Term | None = None) -> tuple[Term | None, int] | None:
        """A noun phrase at ``i``: (its term, or None for a pronoun standing for a thing; words used)."""
        j = i
        while j < len(words) and words[j] in DETERMINERS and words[j] not in ("it", "that", "this"):
            j += 1
        if j >= len(words):
            return None
        w = words[j]
        hit = self._ordinal(words, j, last_kind)
        if hit is not None:
            term = hit[0]
            if words[j] in ("other", "another") and last_obj is not None and term == last_obj:
                term = self._other(term) or term      # "the other fork" after the second: the first
            return term, j - i + hit[1]
        if j == i and w in ME:
            return Const(speaker), 1
        if w in ("yourself",):
            return SELF, j - i + 1
        for phrase, name in self.v.phrases_at.get(w, ()):
            k = len(phrase)
            if tuple(words[j:j + k]) == phrase:
                return Const(name), j - i + k
        base = lemma(w, "NOUN")
        if base != w:                                # "forks", "knives"
            for phrase, name in self.v.phrases_at.get(base, ()):
                if len(phrase) == 1:
                    return Const(name), j - i + 1
        if w in self.v.people and recipient is not None and w not in ("them",):
            return recipient, j - i + 1
        if w == "brad" or w == speaker:
            return Const(speaker), j - i + 1
        if j == i and w in THING_PRONOUNS:
            return None, 1
        return None if j == i else (None, j - i + 1) if w in ("one", "ones") else None

    # --- matching a sense to steps ----------------------------------------------------------------

    def verbs_of(self, action: str) -> set[str]:
        return {f.verb for f in self.v.lexicon.actions[action].frames} if action in self.v.lexicon.actions else set()

    def match(self, s: Sense, ref: StepRef, groups: dict[str, frozenset[str]]) -> float:
        """How well ``s`` names the step (0: not at all)."""
        step = ref.step
        if s.strict is not None and s.strict == step:
            return 20.0
        score = 0.0
        verbs = self.verbs_of(step.functor)
        if any(vb in verbs for vb in s.verbs):
            score += 3
        args = set(_flat(step.args))
        for o in s.objects:
            if o in args or o in s.bare and any(self._kind_of(a) == self._kind_of(o) for a in step.args[1:2]):
                score += 2
            elif type(o) is Const and any(type(a) is Const and a.name in groups.get(o.name, ()) for a in args):
                score += 1.5
            elif type(o) is Const and any(type(a) is Const and o.name in groups.get(a.name, ()) for a in args):
                score += 1
            elif o not in s.pronouns:           # "empty it": "it" may not be what the phrase is about
                score -= 1
        if s.landmark is not None:
            score += 2 if s.landmark in args else -0.5
        if s.relation is not None:
            acts = self.v.relation_actions.get(s.relation, set())
            if s.relation == "next_to":
                acts = self.v.relation_actions.get("left of", set()) | self.v.relation_actions.get("right of", set())
            score += 2.5 if step.functor in acts else (-1 if acts else 0)
        if s.direction is not None:
            dirs = [a for a in step.args if self.v.type_of(_name(a)) == "direction" or
                    (type(a) is Compound and a.functor == "toward")]
            own = {w for f in self.v.lexicon.actions[step.functor].frames for w in f.items
                   if isinstance(w, str)} if step.functor in self.v.lexicon.actions else set()
            if s.direction in step.args:
                score += 3
            elif dirs:
                score += 0.5
            elif type(s.direction) is Const and s.direction.name in own:
                score += 2.5                    # "once you are back up": the "up" of standing up
            else:
                score -= 1
        if s.bodypart is not None:
            score += 2 if s.bodypart in step.args else -1
            if s.state == "up" and step.functor == "raise" or s.state == "down" and step.functor == "lower":
                score += 2
        return score

    # --- building a new step --------------------------------------------------------------------

    def build(self, s: Sense, template: Compound | None, actor: Term, it: Term | None,
              scripts: Callable[[str], ActionScript | None], free_side: Callable[[Term], str]) -> Compound | None:
        """The step ``s`` says, what it leaves out taken from ``template``; None when no action fits."""
        lex = self.v.lexicon
        if s.strict is not None and (template is None or s.strict.functor == template.functor
                                     or not (s.relation or s.direction)):
            return s.strict
        candidates: list[str] = []
        if s.relation is not None:
            rel = s.relation
            if rel == "next_to":
                rel = free_side(s.landmark) if s.landmark is not None else "left of"
            candidates = sorted(self.v.relation_actions.get(rel, ()))
            if rel == "into" and template is not None and template.functor in candidates:
                candidates = [template.functor]
        elif s.bodypart is not None and s.state is not None:
            candidates = ["raise" if s.state == "up" else "lower"]
        elif s.direction is not None and template is not None and _has_role(lex, template.functor, "direction"):
            candidates = [template.functor]
        if not candidates:
            for vb in s.verbs:
                acts = self.v.verb_actions.get(vb, set())
                if template is not None and template.functor in acts:
                    candidates = [template.functor]
                    break
                fitting = [a for a in sorted(acts) if self._fits(a, s)]
                if fitting:
                    candidates = fitting
                    break
        if not candidates and template is not None:
            candidates = [template.functor]
        for name in candidates:
            step = self._fill(name, s, template, actor, it)
            if step is not None:
                return step
        return None

    def _fits(self, action: str, s: Sense) -> bool:
        roles = self.v.lexicon.actions[action].roles
        if s.bodypart is not None:
            return "bodypart" in roles
        if "bodypart" in roles:
            return False
        if s.landmark is not None and "destination" not in roles:
            return False
        if "destination" in roles and s.landmark is None:
            return False
        return True

    def _fill(self, name: str, s: Sense, template: Compound | None, actor: Term, it: Term | None) -> Compound | None:
        action = self.v.lexicon.actions.get(name)
        if action is None:
            return None
        t_roles: dict[str, Term] = {}
        if template is not None and template.functor in self.v.lexicon.actions:
            t_action = self.v.lexicon.actions[template.functor]
            t_roles = dict(zip(t_action.roles, template.args))
        objects = [o for o in s.objects if o != s.landmark]
        mine = t_roles.get("object")
        if objects and objects[0] in s.bare and mine is not None and self._kind_of(mine) == self._kind_of(objects[0]):
            objects[0] = mine                    # "the fork on top should go ...": the fork of that step
        args = []
        for role in action.roles:
            if role == "actor":
                val = actor
            elif role == "object":
                val = objects[0] if objects else t_roles.get("object", it)
            elif role == "destination":
                val = s.landmark if s.landmark is not None else t_roles.get("destination")
            elif role == "direction":
                val = s.direction if s.direction is not None else t_roles.get("direction")
            elif role == "bodypart":
                val = s.bodypart if s.bodypart is not None else t_roles.get("bodypart")
            elif role in ("recipient", "other"):
                val = s.agents[0] if s.agents else t_roles.get(role)
            else:
                val = t_roles.get(role)
            if val is None:
                return None
            args.append(val)
        return Compound(name, tuple(args))


def _has_role(lex: Lexicon, action: str, role: str) -> bool:
    a = lex.actions.get(action)
    return a is not None and role in a.roles


def _name(t: Term) -> str:
    return t.name if type(t) is Const else getattr(t, "functor", "")


def _flat(args) -> Iterable[Term]:
    for a in args:
        yield a
        if type(a) is Compound:
            yield from _flat(a.args)


def steps_of(target: Compound, scripts: Callable[[str], ActionScript | None], depth: int = 2) -> list[StepRef]:
    """The steps of ``target``'s script grounded with its arguments, then (depth first) its sub-scripts'."""
    out: list[StepRef] = []

    def walk(goal: Compound, path: tuple[str, ...], d: int):
        script = scripts(goal.functor)
        if script is None or script.primitive or d > depth:
            return
        binding = script.binding(goal)
        for k, step in enumerate(script.steps):
            g = substitute(step, binding)
            out.append(StepRef(path + (script.name,), k, g, d))
        for step in script.steps:
            walk(substitute(step, binding), path + (script.name,), d + 1)
    walk(target, (), 0)
    return out
