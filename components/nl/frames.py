"""Reading a verb phrase or a state by the lexicon's frames and templates.

The utterance grammar only says where a verb phrase or a state begins and ends; which action or predicate
it is, and with which arguments, is decided here, against the lexicon (and the phrases learned in the
dialogue). A verb phrase matches a frame when its words are the frame's words and its noun phrases fill the
frame's slots with the right kind of thing (a slot that fixes its role, as "look up" fixes the head of
raise, takes its constant and no words); a state matches a predicate template after its auxiliaries
("must", "no longer need to", "is") are read off as the state's *mode*. When nothing matches, the error
names the word where matching went furthest, or what is missing.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass
from typing import Iterable

from minidiarc.agent.errors import NotUnderstoodError
from minidiarc.agent.terms import Compound, Const, Term, Var
from minidiarc.agent.vocabulary import SELF

from .lexicon import Action, Frame, Learned, Lexicon, Slot, Template
from .tokens import NP_TYPES, Tok, np_term


_SLOT_TOKENS = {"agent": ("AGENT",), "object": ("OBJ",), "direction": ("DIR",), "bodypart": ("BODY",),
                "thing": ("AGENT", "OBJ")}
_SLOT_WORDS = {"agent": "someone", "object": "something", "direction": "a direction", "bodypart": "a body part",
               "thing": "something"}
_AUX = frozenset(("be", "is", "are", "am", "being", "been", "will", "would", "can", "could", "shall", "may",
                  "might", "still", "necessarily", "definitely", "really", "do", "does", "did", "not", "was",
                  "were", "keep", "stay", "remain", "need", "needs", "always"))
_NEGATORS = frozenset(("DONT", "NOLONGER", "CANNOT"))


def said(toks: Iterable[Tok], text: str | None = None) -> str:
    """The words of ``toks`` as the person said them (from ``text``), or as tokens."""
    toks = list(toks)
    if text is not None and toks and 0 <= toks[0].pos <= toks[-1].end <= len(text):
        return text[toks[0].pos:toks[-1].end]
    return " ".join(t.text for t in toks)


def _fits(tok: Tok, slot_type: str) -> bool:
    if tok.type == "TOWARDX":
        return slot_type == "direction"
    return tok.type in _SLOT_TOKENS.get(slot_type, ())


def items_with_towards(items: list[Tok]) -> list[Tok]:
    """'toward' + agent is one direction: toward(brad)."""
    out, i = [], 0
    while i < len(items):
        t = items[i]
        if t.type == "TOWARD" and i + 1 < len(items) and items[i + 1].type == "AGENT":
            out.append(Tok("TOWARDX", t.value, f"{t.text} {items[i + 1].text}", t.pos, "", (items[i + 1],),
                           items[i + 1].end))
            i += 2
            continue
        out.append(t)
        i += 1
    return out


_ARTICLES = frozenset(("a", "an", "the"))


def _unknown_name(bad: Tok, wanted: Slot, after: Tok | None, text: str, phrase: str) -> str:
    """A word never heard where a noun phrase goes: a describing word before one the robot knows ("the red
    cup"), or the name of a thing or person it does not know ("the bottle", "Tom")."""
    word = text[bad.pos:bad.end] if 0 <= bad.pos < bad.end <= len(text) else bad.text
    if after is not None and _fits(after, wanted.type):
        known = ("the " if after.type in ("OBJ", "BODY") else "") + said([after], text)
        return f"Sorry, I don't understand '{word}' in '{phrase}': I know {known}, but not what '{word}' says about it."
    if wanted.type == "agent":
        return f"Sorry, I don't know anyone called '{word}'."
    if wanted.type == "object":
        return f"Sorry, I don't know anything called '{word}'."
    return f"Sorry, I don't understand '{bad.text}' in '{phrase}'."


def _manner(items: list[Tok]) -> bool:
    """Whether the items after a verb only say how its action is done: the body part it moves and a
    direction, each at most once ("your head", "down", "your head down")."""
    kinds = [t.type for t in items]
    return bool(kinds) and len(kinds) <= 2 and set(kinds) <= {"BODY", "DIR"} and len(set(kinds)) == len(kinds)


def _match_frame(frame: Frame, items: list[Tok], missing_ok: bool):
    """(binding role -> term, None) on success, or (None, depth reached) on failure."""
    binding: dict[str, Term] = {}
    k = 0
    for fi in frame.items[1:]:
        if isinstance(fi, Slot) and fi.value is not None:
            binding[fi.role] = Const(fi.value)
            continue
        if k >= len(items):
            if missing_ok and isinstance(fi, Slot):
                binding[fi.role] = Var(fi.role)
                continue
            if missing_ok:
                continue
            return None, k
        t = items[k]
        if isinstance(fi, Slot):
            if not _fits(t, fi.type):
                return None, k
            binding[fi.role] = np_term(t)
        elif t.text != fi:
            return None, k
        k += 1
    if k < len(items):
        return None, k
    return binding, None


@dataclass
class Matcher:
    lexicon: Lexicon

    def __post_init__(self):
        # verb -> [(action, frame)] in the lexicon's order: a verb phrase tries only its verb's frames
        # (the lexicon is immutable, so this is made once)
        self.particles = frozenset(w for typ, words in self.lexicon.constants.values() if typ == "direction"
                                   for w in words)
        """The direction words ("up", "down"): after a verb, a particle that may go unsaid ("stand")."""
        self._by_verb: dict[str, list[tuple[Action, Frame]]] = {}
        for action in self.lexicon.actions.values():
            for frame in action.frames:
                self._by_verb.setdefault(frame.verb, []).append((action, frame))

    def actions(self, learned: Learned | None) -> Iterable[Action]:
        yield from self.lexicon.actions.values()
        if learned:
            yield from learned.actions.values()

    def frames_of(self, verb: str, learned: Learned | None) -> Iterable[tuple[Action, Frame]]:
        """The (action, frame) pairs said with ``verb``, in the order of :meth:`actions`."""
        yield from self._by_verb.get(verb, ())
        if learned:
            for action in learned.actions.values():
                for frame in action.frames:
                    if frame.verb == verb:
                        yield action, frame

    def vp(self, toks: list[Tok], actor: Term, text: str, learned: Learned | None = None,
           missing_ok: bool = False) -> Compound:
        """The goal a verb phrase names, with ``actor`` as the actor."""
        head = toks[0]
        if head.type in ("GENERIC", "GENERICING"):
            return self.generic(head, actor, text, learned)
        items = items_with_towards(toks[1:])
        best = (-1, None)
        # a frame said in full before one with arguments left out ("how do you set the table": the table
        # is set, not put on something unsaid)
        tries = [(a, f, False) for a, f in self.frames_of(head.value, learned)]
        if missing_ok:
            tries += [(a, f, True) for a, f, _ in tries]
        for action, frame, missing in tries:
            binding, depth = _match_frame(frame, items, missing)
            if binding is not None:
                args = []
                for role in action.roles:
                    if role == "actor":
                        args.append(actor)
                    else:
                        args.append(binding[role] if role in binding else Var(role))
                return Compound(action.name, tuple(args))
            if depth > best[0]:
                best = (depth, frame)
        if not items:               # "stand", "sit": a verb whose only frame words after it are a particle
            for action, frame in self.frames_of(head.value, learned):
                rest = frame.said_items[1:]
                if len(rest) == 1 and rest[0] in self.particles and len(action.roles) == 1:
                    return Compound(action.name, (actor,))
        manner = _manner(items)
        if manner:                  # "nod your head", "bow down": how an action without arguments is done
            for action, frame in self.frames_of(head.value, learned):
                if len(frame.said_items) == 1 and _match_frame(frame, [], False)[0] is not None \
                        and all(r == "actor" or any(isinstance(i, Slot) and i.role == r for i in frame.items)
                                for r in action.roles):
                    binding = _match_frame(frame, [], False)[0]
                    return Compound(action.name, tuple(actor if r == "actor" else binding[r] for r in action.roles))
        depth, frame = best
        phrase = said(toks, text)
        if frame is None:
            raise NotUnderstoodError(text, f"Sorry, I don't understand '{phrase}': I know no action said that way.",
                                     head.text, head.pos)
        if depth >= len(items):
            said_items = frame.said_items
            wanted = said_items[1 + depth] if 1 + depth < len(said_items) else None
            words = " ".join(_SLOT_WORDS.get(i.type, "something") if isinstance(i, Slot) else i
                             for i in said_items)
            what = (f"{_SLOT_WORDS.get(wanted.type, 'something')}" if isinstance(wanted, Slot) else f"'{wanted}'")
            raise NotUnderstoodError(
                text, f"Sorry, I don't understand '{phrase}': {what} is missing; I know '{words}'.",
                head.text, head.pos)
        bad = items[depth]
        suggestion = self.suggest(bad.text) if bad.type == "NEW" else None
        said_items = frame.said_items
        wanted = said_items[1 + depth] if 1 + depth < len(said_items) else None
        reason = f"Sorry, I don't understand '{bad.text}' in '{phrase}'."
        if bad.type == "NEW" and suggestion is None and isinstance(wanted, Slot):
            reason = _unknown_name(bad, wanted, items[depth + 1] if depth + 1 < len(items) else None, text, phrase)
        raise NotUnderstoodError(text, reason, bad.text, bad.pos, suggestion)

    def reach(self, toks: list[Tok], learned: Learned | None = None) -> int:
        """How many of the items after the verb its best frame reads before it stops (all of them when
        one fits): 0 when no action of the verb fits even how the phrase begins."""
        items = items_with_towards(toks[1:])
        best = 0
        for _, frame in self.frames_of(toks[0].value, learned):
            binding, depth = _match_frame(frame, items, False)
            best = max(best, len(items) if binding is not None else depth)
        return best

    def generic(self, tok: Tok, actor: Term, text: str, learned: Learned | None) -> Compound:
        """'do action 0 with the ball and andy': every argument is said, none is implied."""
        if learned and tok.value in learned.actions and not tok.args:
            action = learned.actions[tok.value]
            return Compound(action.name, tuple(actor if r == "actor" else Var(r) for r in action.roles))
        args = tuple(np_term(a) for a in tok.args)
        if tok.arity is not None and len(args) == tok.arity - 1:
            args = (actor,) + args     # "do the exercise": a known script whose actor goes unsaid
        return Compound(tok.value, args)

    def name(self, toks: list[Tok], text: str, learned: Learned | None = None) -> str:
        """The action a verb phrase names, arguments or not: 'passing', 'picking up', 'doing a squat'."""
        head = toks[0]
        if head.type in ("GENERIC", "GENERICING"):
            return head.value
        words = tuple(t.text for t in toks[1:] if t.type not in NP_TYPES and t.type != "TOWARD")
        for action, frame in self.frames_of(head.value, learned):
            if frame.literals[1:] == words:
                return action.name
        try:
            return self.vp(toks, SELF, text, learned, missing_ok=True).functor
        except NotUnderstoodError:
            raise NotUnderstoodError(text, f"Sorry, I don't understand which action '{said(toks)}' is.",
                                     head.text, head.pos) from None

    # --- states -----------------------------------------------------------------------------------

    def state(self, subject: Term | None, toks: list[Tok], text: str, query: bool = False) -> tuple[Compound, str]:
        """A state said after its subject: (formula, mode) with mode "positive", "negative" or "unneeded".

        In a question the unknown (``what``, ``who``) is a variable: ``subject`` None means the question word
        is the subject, else the first argument left unsaid is.
        """
        i, n = 0, len(toks)
        negated = modal = False
        while i < n:
            t = toks[i]
            if t.type in _NEGATORS or (t.type == "WORD" and t.value == "not"):
                negated = True
            elif t.type == "MODAL" or (t.type == "WORD" and t.value in ("need", "needs")):
                modal = True
            elif not (t.type == "WORD" and t.value in _AUX):
                break
            i += 1
        if query and subject is None and i < n and (toks[i].type in ("YOU", "AGENT", "OBJ")):
            subject = SELF if toks[i].type == "YOU" else np_term(toks[i])
            i += 1
            while i < n and toks[i].type == "WORD" and toks[i].value in _AUX:
                i += 1
        rest = items_with_towards(toks[i:])
        if subject is None:
            subject = Var("x")
        best = (-1, None)
        for pred in self.lexicon.predicates.values():
            for tpl in pred.templates:
                args, depth = self._match_template(pred.types, tpl, subject, rest, query)
                if args is not None:
                    f = Compound(pred.name, tuple(args))
                    if negated and modal:
                        return f, "unneeded"
                    if negated:
                        return Compound("not", (f,)), "negative"
                    return f, "positive"
                if depth > best[0]:
                    best = (depth, tpl)
        phrase = said(toks, text)
        depth, tpl = best
        if not rest:
            raise NotUnderstoodError(text, f"Sorry, I don't understand '{phrase}': what is the state?", None, None)
        bad = rest[min(max(depth, 0), len(rest) - 1)]
        for t in rest:
            if t.type == "NEW":
                bad = t
                break
        suggestion = self.suggest(bad.text) if bad.type == "NEW" else None
        raise NotUnderstoodError(text, f"Sorry, I don't understand '{bad.text}' in '{phrase}'.", bad.text, bad.pos,
                                 suggestion)

    def _match_template(self, types, tpl: Template, subject: Term, rest: list[Tok], query: bool):
        args: list[Term | None] = [None] * len(types)
        args[0] = subject
        k = 0
        for j, it in enumerate(tpl.items):
            if isinstance(it, int):
                if k >= len(rest):
                    if query and args[it] is None and not any(type(a) is Var for a in args):
                        args[it] = Var("x")
                        continue
                    return None, k
                t = rest[k]
                if t.type == "YOU":
                    term = SELF
                    ok = types[it] in ("agent", "thing")
                else:
                    ok = _fits(t, types[it])
                    term = np_term(t) if ok else None
                if not ok:
                    return None, k
                args[it] = term
                k += 1
            elif it in _ARTICLES:           # said, but dropped with the other determiners when heard
                continue
            else:
                if k >= len(rest):
                    return None, k
                t = rest[k]
                if tpl.kind == "verb" and j == 0:
                    forms = (it, self.lexicon.s_form(it), self.lexicon.ing_form(it))
                    if t.text not in forms:
                        return None, k
                elif t.text != it:
                    return None, k
                k += 1
        if k < len(rest) or any(a is None for a in args):
            return None, k
        return args, None

    # --- suggestions ------------------------------------------------------------------------------

    def suggest(self, word: str) -> str | None:
        memo = getattr(self, "_suggested", None)
        if memo is None:
            memo = {}
            object.__setattr__(self, "_suggested", memo)
        if word not in memo:                 # a refusal's suggestion is asked for again and again: once a word
            vocab = self._vocabulary()
            close = difflib.get_close_matches(word, vocab, n=1, cutoff=0.8)
            memo[word] = close[0] if close else None
        return memo[word]

    def _vocabulary(self) -> list[str]:
        cached = getattr(self, "_vocab", None)
        if cached is None:
            lex = self.lexicon
            words = set(lex.words) | set(lex.verb_forms)
            words |= {" ".join(w) for w in lex.constant_phrases}
            cached = sorted(w for w in words if len(w) > 2)
            object.__setattr__(self, "_vocab", cached)
        return cached
