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

import re
from dataclasses import dataclass, field
from typing import Callable, Iterable

import lark
from lark import Token, Tree
from lark.lexer import Lexer

from minidiarc.agent.errors import NotUnderstoodError
from minidiarc.agent.modification import (ConditionLocation, Insert, Modification, Remove, Replace,
                                          StepLocation)
from minidiarc.agent.script import ActionScript
from minidiarc.agent.terms import Compound, Const, Term, load_grammar, substitute

from .frames import SELF, Matcher, said
from .lexicon import Action, Frame, Learned, Lexicon, Slot, name_words, normalise_phrase, shipped_lexicon
from .tokens import NP_TYPES, Tok, Tokenizer, np_term, spans_of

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
    early) and the terminals the parser expected there."""

    def __init__(self, index: int | None, expected):
        self.index, self.expected = index, expected


def _expected(row: dict) -> set:
    return {s for s in row if s.isupper()}         # as lark's UnexpectedToken.expected


def _lark_parse(toks: list[Tok]) -> Tree:
    """lark's own parse of ``toks``, with the :class:`Tok` as the tree's leaves. The reference that
    tests compare :func:`_lalr_parse` with, and its stand-in should lark's tables not be readable."""
    stream = [Token(t.type, t.text, start_pos=i) for i, t in enumerate(toks)]
    try:
        tree = _PARSER.parse(stream)
    except lark.exceptions.UnexpectedToken as e:
        raise _SyntaxError(None if e.token.type == "$END" else e.token.start_pos, e.expected) from None
    except lark.exceptions.UnexpectedEOF as e:
        raise _SyntaxError(None, e.expected) from None
    for t in tree.iter_subtrees():
        t.children = [toks[c.start_pos] if isinstance(c, Token) else c for c in t.children]
    return tree


def _tables(parser: lark.Lark):
    """lark's LALR table for the utterance grammar, flattened for :func:`_lalr_parse`: state -> {symbol:
    next state (an int: shift or goto) | (rule length, lark's tree-building callback, rule's name)
    (reduce)}, and the start and end states. None if this lark keeps them elsewhere."""
    try:
        from lark.parsers.lalr_analysis import Shift
        inner = parser.parser.parser.parser
        table, callbacks = inner.parse_table, inner.callbacks
        rows = {state: {str(sym): int(arg) if action is Shift else
                        (len(arg.expansion), callbacks[arg], str(arg.origin.name))
                        for sym, (action, arg) in row.items()}
                for state, row in table.states.items()}
        return rows, table.start_states["start"], table.end_states["start"]
    except (AttributeError, ImportError, KeyError, TypeError, ValueError):
        return None


_TABLES = _tables(_PARSER)


def _lalr_parse(toks: list[Tok]) -> Tree:
    """The tree of ``toks`` (its leaves the :class:`Tok` themselves), by lark's LALR loop
    (``ParserState.feed_token``) run here over lark's own table and callbacks: the same trees and the
    same errors as ``_PARSER.parse``, without a lark ``Token`` per word, a lexer thread, or lark's
    per-token overhead (a third of understanding a paper instruction, in a profile)."""
    if _TABLES is None:
        return _lark_parse(toks)
    rows, state, end = _TABLES
    states, values = [state], []
    for i, tok in enumerate(toks):
        typ = tok.type
        while True:
            act = rows[state].get(typ)
            if act is None:
                raise _SyntaxError(i, _expected(rows[state]))
            if act.__class__ is int:               # shift
                state = act
                states.append(state)
                values.append(tok)
                break
            state = _reduce(act, rows, states, values)
    while True:                                    # the end: reduce until the start symbol is complete
        act = rows[state].get("$END")
        if act is None:
            raise _SyntaxError(None, _expected(rows[state]))
        state = _reduce(act, rows, states, values)  # never a shift (lark asserts as much)
        if state == end:
            return values[-1]


def _reduce(act: tuple, rows: dict, states: list, values: list) -> int:
    """One reduction of the LALR loop: the rule's children become its tree, then go to the rule's state."""
    size, build, origin = act
    if size:
        children = values[-size:]
        del states[-size:]
        del values[-size:]
    else:
        children = []
    values.append(build(children))
    state = rows[states[-1]][origin]
    states.append(state)
    return state


