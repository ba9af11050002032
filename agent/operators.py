"""The paper's modification operators O_ins, O_del, O_rep, and their recursive versions.

Two layers. The *index* layer is the paper's equations (1)–(8) on step positions and condition sets,
pure functions on :class:`ActionScript` values. The *matching* layer, :func:`apply_modification`, turns
a :class:`Modification` into index operations by the rules of docs/scripts.md "The operators": the target binds the parameters;
a step or condition matches when both are equal once grounded with that binding; what is stored is
lifted (a constant bound to exactly one parameter becomes that parameter); the first match wins, the
script's own steps before those of its sub-scripts (depth first). Every operator returns a new script;
failures raise :class:`ModificationError` subclasses and change nothing. The result carries the
changes, so confirmations, diffs and undo need nothing else.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable, Literal, Protocol

from .errors import ArityError, MalformedModificationError, NoMatchError, ScriptError, UnknownActionError
from .modification import Insert, Modification, Remove
from .script import ActionScript
from .terms import Compound, Const, Term, Var, parse_formula, substitute
from .typecheck import check_formula, check_step
from .types import TypeSystem


class ScriptSource(Protocol):
    """What the operators need to know of the rest of the store: the current script of a name, the names,
    the types. A store's :class:`~.store.catalog.Catalog` is one; so is anything with these three."""
    types: TypeSystem

    def lookup(self, name: str) -> ActionScript | None: ...

    def names(self) -> Iterable[str]: ...


# --- the index layer: the paper's equations ---------------------------------------------------------

def insert_step(script: ActionScript, gamma: Compound, k: int, side: Literal["before", "after"]) -> ActionScript:
    """(1) α[α_k/γ;α_k] (``before``) and (2) α[α_k/α_k;γ] (``after``); k is 0-based here."""
    _check_index(script, k)
    at = k if side == "before" else k + 1
    return script.with_steps(script.steps[:at] + (gamma,) + script.steps[at:])


def append_step(script: ActionScript, gamma: Compound) -> ActionScript:
    return script.with_steps(script.steps + (gamma,))


def delete_step(script: ActionScript, k: int) -> ActionScript:
    """(4)/(5): the step at k goes (k is β's own index, found before or after the anchor)."""
    _check_index(script, k)
    return script.with_steps(script.steps[:k] + script.steps[k + 1:])


def replace_step(script: ActionScript, gamma: Compound, k: int) -> ActionScript:
    """(7) α[α_k/γ]."""
    _check_index(script, k)
    return script.with_steps(script.steps[:k] + (gamma,) + script.steps[k + 1:])


def insert_condition(script: ActionScript, gamma: Compound, kind: str) -> ActionScript:
    """(3) C ∪ {γ}."""
    return script.with_conditions(kind, script.conditions(kind).add(gamma))


def delete_condition(script: ActionScript, beta: Compound, kind: str) -> ActionScript:
    """(6) C − {β}."""
    return script.with_conditions(kind, script.conditions(kind).remove(beta))


def replace_condition(script: ActionScript, gamma: Compound, beta: Compound, kind: str) -> ActionScript:
    """(8) (C − {β}) ∪ {γ}, with γ in β's place."""
    return script.with_conditions(kind, script.conditions(kind).swap(beta, gamma))


def _check_index(script: ActionScript, k: int) -> None:
    if not 0 <= k < len(script.steps):
        raise IndexError(f"{script.name} has {len(script.steps)} step(s); there is no step {k + 1}")


# --- results ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Change:
    """One thing that changed: enough to say it in English, show a diff, or undo it."""
    op: Literal["insert", "remove", "replace"]
    part: Literal["steps", "pre", "operating", "post", "failure"]
    script: str
    index: int | None          # position of the new (insert/replace) or removed step or condition
    old: Compound | None = None
    new: Compound | None = None
    anchor: Compound | None = None
    side: Literal["before", "after"] | None = None


def change_to_dict(c: Change) -> dict:
    """A change in the plain form bus messages carry (terms as canonical text)."""
    return {"op": c.op, "part": c.part, "script": c.script, "index": c.index, "old": _text(c.old),
            "new": _text(c.new), "anchor": _text(c.anchor), "side": c.side}


def change_from_dict(d: dict) -> Change:
    """The inverse of :func:`change_to_dict`."""
    return Change(d["op"], d["part"], d["script"], d.get("index"), _formula(d.get("old")),
                  _formula(d.get("new")), _formula(d.get("anchor")), d.get("side"))


def _text(formula: Compound | None) -> str | None:
    return None if formula is None else str(formula)


def _formula(text: str | None) -> Compound | None:
    return None if text is None else parse_formula(text)


