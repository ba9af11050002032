"""Understanding: an utterance and its speaker become one canonical goal predicate.

Three stages, each small: :mod:`.tokens` turns the words into categories (names joined, pronouns resolved),
the LALR grammar ``grammars/utterance.lark`` (built once, conflict-free) finds the sentence's structure —
which clause is the target, which the operation and which the location — and :mod:`.frames` reads each
verb phrase and state by the lexicon. The result is the goal vocabulary the goal manager reads
(``pass(self,brad,knife)``, ``modifyAction(...)``, ``describeAction(self,G)``, ...).

Whatever is not understood raises :class:`NotUnderstoodError` ("Sorry, I don't understand ...") naming the
word where understanding stopped and, when one is close, what might have been meant. The
:class:`DialogueContext` (the object last mentioned, the last failure, the phrases learned) changes only
when an utterance is understood.
"""

from __future__ import annotations

import copy
import re
from dataclasses import dataclass, field
from typing import Callable, Iterable

import lark
from lark import Token, Tree
from lark.lexer import Lexer
from lark.visitors import Interpreter

from minidiarc.agent.errors import NotUnderstoodError
from minidiarc.agent.modification import (ConditionLocation, Insert, Modification, Remove, Replace,
                                          StepLocation)
from minidiarc.agent.script import ActionScript
from minidiarc.agent import vocabulary as V
from minidiarc.agent.terms import NAME_RE, Compound, Const, Term, Var, is_negation, load_grammar, substitute
from minidiarc.agent.vocabulary import SELF

from . import hints
from .frames import Matcher, items_with_towards, said
from .lexicon import (Action, Frame, Learned, Lexicon, Slot, bare_of, name_words, normalise_phrase,
                      shipped_lexicon, words_name)
from .tokens import AUX_WORDS, NP_TYPES, Tok, Tokenizer, np_term, spans_of

AGAIN = "doAgain"
"""The meaning of the phrases that ask for the last order again ("do it again", "once more")."""

ScriptLookup = Callable[[str], "ActionScript | None"]


@dataclass
class DialogueContext:
    """What understanding remembers between utterances of one dialogue.

    ``scripts`` (optional) looks a script up by name; with it, "at the start" becomes "before the first
    step", and "do action 0 with ..." knows how many arguments action 0 takes.
    """
    last_object: Term | None = None
    last_agent: Term | None = None
    last_failure: Compound | None = None
    learned: Learned = field(default_factory=Learned)
    scripts: ScriptLookup | None = None
    guesses: dict[str, Action] = field(default_factory=dict)
    """How actions nobody taught were said ("show me the knife"), to say that the robot does not know them."""
    session: dict = field(default_factory=dict)
    """What the goal manager said was open for this speaker at the last turn (lessons, differences)."""
    differences: tuple[Compound, Compound] | None = None
    """(new, base) while the differences of "new is like base" are asked for: a change said alone is to new."""
    last_part: Term | None = None
    """The body part mentioned last: "it" after a verb that moves only body parts ("lower it")."""
    last_order: Compound | None = None
    """The last action asked for: what "do it again" asks for, and the task a correction is of."""
    proposal: tuple[Compound, ...] | None = None
    """What the robot proposed and asked about (a reading it had to guess): done on "yes", dropped on "no"
    or anything else."""

    def note_failure(self, justification: Compound) -> None:
        """The goal manager's last justification, for "why?"."""
        self.last_failure = justification

    def arity(self, name: str) -> int | None:
        if name in self.learned.actions:
            return len(self.learned.actions[name].roles)
        if self.scripts is not None:
            s = self.scripts(name)
            if s is not None:
                return len(s.params)
        return None


class _ListLexer(Lexer):
    """Hands lark the tokens :class:`Tokenizer` made (the grammar's terminals are word categories)."""

    def __init__(self, lexer_conf):
        pass

    def lex(self, data):
        yield from data


_PARSER = lark.Lark(load_grammar("utterance.lark"), parser="lalr", lexer=_ListLexer, strict=True)


class _SyntaxError(Exception):
    """Where the parse stopped: the index of the token not expected (None: the utterance ended too
    early), the terminals the parser expected there, and lark's error (for its ``match_examples``)."""

    def __init__(self, index: int | None, expected, error: lark.exceptions.UnexpectedInput):
        self.index, self.expected, self.error = index, expected, error


def _stream(toks: list[Tok]) -> list[Token]:
    return [Token(t.type, t.text, start_pos=i) for i, t in enumerate(toks)]


def _lark_parse(toks: list[Tok]) -> Tree:
    """lark's LALR parse of ``toks`` (its public API), with the :class:`Tok` as the tree's leaves."""
    try:
        tree = _PARSER.parse(_stream(toks))
    except lark.exceptions.UnexpectedToken as e:
        raise _SyntaxError(None if e.token.type == "$END" else e.token.start_pos, e.expected, e) from None
    except lark.exceptions.UnexpectedEOF as e:
        raise _SyntaxError(None, e.expected, e) from None
    for t in tree.iter_subtrees():
        t.children = [toks[c.start_pos] if isinstance(c, Token) else c for c in t.children]
    return tree


