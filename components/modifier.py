"""The modifier: changes a script the way a person asked, by the paper's flow.

1. **fetch** -- a ``catalog`` snapshot from the action database (its types and current scripts, and the
   version number of each, at one store seq);
2. **copy** -- the scripts become immutable kernel values in a scratch catalog; nothing the modifier does
   can touch the database;
3. **apply** -- the kernel's operators (:func:`~minidiarc.agent.operators.apply_modification`: grounding
   by the target's binding, first match, recursion into sub-scripts, lifting of what is stored);
4. **compare** -- :func:`~minidiarc.agent.decision.decide`: retain the original beside the new version
   when the signature, pre-conditions or effects changed, else overwrite it;
5. **check** -- the kernel's consistency check (:func:`~minidiarc.agent.consistency.check_change`): a
   symbolic dry run of the new script, and of every script that uses it (directly or through others),
   as they would resolve after the change (after an overwrite the users see the new version; after a
   retain they keep the original). A change that breaks something is *not* stored unless the request
   says ``confirmed``: the reply is the outcome with ``pending`` true and the ``problems``, grounded in
   the person's terms, for the goal manager to ask about;
6. **store** -- ``commit`` to the action database, naming the version the change was made against.
   If that version is no longer current (someone else changed the script meanwhile), the commit is
   refused and the modifier starts again from a fresh snapshot, so concurrent changes are all applied.

``learnAction(self,GOAL,steps(S1,...,Sn))`` is taught the same way: parameters from GOAL's arguments
(their types from the type system), the ground steps lifted onto them, then compare and store.

Requests:

==========  =====================================================  =============================================
``modify``  ``predicate`` (``modifyAction(...)``), ``meta``          the outcome: ``decision``, ``name``,
            (optional), ``dry_run`` (optional), ``confirmed``      ``version``, ``replaced``, ``changes``,
            (optional: store even if the check finds problems)     ``path``, ``binding``, ``based_on``,
                                                                   ``users`` (direct), ``affected`` (the
                                                                   scripts that will run the new version,
                                                                   through others too), ``kept`` (users that
                                                                   keep an older one), ``problems``,
                                                                   ``checked``, ``pending``, ``before``,
                                                                   ``after``, ``seq``
``learn``   ``predicate`` (``learnAction(...)``), ``meta``           the same shape (``decision`` create/retain/...)
==========  =====================================================  =============================================

A modification that cannot be made is an error reply naming the kernel's error class
(``NoMatchError``, ``UnknownActionError``, ``ArgumentTypeError`` ...) and its message; the database is
unchanged.
"""

from __future__ import annotations

import logging
from dataclasses import replace
from typing import Any

from minidiarc.agent import codec
from minidiarc.agent.component import Component
from minidiarc.agent.consistency import Problem, check_change, ground_problem
from minidiarc.agent.decision import Decision, decide
from minidiarc.agent.errors import (MalformedModificationError, MessageError, ModificationError, StoreError,
                                    UnknownActionError)
from minidiarc.agent.messages import Message
from minidiarc.agent.modification import Modification, parse_modification
from minidiarc.agent.operators import Change, ModResult, apply_modification, change_to_dict
from minidiarc.agent.script import ActionScript, Param
from minidiarc.agent.store import Catalog, MemoryCatalog, Version, resolve
from minidiarc.agent.terms import Compound, Var, substitute, unify, walk
from minidiarc.agent.typecheck import check_script
from minidiarc.agent.types import TypeSystem, types_from_dict
from minidiarc.agent.vocabulary import ACTIONDB, LEARN, MODIFIER

log = logging.getLogger(__name__)

MAX_ATTEMPTS = 8
"""Fresh snapshots tried before a change that keeps meeting concurrent changes gives up."""