@dataclass(frozen=True)
class ModResult:
    """The outcome of one modification.

    ``script`` is the new value of the script that was changed — the target, a sub-script of it (a
    recursive match), or a new script (the "like" form). ``original`` is that script before the change
    (``None`` when the like-form creates a new name). ``path`` names the scripts from the target down to
    the changed one. ``binding`` grounds ``script``'s parameters the way the person spoke of them.
    ``modification`` is what was applied, or ``None`` for a script that no modification made (one taught
    step by step, or an exact copy of another).
    """
    modification: Modification | None
    original: ActionScript | None
    script: ActionScript
    changes: tuple[Change, ...]
    path: tuple[str, ...]
    binding: dict = field(default_factory=dict, compare=False)
    based_on: ActionScript | None = None

    @property
    def changed(self) -> bool:
        return self.original is None or self.script != self.original

    @property
    def created(self) -> bool:
        return self.original is None


# --- grounding and lifting --------------------------------------------------------------------------

def _lifting(binding: dict) -> dict:
    """Inverse of the binding for values bound to exactly one parameter (constants and variables)."""
    count: dict = {}
    for v in binding.values():
        count[v] = count.get(v, 0) + 1
    return {v: k for k, v in binding.items() if count[v] == 1 and type(v) in (Const, Var) and v != k}


class _Frame:
    """One script with the binding its parameters have here, for matching and storing."""

    __slots__ = ("script", "binding", "lift")

    def __init__(self, script: ActionScript, binding: dict):
        self.script, self.binding = script, binding
        self.lift = _lifting(binding)

    def ground(self, t: Term) -> Term:
        return substitute(t, self.binding)

    def store(self, t: Compound) -> Compound:
        return substitute(t, self.lift) if self.lift else t

    def find(self, wanted: Term, start: int = 0, stop: int | None = None, backward: bool = False) -> int | None:
        steps = self.script.steps
        stop = len(steps) if stop is None else stop
        rng = range(stop - 1, start - 1, -1) if backward else range(start, stop)
        for i in rng:
            if self.ground(steps[i]) == wanted:
                return i
        return None

    def grounded_steps(self) -> tuple[str, ...]:
        return tuple(str(self.ground(s)) for s in self.script.steps)


# --- the matching layer -----------------------------------------------------------------------------

def apply_modification(mod: Modification, source: ScriptSource, *, recursive: bool = True) -> ModResult:
    """Apply ``mod`` to the current scripts of ``source``; the source itself is never changed."""
    if mod.is_like:
        return _apply_like(mod, source, recursive)
    script = _lookup(mod.target.functor, source)
    if script.primitive and mod.on_steps:
        raise ScriptError(f"{script.name} is a primitive: it has no steps to change")
    frame = _Frame(script, script.binding(mod.target))
    return _apply(mod, frame, source, recursive, path=(script.name,))


def _lookup(name: str, source: ScriptSource) -> ActionScript:
    script = source.lookup(name)
    if script is None:
        raise UnknownActionError(name, tuple(source.names()))
    return script


def _apply_like(mod: Modification, source: ScriptSource, recursive: bool) -> ModResult:
    base = _lookup(mod.base.functor, source)
    new_name = mod.target.functor
    if new_name == base.name:
        raise MalformedModificationError(f"a script cannot be made like itself ({new_name})")
    if len(mod.target.args) != len(base.params):
        raise ArityError("action", new_name, len(base.params), len(mod.target.args),
                         f"the new script made like {base.name}")
    existing = source.lookup(new_name)
    if existing is not None and existing.primitive:
        raise ScriptError(f"{new_name} is a primitive; a script cannot replace it")
    fresh = ActionScript(name=new_name, params=base.params, pre=base.pre, operating=base.operating,
                         post=base.post, failure=base.failure, steps=base.steps)
    frame = _Frame(fresh, base.binding(mod.base))
    inner = _apply(mod, frame, source, recursive=False, path=(new_name,))
    return ModResult(mod, existing, inner.script, inner.changes, inner.path, inner.binding, based_on=base)


def _apply(mod: Modification, frame: _Frame, source: ScriptSource, recursive: bool, path: tuple) -> ModResult:
    try:
        if mod.on_steps:
            return _apply_steps(mod, frame, source, path)
        return _apply_conditions(mod, frame, source, path)
    except NoMatchError as miss:
        if not recursive or (isinstance(mod.op, Insert) and (not mod.on_steps or mod.location.anchor is None)):
            raise
        for step in frame.script.steps:
            callee = source.lookup(step.functor)
            if callee is None or callee.primitive or callee.name in path:
                continue
            sub = _Frame(callee, {p.var: frame.ground(a) for p, a in zip(callee.params, step.args)})
            try:
                return _apply(mod, sub, source, recursive, path + (callee.name,))
            except NoMatchError:
                continue
        raise miss from None