class Understander:
    """Utterance + speaker + context -> goal predicate. Build once; ``understand`` is cheap."""

    def __init__(self, lexicon: Lexicon | None = None):
        self.lexicon = lexicon or shipped_lexicon()
        self.tokenizer = Tokenizer(self.lexicon)
        self.matcher = Matcher(self.lexicon)
        self._longest_phrase = max((len(k.split()) for k in self.lexicon.phrases), default=0)
        self._examples_stopped: dict[str, lark.exceptions.UnexpectedInput] = {}

    def with_constants(self, lexicon: Lexicon, names: Iterable[str]) -> "Understander":
        """This understander for ``lexicon``: its own lexicon with the constants ``names`` added (a
        person met), made without reading the whole lexicon again."""
        out = copy.copy(self)
        out.lexicon, out.tokenizer = lexicon, self.tokenizer.with_constants(lexicon, names)
        out.matcher = Matcher(lexicon)
        said = {w for name in names for ph in lexicon.constants[name][1] for w in ph.split()}
        out._examples_stopped = {text: e for text, e in self._examples_stopped.items()
                                 if said.isdisjoint(text.lower().split())}
        return out

    def understand(self, text: str, speaker: str = "brad", context: DialogueContext | None = None) -> Compound:
        try:
            return self._understand(text, speaker, context)
        except NotUnderstoodError as e:
            raise _bounded(e) from None

    def _understand(self, text: str, speaker: str, context: DialogueContext | None) -> Compound:
        if not isinstance(text, str):
            raise NotUnderstoodError(repr(text), "Sorry, I don't understand: that is not something said.")
        ctx = context if context is not None else DialogueContext()
        spans = spans_of(text)
        words = [w for w, _, _ in spans if w not in ("please", ",")]
        fixed = (self._phrase(spans) or _stopped_doing(words) or _trust_question(words, self.lexicon)
                 or _part_question(words, self.lexicon))
        if fixed is not None and fixed.functor == AGAIN:
            if ctx.last_order is None:
                raise NotUnderstoodError(text, f"Sorry, I don't understand '{' '.join(words)}': you have not asked "
                                               f"me to do anything yet that I could do again.")
            return ctx.last_order
        if fixed is not None:
            return fixed
        toks, last_object, last_agent, last_part = self.tokenizer.tokenize(
            text, speaker, last_object=ctx.last_object, last_agent=ctx.last_agent, last_part=ctx.last_part,
            learned=ctx.learned, arity=ctx.arity, spans=spans)
        if not toks:
            raise NotUnderstoodError(text, "Sorry, I didn't hear anything I could understand.")
        if len(toks) > MAX_TOKENS:
            raise NotUnderstoodError(text, f"Sorry, I don't understand: what begins '{said(toks[:6], text)}' is too "
                                           f"long for one instruction; say it in shorter sentences.",
                                     toks[MAX_TOKENS].text, toks[MAX_TOKENS].pos)
        reading = _Reading(self, text, toks, ctx, speaker)
        try:
            tree = _lark_parse(toks)
        except _SyntaxError as e:
            goal = self._unknown_action(reading)
            if goal is None:
                raise self._syntax_error(text, toks, e) from None
        else:
            goal = reading.start(tree)
        # only now, when everything was understood, does the context change
        ctx.last_object, ctx.last_agent, ctx.last_part = last_object, last_agent, last_part
        for action in reading.learned:
            ctx.learned.add(action)
        for action in reading.guessed:
            ctx.guesses.setdefault(action.name, action)
        if goal.functor not in V.SPECIAL_GOALS and goal.functor not in self.lexicon.predicates \
                and not is_negation(goal):
            ctx.last_order = goal
        return goal

    def _unknown_action(self, reading: "_Reading") -> Compound | None:
        """An order with a known word that is no action of the robot's ("show me the knife"): the goal it
        would be, for the robot to say it does not know how; its phrasing is kept in the context's
        ``guesses`` for saying so. A verb never heard ("walk forward") is refused, named, with what the
        robot would have to be taught (:meth:`_never_heard`). None when the utterance is not of that shape."""
        toks = reading.toks
        first = toks[0]
        new = first.type == "NEW"
        if new and (not first.text.isalpha() or self.matcher.suggest(first.text) is not None):
            return None                     # no word, or a slip of a known one ("rasie"): said as such
        if not new and (first.type != "WORD" or first.value in AUX_WORDS or first.text in self.lexicon.predicates):
            return None
        if not _order_items(toks[1:]) or len([t for t in toks if t.type == "WORD"]) > 3:
            return None
        try:
            action, goal = reading.new_action(toks)
        except NotUnderstoodError:
            return None
        if new:
            raise self._never_heard(reading, action, goal)
        reading.ctx.guesses[action.name] = action
        return goal

    def _never_heard(self, reading: "_Reading", action: Action, goal: Compound) -> NotUnderstoodError:
        """"walk forward": the word is not understood, but it is said what it would take to be taught it;
        a lone word may be no verb at all ("blorp"), so that is said conditionally."""
        first, text = reading.toks[0], reading.text
        # the words as said, from the verb to the last one understood ("fetch the knife"), the verb as
        # heard: "Walk forward." began a sentence
        last = reading.toks[-1]
        teach = first.text + (text[first.end:last.end] if 0 <= first.end <= last.end <= len(text)
                              else "".join(" " + t.text for t in reading.toks[1:]))
        if len(reading.toks) == 1:
            reason = (f"Sorry, I don't understand the word '{first.text}'; if it is something to do, you can teach "
                      f"me: say 'I will teach you how to {teach}'.")
        else:
            from .lexicon import action_entry
            from .voice import robot_voice
            voice = robot_voice(reading.speaker, self.lexicon.extended(actions={action.name: action_entry(action)}))
            reason = (f"Sorry, I don't understand the word '{first.text}': I do not know how to {voice.vp(goal)}. "
                      f"You can teach me: say 'I will teach you how to {teach}'.")
        return NotUnderstoodError(text, reason, first.text, first.pos)

    def _phrase(self, spans: list[tuple[str, int, int]]) -> Compound | None:
        """The fixed meaning of a whole utterance ("why", "undo that"), from its words (``spans_of``), or
        None. Each word is at least one word of the normalised key, so an utterance with more words than
        the longest fixed phrase is none of them, and no key is made for it."""
        said = [w for w, _, _ in spans if w not in ("please", ",")]
        if 2 <= len(said) <= self._longest_phrase + 1 and said[-1] not in self.lexicon.verb_forms:  # "hello dempster"
            social = self.lexicon.phrases.get(normalise_phrase(" ".join(said[:-1])))
            if social is not None and social.functor in (V.GREET, V.THANK, V.TRUSTS):
                return social
        whole = [w for w in said if w != ","]
        if len(whole) <= self._longest_phrase:        # "let us stop" is a phrase before "let us" is a filler
            fixed = self.lexicon.phrases.get(normalise_phrase(" ".join(whole)))
            if fixed is not None:
                return fixed
        words = [w for w, _, _ in self.tokenizer.strip_fillers([s for s in spans if s[0] != "please"])
                 if w != ","]
        if len(words) > self._longest_phrase:
            return None
        return self.lexicon.phrases.get(normalise_phrase(" ".join(words)))

    def _syntax_error(self, text: str, toks: list[Tok], e: _SyntaxError) -> NotUnderstoodError:
        """Where the parse stopped (``e.index`` None: the utterance ended too early), with the hint of the
        labelled examples that stop the parser the same way."""
        new = next((t for t in toks if t.type == "NEW"), None)
        index = len(toks) if e.index is None else e.index
        if new is not None and toks.index(new) <= index:
            return NotUnderstoodError(text, f"Sorry, I don't understand the word '{new.text}'.", new.text, new.pos,
                                      self.matcher.suggest(new.text))
        found = hints.hint(e.error.match_examples(self._parse_example, hints.examples()))
        advice = f"; {found.advice}" if found is not None else ""
        if e.index is None:
            return NotUnderstoodError(text, f"Sorry, I don't understand: '{said(toks, text)}' stops too early"
                                            f"{advice}.", None, len(text))
        before = said(toks[max(0, index - 4):index], text)
        bad = toks[index]
        where = f" after '{before}'" if before else " at the start"
        return NotUnderstoodError(text, f"Sorry, I don't understand '{bad.text}'{where}{advice}.", bad.text, bad.pos)

    def _parse_example(self, text: str) -> Tree:
        """A hint's example parsed the way an utterance is (for lark's ``match_examples``). Every refusal
        compares its error with every example's, and the examples never change: where each one stops
        the parser (with the terminals it accepts there, which lark computes on first use) is kept."""
        stopped = self._examples_stopped.get(text)
        if stopped is not None:
            raise stopped.with_traceback(None)
        toks = self.tokenizer.tokenize(text, "brad", last_object=Const("knife"), last_agent=Const("andy"))[0]
        try:
            return _PARSER.parse(_stream(toks))
        except lark.exceptions.UnexpectedInput as e:
            self._examples_stopped[text] = e
            raise