class Understander:
    """Utterance + speaker + context -> goal predicate. Build once; ``understand`` is cheap."""

    def __init__(self, lexicon: Lexicon | None = None):
        self.lexicon = lexicon or shipped_lexicon()
        self.tokenizer = Tokenizer(self.lexicon)
        self.matcher = Matcher(self.lexicon)
        self._longest_phrase = max((len(k.split()) for k in self.lexicon.phrases), default=0)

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
        fixed = self._phrase(spans)
        if fixed is not None:
            return fixed
        toks, last_object, last_agent = self.tokenizer.tokenize(
            text, speaker, last_object=ctx.last_object, last_agent=ctx.last_agent, learned=ctx.learned,
            arity=ctx.arity, spans=spans)
        if not toks:
            raise NotUnderstoodError(text, "Sorry, I didn't hear anything I could understand.")
        tree = self._parse(text, toks)
        reading = _Reading(self, text, toks, ctx, speaker)
        goal = reading.start(tree)
        # only now, when everything was understood, does the context change
        ctx.last_object, ctx.last_agent = last_object, last_agent
        for action in reading.learned:
            ctx.learned.add(action)
        return goal

    def _phrase(self, spans: list[tuple[str, int, int]]) -> Compound | None:
        """The fixed meaning of a whole utterance ("why", "undo that"), from its words (``spans_of``), or
        None. Each word is at least one word of the normalised key, so an utterance with more words than
        the longest fixed phrase is none of them, and no key is made for it."""
        words = [w for w, _, _ in self.tokenizer.strip_fillers([s for s in spans if s[0] != "please"])
                 if w != ","]
        if len(words) > self._longest_phrase:
            return None
        return self.lexicon.phrases.get(normalise_phrase(" ".join(words)))

    def _parse(self, text: str, toks: list[Tok]) -> Tree:
        try:
            return _lalr_parse(toks)
        except _SyntaxError as e:
            raise self._syntax_error(text, toks, e.index, e.expected) from None

    def _syntax_error(self, text: str, toks: list[Tok], index: int | None, expected) -> NotUnderstoodError:
        """``index``: the token the parser did not expect; None when the utterance ended too early."""
        new = next((t for t in toks if t.type == "NEW"), None)
        at_end = index is None
        if at_end:
            index = len(toks)
        if new is not None and toks.index(new) <= index:
            return NotUnderstoodError(text, f"Sorry, I don't understand the word '{new.text}'.", new.text, new.pos,
                                      self.matcher.suggest(new.text))
        before = said(toks[max(0, index - 4):index], text)
        expected = set(expected or ())
        if at_end:
            hint = _hint(expected)
            return NotUnderstoodError(text, f"Sorry, I don't understand: '{said(toks, text)}' stops too early{hint}.",
                                      None, len(text))
        bad = toks[index]
        where = f" after '{before}'" if before else " at the start"
        hint = _hint(expected) if bad.type in ("COMMA",) else ""
        if toks[0].type == "WHEN" and bad.type == "WORD" and bad.value in ("is", "are", "am", "be"):
            hint = "; to add a condition, say 'before you ...', 'while you ...' or 'after you ...'"
        elif toks[0].type in ("AFTER", "BEFORE", "WHILE") and bad.type in ("VERB", "CAUSE", "GENERIC"):
            hint = "; to add a step, say which action it belongs to: 'when you ..., ...'"
        return NotUnderstoodError(text, f"Sorry, I don't understand '{bad.text}'{where}{hint}.", bad.text, bad.pos)


MAX_REASON = 400
"""The longest reply to an utterance not understood: the words quoted from a very long utterance are
shortened (its start and end kept), so the reply never echoes the whole of what was said."""
_QUOTE_KEEP = 28


def _bounded(e: NotUnderstoodError) -> NotUnderstoodError:
    if len(e.reason) <= MAX_REASON:
        return e
    reason = re.sub(r"'([^']{%d,})'" % (2 * _QUOTE_KEEP + 6),
                    lambda m: f"'{m.group(1)[:_QUOTE_KEEP]} ... {m.group(1)[-_QUOTE_KEEP:]}'", e.reason)
    if len(reason) > MAX_REASON:
        reason = reason[:MAX_REASON - 4] + " ..."
    return NotUnderstoodError(e.text, reason, e.word, e.position, e.suggestion)


def _hint(expected: set) -> str:
    if expected & {"WITHOUT", "BUT"} and not expected & {"VERB"}:
        return "; how is it different? Say 'without ...' or 'but ... instead of ...'"
    if "WHEN" in expected and len(expected) <= 4:
        return "; which action do you mean? Say 'when you ...'"
    if "WITH" in expected:
        return "; replace it with what? Say 'replace ... with ...'"
    if expected & {"VERB", "GENERIC"}:
        return "; I expected an action such as 'pick up the knife'"
    if expected & {"WORD", "MODAL"}:
        return "; I expected a state such as 'you are holding the knife'"
    return ""


# --- reading the parse tree -------------------------------------------------------------------------