def _apply_steps(mod: Modification, frame: _Frame, source: ScriptSource, path: tuple) -> ModResult:
    script, loc, op = frame.script, mod.location, mod.op
    anchor_at = None
    if loc.anchor is not None:
        anchor_at = frame.find(frame.ground(loc.anchor))
        if anchor_at is None:
            raise NoMatchError("step", str(frame.ground(loc.anchor)), script.name, frame.grounded_steps())

    def locate(wanted: Compound) -> int:
        target = frame.ground(wanted)
        if anchor_at is None:
            at = frame.find(target)
        elif loc.side == "before":
            at = frame.find(target, 0, anchor_at, backward=True)
        else:
            at = frame.find(target, anchor_at + 1)
        if at is None:
            where = "" if anchor_at is None else f" {loc.side} {frame.ground(loc.anchor)}"
            raise NoMatchError("step" + where, str(target), script.name, frame.grounded_steps())
        return at

    if isinstance(op, Insert):
        gamma = _checked_step(frame.store(op.item), script, source)
        if anchor_at is None:
            new, index = append_step(script, gamma), len(script.steps)
        else:
            new = insert_step(script, gamma, anchor_at, loc.side)
            index = anchor_at if loc.side == "before" else anchor_at + 1
        change = Change("insert", "steps", script.name, index, None, gamma, loc.anchor and frame.store(loc.anchor), loc.side)
    elif isinstance(op, Remove):
        at = locate(op.item)
        new = delete_step(script, at)
        change = Change("remove", "steps", script.name, at, script.steps[at], None,
                        loc.anchor and frame.store(loc.anchor), loc.side)
    else:
        at = locate(op.old)
        gamma = _checked_step(frame.store(op.new), script, source)
        new = replace_step(script, gamma, at)
        change = Change("replace", "steps", script.name, at, script.steps[at], gamma,
                        loc.anchor and frame.store(loc.anchor), loc.side)
    return ModResult(mod, script, new, (change,) if new != script else (), path, frame.binding)


def _apply_conditions(mod: Modification, frame: _Frame, source: ScriptSource, path: tuple) -> ModResult:
    script, kind, op = frame.script, mod.location.kind, mod.op
    conds = script.conditions(kind)

    def locate(wanted: Compound) -> Compound:
        target = frame.ground(wanted)
        for f in conds:
            if frame.ground(f) == target:
                return f
        raise NoMatchError(_KIND_WORDS[kind], str(target), script.name, tuple(str(frame.ground(f)) for f in conds))

    if isinstance(op, Insert):
        gamma = _checked_condition(frame.store(op.item), script, source, kind)
        if gamma in conds:
            return ModResult(mod, script, script, (), path, frame.binding)
        new = insert_condition(script, gamma, kind)
        change = Change("insert", kind, script.name, len(conds), None, gamma)
    elif isinstance(op, Remove):
        beta = locate(op.item)
        new = delete_condition(script, beta, kind)
        change = Change("remove", kind, script.name, conds.items.index(beta), beta, None)
    else:
        beta = locate(op.old)
        gamma = _checked_condition(frame.store(op.new), script, source, kind)
        new = replace_condition(script, gamma, beta, kind)
        change = Change("replace", kind, script.name, conds.items.index(beta), beta, gamma)
    return ModResult(mod, script, new, (change,) if new != script else (), path, frame.binding)


_KIND_WORDS = {"pre": "pre-condition", "operating": "operating condition",
               "post": "success post-condition", "failure": "failure post-condition"}


def _checked_step(step: Compound, script: ActionScript, source: ScriptSource) -> Compound:
    # the known names only matter for the "did you mean" of an unknown action; listing them is O(store)
    known = tuple(source.names()) if source.lookup(step.functor) is None else ()
    check_step(step, script, source.types, source.lookup, known)
    if calls(step.functor, script.name, source):
        raise ScriptError(f"{step} would make {script.name} call itself")
    return step


def _checked_condition(f: Compound, script: ActionScript, source: ScriptSource, kind: str) -> Compound:
    check_formula(source.types, f, script.param_types, where=f"{_KIND_WORDS[kind]} {f} of {script.name}")
    return f


def calls(caller: str, callee: str, source: ScriptSource) -> bool:
    """Does ``caller`` (or anything it calls, through current versions) call ``callee``?

    With a source that indexes its callers (``callers_of``), the search runs from both ends at once
    (down from ``caller``, up from ``callee``), one node each in turn, and stops when they meet or
    either side has nothing left: it costs about twice the smaller side, not the caller's whole call
    graph, which grows with the pool of scripts."""
    first = source.lookup(caller)
    if caller == callee:
        return True
    if first is None or first.primitive:
        return False
    callers_of = getattr(source, "callers_of", None)
    if callers_of is None or callers_of(callee) is None:
        return _calls_down(caller, callee, source)
    down_seen, down = {caller}, [caller]
    up_seen, up = {callee}, [callee]
    lookup = source.lookup
    while down and up:
        s = lookup(down.pop())
        if s is not None and not s.primitive:
            for step in s.steps:
                f = step.functor
                if f not in down_seen:
                    if f in up_seen:
                        return True
                    down_seen.add(f)
                    down.append(f)
        for c in callers_of(up.pop()) or ():
            if c not in up_seen:
                if c in down_seen:
                    return True
                up_seen.add(c)
                up.append(c)
    return False


def _calls_down(caller: str, callee: str, source: ScriptSource) -> bool:
    seen, stack = {caller}, [caller]
    while stack:
        name = stack.pop()
        if name == callee:
            return True
        s = source.lookup(name)
        if s is None or s.primitive:
            continue
        for step in s.steps:
            if step.functor not in seen:
                seen.add(step.functor)
                stack.append(step.functor)
    return False