class KnownTypes:
    """The type systems a modifier has been sent, so that equal types build one TypeSystem (it is immutable)
    and a catalog may leave its types out when the request names a digest held here (a few: several
    agents can share a process)."""

    KEEP = 16

    def __init__(self):
        self._last: tuple[dict, TypeSystem] | None = None
        self._by_digest: dict[str, TypeSystem] = {}

    def holds(self, digest) -> bool:
        return digest in self._by_digest

    def of(self, data, digest=None) -> TypeSystem:
        """The TypeSystem of a catalog's ``types`` (or, without them, of its ``types_digest``)."""
        if data is None:
            types = self._by_digest.get(digest) if isinstance(digest, str) else None
            if types is None:
                raise MessageError(f"the catalog has no types, and its types digest {digest!r} is not one the "
                                   f"modifier holds")
            return types
        if self._last is None or data != self._last[0]:
            self._last = (data, types_from_dict(data, "the action database's types"))
        types = self._last[1]
        if isinstance(digest, str):
            if len(self._by_digest) >= self.KEEP:
                self._by_digest.pop(next(iter(self._by_digest)))
            self._by_digest[digest] = types
        return types


class Snapshot(Catalog):
    """A copy of the action database's current scripts, under their version numbers and with their live
    versions, at one store seq: the catalog the operators work on."""

    def __init__(self, reply: Message, known: KnownTypes | None = None):
        body = reply.body
        super().__init__((known or KnownTypes()).of(body.get("types"), body.get("types_digest")))
        self.types_digest = body.get("types_digest")
        versions, live = body["versions"], body.get("live") or {}
        for d in body["scripts"]:
            script = codec.from_dict(d, "a catalog script")
            number = versions[script.name]
            self.place(Version(script.name, number, 0, "copy", script=script), live.get(script.name) or [(number, 0)])
        self.seq = body["seq"]


class Modifier(Component):
    """Turns ``modifyAction``/``learnAction`` goals into new script versions in the action database."""

    name = MODIFIER
    workers = 2

    def __init__(self, name: str | None = None, actiondb: str = ACTIONDB):
        super().__init__(name)
        self.actiondb = actiondb
        self._types_digest: str | None = None     # of the types the last catalog had
        self._known_types = KnownTypes()

    def start(self, bus) -> None:
        super().start(bus)
        # warm the bus's liveliness tracker: a client's first fail-fast request can otherwise find a live
        # component "not alive" (reported to the bus); seeing our own token means the history is in
        bus.wait_alive(self.name, timeout=2.0)

    def requests(self):
        return {"modify": self.modify, "like": self.like, "learn": self.learn}

    # --- the flow -------------------------------------------------------------------------------

    def fetch(self, around: set[str] | None = None) -> Snapshot:
        """The copy the operators work on: the scripts a change to ``around`` can touch (or all)."""
        body = {"around": sorted(around)} if around is not None else {}
        if self._known_types.holds(self._types_digest):
            body["types_digest"] = self._types_digest
        snapshot = Snapshot(self.call(self.actiondb, "catalog", body, timeout=10.0), self._known_types)
        self._types_digest = snapshot.types_digest
        return snapshot

    def store(self, script: ActionScript, base: int | None, meta: dict) -> Message:
        return self.call(self.actiondb, "commit", {"script": codec.to_dict(script), "base": base, "meta": meta},
                         timeout=10.0)

    def modify(self, msg: Message):
        mod = parse_modification(msg.formula("predicate"))
        meta = _meta(msg, str(mod))
        return self._change(lambda catalog: apply_modification(mod, catalog), touched_names(mod), meta,
                            msg.field("dry_run", bool, False), msg.field("confirmed", bool, False),
                            mod.target.functor)

    def like(self, msg: Message):
        """A new script like a known one with a list of changes, stored once ("X is like Y" and the
        differences said one by one): BASE's current version under TARGET's name, each change applied to
        it in order; nothing is stored unless every change applies."""
        target, base = msg.formula("target"), msg.formula("base")
        changes = [parse_modification(p) for p in msg.field("changes", list, [])]
        for c in changes:
            if c.is_like or c.target.functor != target.functor:
                raise MalformedModificationError(f"a change of the new script {target.functor} must name it, "
                                                 f"found {c}")
        first = Modification(target, changes[0].op, changes[0].location, base) if changes else None
        meta = _meta(msg, str(first) if first is not None else f"likeAction(self,{target},{base})")
        around = {target.functor, base.functor}.union(*(touched_names(c) for c in changes))
        return self._change(lambda catalog: like_result(target, base, first, changes[1:], catalog), around, meta,
                            msg.field("dry_run", bool, False), msg.field("confirmed", bool, False),
                            target.functor)

    def _change(self, apply, around: set[str], meta: dict, dry_run: bool, confirmed: bool, name: str):
        """Fetch, apply, compare, check and store, again from a fresh snapshot when the script changed
        meanwhile (the paper's flow, steps 1-6)."""
        for _ in range(MAX_ATTEMPTS):
            catalog = self.fetch(around)                             # fetch (and copy)
            result = with_phrasing(apply(catalog), meta)             # apply
            decision = decide(result.original, result.script)        # compare
            base = catalog.current(result.script.name).number if result.original is not None else None
            if decision is Decision.UNCHANGED:
                return _outcome(result, decision, base, base, catalog, catalog.seq, dry_run=dry_run)
            problems, checked = consistency(result, decision, catalog)   # check
            if dry_run or (problems and not confirmed):   # nothing stored: a pending change has no version
                return _outcome(result, decision, base if dry_run else None, base, catalog, catalog.seq,
                                dry_run=dry_run, problems=problems, checked=checked,
                                pending=bool(problems) and not dry_run)
            if problems:
                meta = {**meta, "confirmed": [problem_dict(p) for p in problems]}
            reply = self.store(result.script, base, meta)            # store
            if reply.body.get("conflict"):
                log.info("modifier: %s changed meanwhile (%s); trying again", result.script.name,
                         reply.body.get("why"))
                continue
            return _outcome(result, Decision(reply.body["decision"]), reply.body.get("version"), base,
                            catalog, reply.body.get("seq"), problems=problems, checked=checked)
        raise StoreError(f"{name} kept changing while the modification was made; "
                         f"gave up after {MAX_ATTEMPTS} attempts")

    def learn(self, msg: Message):
        """Teach ``learnAction(self,GOAL,steps(...))``: compared, checked and stored like any change."""
        goal = msg.formula("predicate")
        meta = _meta(msg, str(goal))
        around = {t.functor for t in walk(goal) if type(t) is Compound}
        return self._change(lambda catalog: learned_result(goal, catalog), around, meta,
                            msg.field("dry_run", bool, False), msg.field("confirmed", bool, False),
                            goal.args[1].functor if len(goal.args) > 1 and type(goal.args[1]) is Compound
                            else LEARN)