@dataclass(frozen=True)
class _Loc:
    kind: str                       # after, before, start, end
    anchor: Compound | None = None


_CONDITION_KIND = {"pre": "pre", "operating": "operating", "post": "post", "failure": "failure"}


class _Reading:
    """One utterance's parse tree turned into its goal predicate (explicit table of rules, no magic)."""

    def __init__(self, u: Understander, text: str, toks: list[Tok], ctx: DialogueContext, speaker: str):
        self.u, self.text, self.toks, self.ctx, self.speaker = u, text, toks, ctx, speaker
        self.learned: list[Action] = []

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

    _HANDLERS = {
        "command": "command", "describe": "describe", "learn": "learn",
        "modify_when": "modify_when", "modify_when_loc": "modify_when_loc",
        "modify_after": "modify_after", "modify_explicit": "modify_explicit",
        "condition": "condition", "condition_after": "condition",
        "like": "like", "query_wh": "query_wh", "query_yn": "query_yn",
        "undo_to": "undo_to", "use_old": "use_old",
        "goal_make_sure": "state_goal", "goal_should": "state_goal", "goal_want": "state_goal",
        "goal_want_object": "state_goal", "goal_want_to": "state_goal",
    }
    """The start rule's alternatives -> the method reading each (names, so no bound methods are made
    per utterance)."""

    def start(self, tree: Tree) -> Compound:
        node = tree.children[0]
        return getattr(self, self._HANDLERS[node.data])(node)

    def command(self, node: Tree) -> Compound:
        return self.step(self.trees(node)[0])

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
            if kind == "goal_should" and not any(t.type == "MODAL" for t in said_items):
                words = self.text.strip().rstrip(".!?")
                words = words[:1].lower() + words[1:]
                raise self.fail(f"Sorry, I don't understand '{words}' as something to do. "
                                f"To have me make it true, say 'make sure {words}'.")
            f, mode = self.state(state)
        if mode == "unneeded":
            raise self.fail(f"Sorry, I don't understand '{said(self.toks, self.text)}': what should be true?")
        return f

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

    def head(self, head: Tree) -> Compound:
        toks = self.vp_toks(head)
        if head.data == "head_vp":
            try:
                return self.u.matcher.vp(toks, SELF, self.text, self.ctx.learned)
            except NotUnderstoodError:
                pass
        if head.data == "head_generic" and not toks[0].args:
            words = name_words(toks[0].value)
            name = toks[0].value
            items = ["do", *words]
            args: list[Term] = [SELF]
            roles = ["actor"]
        else:
            first = toks[0]
            lead = first.value if first.type == "VERB" else first.text
            words, items, args, roles = [lead], [lead], [SELF], ["actor"]
            counts: dict[str, int] = {}
            for t in toks[1:] if head.data != "head_generic" else toks[0].args:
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
            from .lexicon import words_name
            name = words_name(words) if head.data != "head_generic" else toks[0].value
        frame = Frame(name, tuple(items), 0)
        types = tuple(s.type if isinstance(s, Slot) else "agent" for s in
                      [Slot("actor", "agent")] + [i for i in items if isinstance(i, Slot)])
        self.learned.append(Action(name, tuple(roles), types, (frame,), " ".join(i for i in items if isinstance(i, str))))
        return Compound(name, tuple(args))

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

    def sub_clause(self, node: Tree) -> Tree:
        return self.trees(node)[0]

    def loc(self, tree: Tree) -> _Loc:
        if tree.data == "loc_after":
            return _Loc("after", self.clause(self.trees(tree)[0]))
        if tree.data == "loc_before":
            return _Loc("before", self.clause(self.trees(tree)[0]))
        return _Loc("start" if tree.data == "loc_start" else "end")

    def instr(self, target: Compound, tree: Tree, loc: _Loc | None, base: Compound | None) -> Compound:
        """ins / rem / rep_with / rep_instead / rep_instead_first under ``target``."""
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
                                                  if t.data == "item"]))
        else:                                               # rep_instead_first
            op = Replace(self.step(steps[1]), self.step(steps[0]))
        location = self.location(op, loc, base or target)
        mod = Modification(target, op, location, base)
        return mod.to_term()

    def ellipsis(self, new: Compound, items: list[Tok]) -> Compound:
        """'move it toward me instead of forward': the old step is the new one with that argument."""
        from .frames import _items_with_towards
        nps = _items_with_towards(items)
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
        new, base, op_tree = self.step(trees[0]), self.step(trees[1]), trees[2]
        if new.functor == base.functor:
            raise self.fail(f"Sorry, I don't understand: an action cannot be like itself.")
        return self.instr(new, op_tree, None, base=base)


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