MAX_TOKENS = 200
"""The most words (after fillers and names are read) one utterance is parsed with: a person's instruction is
far shorter, and refusing a longer one at once keeps understanding fast whatever is pasted in."""

MAX_REASON = 400
"""The longest reply to an utterance not understood: the words quoted from a very long utterance are
shortened (its start and end kept), so the reply never echoes the whole of what was said."""
_QUOTE_KEEP = 28
_BREAKS = re.compile(r"\s*[\r\n\t\v\f]+\s*")


def _bounded(e: NotUnderstoodError) -> NotUnderstoodError:
    """The refusal said on one line (what is quoted of a pasted text keeps no line breaks) and briefly."""
    if len(e.reason) <= MAX_REASON and not _BREAKS.search(e.reason):
        return e
    reason = _BREAKS.sub(" ", e.reason)
    if len(reason) <= MAX_REASON:
        return NotUnderstoodError(e.text, reason, e.word, e.position, e.suggestion)
    reason = re.sub(r"'([^']{%d,})'" % (2 * _QUOTE_KEEP + 6),
                    lambda m: f"'{m.group(1)[:_QUOTE_KEEP]} ... {m.group(1)[-_QUOTE_KEEP:]}'", reason)
    if len(reason) > MAX_REASON:
        reason = reason[:MAX_REASON - 4] + " ..."
    return NotUnderstoodError(e.text, reason, e.word, e.position, e.suggestion)


def _order_items(toks: list[Tok]) -> bool:
    """Whether the words after an unknown verb can be an order's: noun phrases and plain words, no
    auxiliary ("walk to the table"; "my name is brad" is no order)."""
    return all(t.type in NP_TYPES or t.type in ("TOWARD", "TO") or (t.type == "WORD" and t.value not in AUX_WORDS)
               for t in toks)


def _name_words(items: list) -> list[str]:
    """The words that name a new action: the verb and the words before its first noun phrase ("present
    the ball to andy" is present, "hand over the cup to me" handOver, "dance with shafer" dance)."""
    out = []
    for k, i in enumerate(items):
        if isinstance(i, Slot) or (i == "with" and k + 1 < len(items) and isinstance(items[k + 1], Slot)):
            break
        out.append(i)
    return out


# --- reading the parse tree -------------------------------------------------------------------------

@dataclass(frozen=True)
class _Loc:
    kind: str                       # after, before, start, end
    anchor: Compound | None = None


_CONDITION_KIND = {"pre": "pre", "operating": "operating", "post": "post", "failure": "failure"}


def _trust_question(words: list[str], lexicon: Lexicon) -> Compound | None:
    """"Do you trust Andy?", "who do you trust?" (or believe): trusts(self,andy), trusts(self,?x). ``words``:
    the utterance's words without "please" and commas."""
    if len(words) == 5 and lexicon.type_of(words[-1]) == "agent":
        words = words[:-1]                      # "who do you trust, shafer?": said to shafer
    if words[:1] in (["who"], ["whom"]) and words[1:] in (["do", "you", "trust"], ["do", "you", "believe"]):
        return Compound(V.TRUSTS, (SELF, Var("x")))
    if len(words) == 4 and words[:2] == ["do", "you"] and words[2] in ("trust", "believe"):
        who = words[3]
        if who == "me":
            return Compound(V.TRUSTS, (SELF,))
        if lexicon.type_of(who) == "agent" and who != "self":
            return Compound(V.TRUSTS, (SELF, Const(who)))
    return None


_PART_UP = {"up": True, "raised": True, "lifted": True, "down": False, "lowered": False}