def learned_result(goal: Compound, catalog: MemoryCatalog) -> ModResult:
    """The result of teaching ``goal`` (a ``learnAction``) against ``catalog``: the new script, type-checked."""
    script = learned_script(goal, catalog)
    original = catalog.lookup(script.name)
    if original is not None and original.primitive:
        raise ModificationError(f"{script.name} is a primitive of the body; a script cannot replace it")
    check_script(script, catalog.types, catalog.lookup, catalog.names())
    return ModResult(None, original, script, _step_changes(script), (script.name,),
                     dict(zip(script.variables, goal.args[1].args)))


def like_result(target: Compound, base: Compound, first: Modification | None, rest: list[Modification],
                catalog: MemoryCatalog) -> ModResult:
    """TARGET made like BASE with ``first`` (a like-modification; None: an exact copy), then each of
    ``rest`` applied to the new script in turn; one result with every change."""
    if first is None:
        based_on = catalog.lookup(base.functor)
        if based_on is None:
            raise UnknownActionError(base.functor, tuple(catalog.names()))
        existing = catalog.lookup(target.functor)
        if existing is not None and existing.primitive:
            raise ModificationError(f"{target.functor} is a primitive; a script cannot replace it")
        if len(target.args) != len(based_on.params) or target.functor == base.functor:
            raise MalformedModificationError(f"{target} cannot be made like {base}")
        copy = ActionScript(name=target.functor, params=based_on.params, pre=based_on.pre,
                            operating=based_on.operating, post=based_on.post, failure=based_on.failure,
                            steps=based_on.steps)
        result = ModResult(None, existing, copy, (), (copy.name,), dict(zip(copy.variables, base.args)),
                           based_on=based_on)
    else:
        result = apply_modification(first, catalog)
    scratch = MemoryCatalog(catalog.types, [catalog.lookup(n) for n in catalog.names()])
    changes = list(result.changes)
    for mod in rest:
        scratch.put(result.script)
        step = apply_modification(mod, scratch)
        if step.script.name != target.functor:
            raise MalformedModificationError(f"{mod} changes {step.script.name}, not the new script {target.functor}")
        changes += step.changes
        result = ModResult(result.modification, result.original, step.script, tuple(changes), result.path,
                           result.binding, based_on=result.based_on)
    return result