def _part_question(words: list[str], lexicon: Lexicon) -> Compound | None:
    """"Are your arms up?", "is your right arm raised?", "are your hands down?": whether the robot's body
    part is raised (the body part is the subject, so the lexicon's "have {1} up" does not read it)."""
    words = [w for w in words if w != "still"]
    if len(words) < 4 or words[0] not in ("are", "is") or words[1] != "your" or words[-1] not in _PART_UP:
        return None
    part = lexicon.constant_phrases.get(tuple(words[2:-1]))
    if part is None or lexicon.type_of(part) != "bodypart":
        return None
    raised = Compound("raised", (SELF, Const(part)))
    return Compound("queryState", (SELF, raised if _PART_UP[words[-1]] else Compound("not", (raised,))))


def _stopped_doing(words: list[str]) -> Compound | None:
    """"Stop waving", "stop moving your arms", "please stop raising it": what the robot is doing stops,
    whatever it is called (the gerund of a verb, known or not)."""
    words = [w for w in words if w != "now"]
    if 2 <= len(words) <= 4 and words[0] == "stop" and len(words[1]) > 4 and words[1].endswith("ing") \
            and words[1].isalpha():
        return Compound(V.CANCEL, (SELF,))
    return None


class _Reading(Interpreter):
    """One utterance's parse tree turned into its goal predicate: a method per alternative of the start
    rule, visited top-down (the context decides how a clause reads, so no bottom-up transformer)."""

    def __init__(self, u: Understander, text: str, toks: list[Tok], ctx: DialogueContext, speaker: str):
        self.u, self.text, self.toks, self.ctx, self.speaker = u, text, toks, ctx, speaker
        self.learned: list[Action] = []
        self.guessed: list[Action] = []

    # helpers --------------------------------------------------------------------------------------

    @staticmethod
    def trees(tree: Tree) -> list[Tree]:
        return [c for c in tree.children if isinstance(c, Tree)]

    @staticmethod
    def tokens(tree: Tree) -> list[Tok]:
        return [c for c in tree.children if isinstance(c, Tok)]

    def sub(self, tree: Tree, data: str) -> Tree | None:
        for c in tree.children:
            if isinstance(c, Tree) and c.data == data:
                return c
        return None

    def fail(self, reason: str, tok: Tok | None = None) -> NotUnderstoodError:
        return NotUnderstoodError(self.text, reason, tok.text if tok else None, tok.pos if tok else None)

    # verb phrases, steps, clauses -----------------------------------------------------------------

    def vp_toks(self, tree: Tree) -> list[Tok]:
        out = []
        for c in tree.children:
            if isinstance(c, Tok):
                out.append(c)
            else:                                   # item
                out.append(c.children[0])
        return out

    def goal(self, vp_tree: Tree, actor: Term, missing_ok: bool = False) -> Compound:
        return self.u.matcher.vp(self.vp_toks(vp_tree), actor, self.text, self.ctx.learned, missing_ok)

    def step(self, tree: Tree, missing_ok: bool = False) -> Compound:
        """step_self / step_caused / step_ing: an order."""
        if tree.data == "step_caused":
            agent = self.tokens(tree)[1]
            return self.goal(self.trees(tree)[0], np_term(agent), missing_ok)
        return self.goal(self.trees(tree)[0], SELF, missing_ok)

    def clause(self, tree: Tree) -> Compound:
        if tree.data in ("clause_agent", "clause_i"):
            agent = self.tokens(tree)[0]
            return self.goal(self.trees(tree)[0], np_term(agent))
        return self.goal(self.trees(tree)[0], SELF)

    def name(self, tree: Tree) -> str:
        inner = self.trees(tree)[0]
        return self.u.matcher.name(self.vp_toks(inner), self.text, self.ctx.learned)

    # the start ------------------------------------------------------------------------------------

    def start(self, tree: Tree) -> Compound:
        """The start rule's alternative, read by the method of its name (lark's ``Interpreter.visit``)."""
        return self.visit(tree.children[0])

    def person_step(self, node: Tree) -> Compound:
        """"I will grab it": a step the speaker does (in a lesson, a step of the skill taught)."""
        words = [t for t in self.tokens(node) if t.type == "WORD"]
        if words and words[0].value not in ("will", "can", "shall", "then", "now", "also", "must", "should"):
            raise self.fail(f"Sorry, I don't understand '{words[0].text}' in '{said(self.toks, self.text)}'.", words[0])
        return self.goal(self.trees(node)[0], Const(self.speaker))

    def you_step(self, node: Tree) -> Compound:
        """"(first) you raise your arms", "then you should stand up": an order said as what the robot does."""
        return self.goal(next(t for t in self.trees(node) if t.data == "vp"), SELF)

    def together(self, node: Tree) -> Compound:
        """"at the same time, raise your arms and shafer raise your arms": together(S1,...,Sn)."""
        parts = []
        for t in self.trees(node):
            if t.data == "tpart_agent":
                parts.append(self.goal(self.trees(t)[0], np_term(self.tokens(t)[0])))
            elif t.data == "tpart":
                parts.append(self.step(self.trees(t)[0]))
        return Compound(V.TOGETHER, tuple(parts))

    def condition_after(self, node: Tree) -> Compound:
        return self.condition(node)               # the state said first reads the same

    def cond_add(self, node: Tree) -> Compound:
        return self.cond_top(node)

    def cond_del(self, node: Tree) -> Compound:
        return self.cond_top(node)

    def instruction(self, node: Tree) -> Compound:
        """An order; or, while the differences of "X is like Y" are asked for, a change to X."""
        tree = self.trees(node)[0]
        said_how = [t for t in self.trees(tree) if t.data in ("ins_top",) or t.data.startswith("loc_")]
        if tree.data == "ins" and self.ctx.differences is None and self.ctx.session.get("learning") \
                and all(t.data in ("loc_start", "loc_end") for t in said_how):
            said_how = []                      # in a lesson, "raise your arms first" is the next step
        if tree.data == "ins" and not said_how and (self.ctx.differences is None or self.sub(tree, "seq") is None):
            step = next(t for t in self.trees(tree) if t.data in ("step_self", "step_caused"))
            try:
                return self.step(step)
            except NotUnderstoodError:
                goal = self.other_sense(step) if self.sub(tree, "seq") is None else None
                if goal is None:
                    raise
                return goal
        if self.ctx.differences is not None:
            new, base = self.ctx.differences
            seq = self.sub(tree, "seq")
            loc = None
            if seq is not None:                # "first, locate me": at the start of the new script
                loc = _Loc("start" if self.tokens(seq)[0].type == "START_LOC" else "end")
            return self.instr(new, tree, loc, base=None, where=base)
        raise self.fail(f"Sorry, I don't understand which action '{said(self.toks, self.text)}' changes; which "
                        f"action do you mean? Say 'when you ...'.")

    def other_sense(self, step: Tree) -> Compound | None:
        """A known verb said the way none of its actions is, from its first word on ("turn right", when
        "turn" is only said of tipping a thing over): an action the robot does not know, as for a verb
        never heard. None when some action of the verb reads part of it (a real mistake, said as such) or
        when the new action would take the name of one the robot has."""
        if step.data != "step_self":
            return None
        toks = self.vp_toks(self.trees(step)[0])
        if toks[0].type != "VERB" or len(toks) < 2 or not _order_items(toks[1:]):
            return None
        if self.u.matcher.reach(toks, self.ctx.learned) > 0:
            return None
        try:
            action, goal = self.new_action(toks)
        except NotUnderstoodError:
            return None
        if action.name in self.u.lexicon.actions or action.name in self.ctx.learned.actions:
            return None
        self.guessed.append(action)
        return goal

    # teaching over several turns, and questions about what the robot knows ---------------------------

    def teach(self, node: Tree) -> Compound:
        return Compound(V.BEGIN_LEARNING, (SELF, self.head(self.trees(node)[0])))

    def taught(self, node: Tree) -> Compound:
        return Compound(V.END_LEARNING, (SELF, self.head(self.trees(node)[0])))

    def knowhow(self, node: Tree) -> Compound:
        goal = self.head(self.trees(node)[0], learn=False)
        return Compound(V.KNOWS_HOW, (SELF, goal))

    def forget(self, node: Tree) -> Compound:
        goal = self.head(self.trees(node)[0], learn=False)
        return Compound(V.FORGET, (SELF, Const(goal.functor)))

    # a condition said the other way round ---------------------------------------------------------

    def cond_top(self, node: Tree) -> Compound:
        """"add pre condition sees the knife to pick up the knife": the state, then TO or FROM and the
        action (the last such split that reads as an action); without the action, the differences'."""
        kind = next(t.value for t in self.tokens(node) if t.type == "CONDKIND")
        items = [c.children[0] if isinstance(c.children[0], Tok) else c.children[0].children[0]
                 for c in self.trees(node)]
        target = state_items = None
        for k in range(len(items) - 2, 0, -1):
            if items[k].type in ("TO", "FROM") and items[k + 1].type in ("VERB", "GENERIC"):
                try:
                    target = self.u.matcher.vp(items[k + 1:], SELF, self.text, self.ctx.learned)
                except NotUnderstoodError:
                    continue
                state_items = items[:k]
                break
        if target is None:
            if self.ctx.differences is None:
                raise self.fail(f"Sorry, I don't understand which action '{said(self.toks, self.text)}' changes; "
                                f"say which, for example 'add pre condition you see the knife to pick up the "
                                f"knife'.")
            target, state_items = self.ctx.differences[0], items
        f = self.free_state(state_items)
        op = Insert(f) if node.data == "cond_add" else Remove(f)
        return Modification(target, op, ConditionLocation(kind)).to_term()

    def free_state(self, items: list[Tok]) -> Compound:
        """A state with or without its subject: "you see the knife", "sees the knife", "holding it"."""
        subject: Term = SELF
        rest = items
        if items and items[0].type in ("YOU", "I") or (len(items) > 1 and items[0].type in ("AGENT", "OBJ", "BODY")
                                                      and items[1].type not in NP_TYPES):
            first = items[0]
            subject = SELF if first.type == "YOU" else (Const(self.speaker) if first.type == "I" else np_term(first))
            rest = items[1:]
        f, _ = self.u.matcher.state(subject, rest, self.text)
        return f

    def describe(self, node: Tree) -> Compound:
        return Compound("describeAction", (SELF, self.step(self.trees(node)[0], missing_ok=True)))

    def undo_to(self, node: Tree) -> Compound:
        return Compound("undo", (SELF, Const(self.name(node))))

    def use_old(self, node: Tree) -> Compound:
        return Compound("useOldVersion", (SELF, Const(self.name(node))))

    # questions ------------------------------------------------------------------------------------

    def query_wh(self, node: Tree) -> Compound:
        items = [s.children[0] for s in self.trees(node)]
        f, _ = self.u.matcher.state(None, items, self.text, query=True)
        return Compound("queryState", (SELF, f))

    def query_where(self, node: Tree) -> Compound:
        """"where is the knife?", "do you know where the knife is?" (the verb said last), "where is Andy?",
        "where am I?", "where are you?"."""
        obj, *rest = [t for t in node.children if isinstance(t, Tok)][1:]
        if rest and rest[0].value not in ("is", "are", "am"):
            raise self.fail(f"Sorry, I don't understand '{rest[0].text}' after '{said(self.toks[:-1], self.text)}'.")
        what = SELF if obj.type == "YOU" else Const(self.speaker) if obj.type == "I" else obj.value
        return Compound(V.WHERE, (SELF, what))

    def query_yn(self, node: Tree) -> Compound:
        state = self.trees(node)[0]
        if not any(t.data == "sitem" for t in self.trees(state)):     # "are you?", "is the knife?"
            raise self.fail(f"Sorry, I don't understand '{said(self.toks, self.text)}': what is the state? "
                            f"Ask, for example, 'are you holding the knife?'")
        f, _ = self.state(state)
        return Compound("queryState", (SELF, f))

    # state goals ----------------------------------------------------------------------------------

    def state_goal(self, node: Tree) -> Compound:
        """The state itself is the goal (``holding(brad,knife)``); the goal manager plans for it."""
        kind = node.data
        if kind == "goal_want_object":                       # "I want the knife": me holding it
            return Compound("holding", (Const(self.speaker), np_term(self.tokens(node)[-1])))
        if kind in ("goal_want", "goal_want_to"):
            subj = self.sub(node, "subject")
            subject = np_term(subj.children[0]) if subj is not None else Const(self.speaker)
            items = [t.children[0] for t in self.trees(node) if t.data == "sitem"]
            f, mode = self.u.matcher.state(subject, items, self.text)
        else:
            state = self.trees(node)[0]
            said_items = [t.children[0] for t in self.trees(state) if t.data == "sitem"]
            f, mode = self.state(state)
            if kind == "goal_forget_that":           # "forget that the knife is on the table"
                return Compound(V.TOLD, (SELF, f.args[0] if is_negation(f) else Compound("not", (f,))))
            if kind == "goal_should" and not any(t.type == "MODAL" for t in said_items) and mode != "unneeded":
                return Compound(V.TOLD, (SELF, f))   # "the knife is on the table": a fact told
        if mode == "unneeded":
            raise self.fail(f"Sorry, I don't understand '{said(self.toks, self.text)}': what should be true?")
        return f

    goal_make_sure = goal_should = goal_want = goal_want_object = goal_want_to = goal_forget_that = state_goal

    # states ---------------------------------------------------------------------------------------

    def state(self, tree: Tree) -> tuple[Compound, str]:
        """state_you / state / state_body: (formula, mode)."""
        subj_tree = self.sub(tree, "subject")
        if subj_tree is not None:
            subject = np_term(subj_tree.children[0])
        elif tree.data == "state_i":
            subject = Const(self.speaker)
        else:
            subject = SELF
        items = [s.children[0] for s in self.trees(tree) if s.data in ("sitem", "bitem")]
        return self.u.matcher.state(subject, items, self.text)

    def cstate(self, tree: Tree):
        """The operation a condition instruction asks for."""
        states = [t for t in self.trees(tree) if t.data in ("state", "state_you", "state_i")]
        if tree.data == "say_state":
            f, mode = self.state(states[0])
            return Remove(f) if mode == "unneeded" else Insert(f)
        if tree.data == "unassume":
            f, _ = self.state(states[0])
            return Remove(f)
        new, _ = self.state(states[0])
        old_tree = next(t for t in self.trees(tree) if t is not states[0])
        if old_tree.data == "bare_state":
            subject = self.state_subject(states[0])
            items = [s.children[0] for s in self.trees(old_tree)]
            old, _ = self.u.matcher.state(subject, items, self.text)
        else:
            old, _ = self.state(old_tree)
        return Replace(new, old)

    def state_subject(self, tree: Tree) -> Term:
        subj_tree = self.sub(tree, "subject")
        if subj_tree is not None:
            return np_term(subj_tree.children[0])
        return Const(self.speaker) if tree.data == "state_i" else SELF

    # teaching -------------------------------------------------------------------------------------

    def learn(self, node: Tree) -> Compound:
        head = self.sub(node, "head_vp") or self.sub(node, "head_generic") or self.sub(node, "head_new")
        goal = self.head(head)
        steps = [self.step(self.trees(ls)[-1]) for ls in self.trees(node) if ls.data == "lstep"]
        return Compound("learnAction", (SELF, goal, Compound("steps", tuple(steps))))

    def head(self, head: Tree, learn: bool = True) -> Compound:
        """The action a teaching names; a word nobody taught becomes a new action (kept in the context
        when ``learn`` and the utterance is understood)."""
        toks = self.vp_toks(head)
        if head.data == "head_vp":
            try:
                return self.u.matcher.vp(toks, SELF, self.text, self.ctx.learned)
            except NotUnderstoodError:
                pass
        if head.data == "head_generic" and not toks[0].args:
            name = toks[0].value
            action = Action(name, ("actor",), ("agent",), (Frame(name, ("do", *name_words(name)), 0),),
                            " ".join(["do", *name_words(name)]))
            goal = Compound(name, (SELF,))
        else:
            action, goal = self.new_action(toks, generic=head.data == "head_generic")
        (self.learned if learn else self.guessed).append(action)
        return goal

    def new_action(self, toks: list[Tok], generic: bool = False) -> tuple[Action, Compound]:
        """An action nobody taught, from how it is said: its words name it, and each noun phrase is a
        parameter (an agent the recipient, an object the object ...): "serve me the plate" is
        ``serve {recipient} {object}``, ``serve(self,brad,plate)``."""
        first = toks[0]
        lead = first.value if first.type == "VERB" else first.text
        if first.type != "VERB" and lead.endswith("ing") and lead.isalpha():
            from .wordforms import verb_lemma   # "bending is like squatting": the new verb is "bend"
            lead = verb_lemma(lead)
        words, items, args, roles = [lead], [lead], [SELF], ["actor"]
        counts: dict[str, int] = {}
        for t in (toks[0].args if generic else items_with_towards(toks[1:])):
            if t.type in NP_TYPES or t.type == "TOWARDX":
                typ = {"AGENT": "agent", "OBJ": "object", "DIR": "direction", "BODY": "bodypart"}.get(t.type,
                                                                                                   "direction")
                role = {"agent": "recipient", "object": "object", "direction": "direction",
                        "bodypart": "bodypart"}[typ]
                counts[role] = counts.get(role, 0) + 1
                if counts[role] > 1:
                    role = f"{role}{counts[role]}"
                items.append(Slot(role, typ))
                roles.append(role)
                args.append(np_term(t))
            elif t.type != "TOWARD":
                words.append(t.text)
                items.append(t.text)
        name = toks[0].value if generic else words_name(_name_words(items))
        if not NAME_RE.match(name) or name in V.SPECIAL_GOALS:
            raise self.fail(f"Sorry, I cannot use '{' '.join(words)}' as the name of an action.", first)
        frame = Frame(name, tuple(items), 0)
        types = tuple(s.type if isinstance(s, Slot) else "agent" for s in
                      [Slot("actor", "agent")] + [i for i in items if isinstance(i, Slot)])
        return Action(name, tuple(roles), types, (frame,), bare_of(items)), \
            Compound(name, tuple(args))
    # modifying steps ------------------------------------------------------------------------------

    def modify_when(self, node: Tree) -> Compound:
        target = self.clause(self.sub_clause(node))
        return self.instr(target, self.trees(node)[1], None, base=None)

    def modify_when_loc(self, node: Tree) -> Compound:
        trees = self.trees(node)
        target = self.clause(trees[0])
        return self.instr(target, trees[2], self.loc(trees[1]), base=None)

    def modify_after(self, node: Tree) -> Compound:
        trees = self.trees(node)
        target = self.clause(trees[1])
        return self.instr(target, trees[0], None, base=None)

    def modify_when_state(self, node: Tree) -> Compound:
        """"when you hand me the knife, you must be holding it": a pre-condition of the step."""
        trees = self.trees(node)
        target = self.clause(trees[0])
        said_state = trees[1]
        if said_state.data == "state_must":
            items = [c if isinstance(c, Tok) else c.children[0] for c in said_state.children[1:]]
            f, mode = self.u.matcher.state(SELF, items, self.text)
        else:
            f, mode = self.state(self.trees(said_state)[0])
        op = Remove(f) if mode == "unneeded" else Insert(f)
        return Modification(target, op, ConditionLocation("pre")).to_term()

    def sub_clause(self, node: Tree) -> Tree:
        return self.trees(node)[0]

    def loc(self, tree: Tree) -> _Loc:
        if tree.data == "loc_after":
            return _Loc("after", self.clause(self.trees(tree)[0]))
        if tree.data == "loc_before":
            return _Loc("before", self.clause(self.trees(tree)[0]))
        return _Loc("start" if tree.data == "loc_start" else "end")

    def instr(self, target: Compound, tree: Tree, loc: _Loc | None, base: Compound | None,
              where: Compound | None = None) -> Compound:
        """ins / rem / rep_with / rep_instead / rep_instead_first under ``target``; ``where`` is the stored
        script whose first step "at the start" means, when not the target's (a new one not stored yet)."""
        steps = [t for t in self.trees(tree) if t.data in ("step_self", "step_caused", "step_ing")]
        locs = [t for t in self.trees(tree) if t.data.startswith("loc_")]
        if locs:
            loc = self.loc(locs[0])
        kind = tree.data
        if kind in ("ins", "like_insert", "like_insert_loc"):
            op = Insert(self.step(steps[0]))
        elif kind in ("rem", "like_without"):
            op = Remove(self.step(steps[0]))
        elif kind in ("rep_with", "like_replace"):
            op = Replace(self.step(steps[1]), self.step(steps[0]))
        elif kind in ("rep_instead", "like_instead"):
            op = Replace(self.step(steps[0]), self.step(steps[1]))
        elif kind in ("rep_ellipsis", "like_ellipsis"):
            new = self.step(steps[0])
            op = Replace(new, self.ellipsis(new, [t.children[0] for t in self.trees(tree)
                                                  if t.data == "item"], steps[0]))
        else:                                               # rep_instead_first
            op = Replace(self.step(steps[1]), self.step(steps[0]))
        location = self.location(op, loc, where or base or target)
        mod = Modification(target, op, location, base)
        return mod.to_term()

    def ellipsis(self, new: Compound, items: list[Tok], step: Tree | None = None) -> Compound:
        """'move it toward me instead of forward': the old step is the new one with that argument.
        'put the fork left of the plate instead of on the cup': the new step's words up to where they
        differ, then the words after 'instead of' (the longest such start that reads as a step)."""
        nps = items_with_towards(items)
        if step is not None and not (len(nps) == 1 and (nps[0].type in NP_TYPES or nps[0].type == "TOWARDX")):
            vp = self.vp_toks(self.trees(step)[0])
            for k in range(len(vp) - 1, 0, -1):
                try:
                    old = self.u.matcher.vp(vp[:k] + list(items), new.args[0], self.text, self.ctx.learned)
                except NotUnderstoodError:
                    continue
                if old != new:
                    return old
        if len(nps) != 1 or not (nps[0].type in NP_TYPES or nps[0].type == "TOWARDX"):
            raise self.fail(f"Sorry, I don't understand 'instead of {said(items, self.text)}': instead of which step?",
                            items[0])
        term = np_term(nps[0])
        want = self.type_of(term)
        for i in range(len(new.args) - 1, -1, -1):
            if self.type_of(new.args[i]) == want and new.args[i] != term:
                return Compound(new.functor, new.args[:i] + (term,) + new.args[i + 1:])
        raise self.fail(f"Sorry, I don't understand 'instead of {said(items, self.text)}': nothing in the step is like it.",
                        items[0])

    def type_of(self, term: Term) -> str | None:
        if type(term) is Compound:
            return "direction" if term.functor in self.u.lexicon.functions else None
        if term == SELF:
            return "agent"
        return self.u.lexicon.type_of(getattr(term, "name", ""))

    def location(self, op, loc: _Loc | None, script_goal: Compound) -> StepLocation:
        if loc is None:
            return StepLocation()
        if loc.kind in ("after", "before"):
            return StepLocation(loc.anchor, loc.kind)
        if not isinstance(op, Insert):
            raise self.fail("Sorry, I don't understand: I can add a step at the start or at the end, but to "
                            "remove or replace one, tell me which step it is.")
        if loc.kind == "end":
            return StepLocation()
        first = self.first_step(script_goal)
        return StepLocation(first, "before")

    def first_step(self, goal: Compound) -> Compound:
        script = self.ctx.scripts(goal.functor) if self.ctx.scripts is not None else None
        if script is None:
            raise self.fail(f"Sorry, I don't understand where the start is: I don't know the steps of "
                            f"{' '.join(name_words(goal.functor))}.")
        if not script.steps:
            raise self.fail(f"Sorry, {' '.join(name_words(goal.functor))} has no steps yet, so it has no start.")
        if len(goal.args) != len(script.params):
            raise self.fail(f"Sorry, I don't understand: {goal} does not fit {script.name}'s parameters.")
        return substitute(script.steps[0], script.binding(goal))

    # modifying conditions -------------------------------------------------------------------------

    def condition(self, node: Tree) -> Compound:
        cc = next(t for t in self.trees(node) if t.data in ("pre", "operating", "post", "failure", "failure_agent"))
        cs = next(t for t in self.trees(node) if t is not cc)
        target, kind = self.cond_clause(cc)
        op = self.cstate(cs)
        return Modification(target, op, ConditionLocation(kind)).to_term()

    def cond_clause(self, tree: Tree) -> tuple[Compound, str]:
        if tree.data == "failure":
            return self.goal(self.trees(tree)[0], SELF), "failure"
        if tree.data == "failure_agent":
            agent = np_term(self.tokens(tree)[1])
            return self.goal(self.trees(tree)[0], agent), "failure"
        return self.clause(self.trees(tree)[0]), tree.data

    def modify_explicit(self, node: Tree) -> Compound:
        trees = self.trees(node)
        target = self.clause(trees[0])
        ex = trees[1]
        kinds = [t.value for t in self.tokens(ex) if t.type == "CONDKIND"]
        states = [t for t in self.trees(ex) if t.data in ("state", "state_you", "state_i")]
        if ex.data == "cond_insert":
            op = Insert(self.state(states[0])[0])
        elif ex.data == "cond_remove":
            op = Remove(self.state(states[0])[0])
        else:
            op = Replace(self.state(states[1])[0], self.state(states[0])[0])
        return Modification(target, op, ConditionLocation(kinds[0])).to_term()

    # like -----------------------------------------------------------------------------------------

    def like(self, node: Tree) -> Compound:
        trees = self.trees(node)
        base = self.step(trees[1])
        new = self.like_new(trees[0], base)
        return self.instr(new, trees[2], None, base=base)

    def like_bare(self, node: Tree) -> Compound:
        """"X is like Y" and nothing more: the differences will be asked for."""
        trees = self.trees(node)
        base = self.step(trees[1])
        return Compound(V.LIKE, (SELF, self.like_new(trees[0], base), base))

    def like_new(self, tree: Tree, base: Compound) -> Compound:
        """The new side of "X is like Y": a known phrase, or a new verb whose frame is read off the parallel
        with the known side — each noun phrase takes the role of the same argument of Y ("offer me the mug"
        beside "pass me the mug": offer {recipient} {object}), and X takes Y's arguments."""
        if tree.data == "like_new":
            new = self.step(self.trees(tree)[0])
            if new.functor == base.functor:
                raise self.fail("Sorry, I don't understand: an action cannot be like itself.")
            return new
        toks = [c if isinstance(c, Tok) else c.children[0] for c in tree.children]
        toks = [toks[0].children[0] if isinstance(toks[0], Tree) else toks[0], *toks[1:]]
        base_action = self.action_of(base)
        roles = base_action.roles if base_action is not None else \
            ("actor",) + tuple(f"arg{i}" for i in range(1, len(base.args)))
        types = base_action.types if base_action is not None else \
            ("agent",) + tuple(self.type_of(a) or "thing" for a in base.args[1:])
        words, items, used = [], [], set()
        for t in items_with_towards(toks):
            if t.type in NP_TYPES or t.type == "TOWARDX":
                term = np_term(t)
                at = next((i for i, a in enumerate(base.args) if a == term and i not in used and i > 0), None)
                if at is None:
                    raise self.fail(f"Sorry, I don't understand '{said([t], self.text)}' in "
                                    f"'{said(toks, self.text)}': it is not in what it is like.", t)
                used.add(at)
                items.append(Slot(roles[at], types[at]))
            elif t.type == "TOWARD":
                raise self.fail(f"Sorry, I don't understand '{t.text}' in '{said(toks, self.text)}'.", t)
            else:
                word = t.text
                if not words and word.endswith("ing") and word.isalpha() and t.type != "VERB":
                    from .wordforms import verb_lemma   # "bending is like squatting": the new verb is "bend"
                    word = verb_lemma(word)
                words.append(word)
                items.append(word)
        name = words_name(_name_words(items))
        if name == base.functor:
            raise self.fail("Sorry, I don't understand: an action cannot be like itself.")
        if not NAME_RE.match(name) or name in V.SPECIAL_GOALS:
            raise self.fail(f"Sorry, I cannot use '{' '.join(words)}' as the name of an action.")
        frame = Frame(name, tuple(items), 0)
        self.learned.append(Action(name, roles, types, (frame,), bare_of(items)))
        return Compound(name, base.args)

    def action_of(self, goal: Compound) -> Action | None:
        action = self.u.lexicon.actions.get(goal.functor) or self.ctx.learned.actions.get(goal.functor)
        return action if action is not None and len(action.roles) == len(goal.args) else None


# --- the command line's helper ----------------------------------------------------------------------

_DEFAULT: Understander | None = None


def default_understander() -> Understander:
    """One understander over the shipped lexicon, built on first use."""
    global _DEFAULT
    if _DEFAULT is None:
        _DEFAULT = Understander()
    return _DEFAULT


def parse_lines(lines: Iterable[str], speaker: str = "brad", context: DialogueContext | None = None) -> list[str]:
    """``minidiarc parse``: one canonical goal predicate, or ``error: <reason>``, per line; the lines are one
    continuing dialogue (so "it" refers across lines). A blank line gives an error line too, so outputs and
    inputs stay aligned."""
    u = default_understander()
    ctx = context if context is not None else DialogueContext()
    out = []
    for line in lines:
        try:
            out.append(str(u.understand(line.rstrip("\n"), speaker, ctx)))
        except NotUnderstoodError as e:
            out.append(f"error: {e}")
    return out