def with_phrasing(result, meta: dict):
    """The script (or a result's script) with the phrasing a person gave a new word (``meta.say``: frames
    with argument positions, ``offer {1} {2}``) in its parameters' names; a new script made like another
    never keeps the other's words."""
    say = meta.get("say")
    script = result.script if isinstance(result, ModResult) else result
    if say:
        names = [p.name for p in script.params]
        frames = []
        for frame in say:
            words = []
            for w in str(frame).split():
                if w.startswith("{") and w.endswith("}") and w[1:-1].isdigit() and int(w[1:-1]) < len(names):
                    words.append("{" + names[int(w[1:-1])] + "}")
                else:
                    words.append(w)
            frames.append(" ".join(words))
        script = replace(script, say=tuple(frames))
    if isinstance(result, ModResult):
        return replace(result, script=script) if script is not result.script else result
    return script


def touched_names(mod: Modification) -> set[str]:
    """The scripts a modification names: its target (and base), and the actions of the steps it inserts,
    removes or anchors on; the action database adds their callers and callees."""
    names = {mod.target.functor}
    if mod.base is not None:
        names.add(mod.base.functor)
    if mod.on_steps:
        op = mod.op
        items = [op.new, op.old] if hasattr(op, "new") else [op.item]
        if mod.location.anchor is not None:
            items.append(mod.location.anchor)
        names.update(i.functor for i in items)
    return names


def _meta(msg: Message, predicate: str) -> dict:
    meta = msg.field("meta", dict, {})
    return {**meta, "predicate": predicate}


def learned_script(goal: Compound, catalog: Catalog) -> ActionScript:
    """The script ``learnAction(self,GOAL,steps(S1,...,Sn))`` teaches: one parameter per argument of GOAL
    (named after its type: ``obj``, ``obj2`` ...; typed by the type system), the steps lifted onto them."""
    if goal.functor != LEARN or len(goal.args) != 3:
        raise MalformedModificationError(f"expected learnAction(self,GOAL,steps(S1,...,Sn)), found {goal}")
    _, head, steps = goal.args
    if type(head) is not Compound:
        raise MalformedModificationError(f"the action to learn must be a goal such as wave(self,brad), found {head}")
    if type(steps) is not Compound or steps.functor != "steps" or not steps.args:
        raise MalformedModificationError(f"the steps must be steps(S1,...,Sn) with at least one step, found {steps}")
    types = catalog.types
    params, lift, seen = [], {}, {}
    for i, arg in enumerate(head.args):
        if type(arg) is Var:
            raise MalformedModificationError(f"argument {i + 1} of {head} must be a name, not a variable")
        if arg in lift:
            raise MalformedModificationError(f"{head} names {arg} twice; each argument becomes one parameter")
        ptype = types.type_of(arg, {}, where=f"argument {i + 1} of {head}")
        stem = {"agent": "act", "object": "obj"}.get(ptype, ptype)
        seen[stem] = seen.get(stem, 0) + 1
        pname = stem if seen[stem] == 1 else f"{stem}{seen[stem]}"
        params.append(Param(pname, ptype))
        lift[arg] = Var(pname)
    body = []
    for s in steps.args:
        if type(s) is not Compound:
            raise MalformedModificationError(f"a step must be an action such as graspObj(self,knife), found {s}")
        body.append(substitute(s, lift))
    return ActionScript(name=head.functor, params=tuple(params), steps=tuple(body))


def _step_changes(script: ActionScript) -> tuple[Change, ...]:
    return tuple(Change("insert", "steps", script.name, i, None, s) for i, s in enumerate(script.steps))


NEW = -1
"""The number the not yet stored version stands under while its reach is worked out."""


def reach(result: ModResult, decision: Decision, catalog: Snapshot) -> tuple[list[str], list[str]]:
    """Which scripts will run the new version, and which direct users keep an older one.

    A direct user runs the version its own since-seq resolves to (docs/scripts.md "Retain or overwrite"): after an overwrite the new
    version stands where the current one stood, so the users that called the current version call the new
    one; after a retain it is newer than every user, so they keep theirs. A script further up is reached
    when it calls the current version of a reached script. Returns ``(reached, kept)``, nearest first."""
    name = result.script.name
    if result.original is None:
        return [], []
    live = tuple(catalog.live_entries(name))
    after = live[:-1] + ((NEW, live[-1][1]),) if decision is Decision.OVERWRITE else live + ((NEW, (catalog.seq or 0) + 1),)
    reached, kept = [], []
    for user in catalog.users_of(name):
        as_of = catalog.since(user)
        if resolve(after, as_of) == NEW:
            reached.append(user)
        elif resolve(live, as_of) == resolve(after, as_of):
            kept.append(user)
    frontier = list(reached)
    while frontier:
        nxt = []
        for n in frontier:
            n_live = tuple(catalog.live_entries(n))
            for user in catalog.users_of(n):
                if user == name or user in reached:
                    continue
                if resolve(n_live, catalog.since(user)) == n_live[-1][0]:
                    reached.append(user)
                    nxt.append(user)
        frontier = nxt
    return reached, kept


def user_bindings(result: ModResult, affected: list[str], catalog: Catalog) -> dict[str, dict]:
    """How each script is spoken of: the changed one by the person's target; a user by unifying its call of
    an already grounded script with that script's grounded head (``exercise`` calls ``squat(?act)``, the
    person said ``squat(self)``: ``?act`` is ``self``). Parameters nothing grounds stay variables."""
    name = result.script.name
    heads = {name: substitute(result.script.head, result.binding)}
    out = {name: dict(result.binding)}
    for user in affected:
        script = catalog.lookup(user)
        binding: dict = {}
        for step in script.steps:
            head = heads.get(step.functor)
            if head is None:
                continue
            theta = unify(step, head)
            if theta:
                binding.update({k: v for k, v in theta.items() if k in set(script.variables) and k not in binding})
        out[user] = binding
        heads[user] = substitute(script.head, binding)
    return out


def consistency(result: ModResult, decision: Decision, catalog: Snapshot) -> tuple[list[Problem], list[str]]:
    """The problems the change introduces, in the changed script and in every script that will run the new
    version (:func:`reach`), grounded the way the person spoke; and the names checked."""
    name = result.script.name
    reached, _ = reach(result, decision, catalog)
    after = lambda n: result.script if n == name else catalog.lookup(n)  # noqa: E731
    report = check_change(result.original, result.script, catalog.lookup, after, reached)
    bindings = user_bindings(result, reached, catalog)
    problems = [ground_problem(p, bindings.get(p.script, {})) for p in report.problems]
    return problems, list(report.checked)


def problem_dict(p: Problem) -> dict:
    t = lambda x: str(x) if x is not None else None  # noqa: E731
    return {"kind": p.kind, "script": p.script, "step_index": p.step_index, "step": t(p.step),
            "condition": t(p.condition), "broken_by": p.broken_by, "breaker": t(p.breaker)}


def _outcome(result: ModResult, decision: Decision, version: int | None, replaced: int | None,
             catalog: Snapshot, seq: int | None, dry_run: bool = False, problems: list[Problem] = (),
             checked: list[str] = (), pending: bool = False) -> dict[str, Any]:
    name = result.script.name
    users = catalog.users_of(name) if result.original is not None else []
    reached, kept = reach(result, decision, catalog) if decision is not Decision.UNCHANGED else ([], [])
    return {"decision": decision.value, "name": name, "version": version, "replaced": replaced,
            "changed": decision is not Decision.UNCHANGED, "dry_run": dry_run, "pending": pending,
            "predicate": str(result.modification) if result.modification is not None else None,
            "changes": [change_to_dict(c) for c in result.changes], "path": list(result.path),
            "binding": {str(k): str(v) for k, v in result.binding.items()},
            "based_on": result.based_on.name if result.based_on is not None else None,
            "users": users, "affected": reached, "kept": kept,
            "problems": [problem_dict(p) for p in problems], "checked": list(checked), "seq": seq,
            "before": codec.to_dict(result.original) if result.original is not None else None,
            "after": codec.to_dict(result.script)}
