"""The action database: the robot's scripts and primitives, on the bus.

The component owns the kernel's :class:`~minidiarc.agent.store.ScriptStore` (one writer: it holds the
store's lock) and answers lookups over it: by name and argument types (the newest live version whose
signature fits), by effect (success post-conditions unified with a formula), listings, versions and
history. It also knows which primitives the body can actually perform: the body announces them when
it comes up (the actiondb asks it whenever the body's liveliness token appears, and listens to its
``primitives`` event), and they are marked ``performable``; a primitive the body announces without a
declaration in the store is known from the announcement alone.

Writing goes through :meth:`ActionDB.commit`, the last step of the modifier's fetch-copy-apply-compare-
store flow: the modifier fetches a ``catalog`` snapshot, applies the operators to its copy, decides, and
commits the new script together with the version it was made against; a commit against a version that
is no longer current is refused as a *conflict* (the modifier then starts again from a fresh snapshot),
so two concurrent changes are both applied and neither is lost. A commit is visible to the next lookup
at once and is durable before it is acknowledged (the store's journal): a change is made under the
component's lock, and its fsync is waited for after the lock is let go
(:meth:`~minidiarc.agent.store.ScriptStore.deferred_sync`), shared with the changes made meanwhile, so a
lookup never waits on the disk. A lookup may thus see a change a few milliseconds before it is durable;
its reply and its ``changed`` event come only once it is.

Every script in a reply is a :func:`~minidiarc.agent.codec.to_dict` dict.

Requests (body fields; replies):

=============  =====================================================  ==========================================
``lookup``     ``goal`` (a goal predicate) or ``name``; ``as_of``      ``found``, ``script``, ``version``, ``since``,
               (a store seq: resolve as a script written then would)   ``primitive``, ``performable``, ``known``, ``why``
``by_effect``  ``goal`` (a formula)                                    ``matches``: [{``script``, ``version``, ``binding``}]
``list``       --                                                      ``scripts``: [{``name``, ``head``, ``primitive``,
                                                                       ``performable``, ``steps``, ``versions``, ``script``}]
``versions``   ``name``; ``all`` (every version, not just live ones)   ``current``, ``versions``: [{``number``, ``seq``,
                                                                       ``event``, ``live``, ``since``, ``script``, ``meta``}]
``history``    ``name`` (optional)                                     ``records`` (journal records, oldest first)
``catalog``    ``around`` (optional: names; only their neighbourhood), ``seq``, ``types_digest``, ``types`` (left
               ``types_digest`` (optional: the digest of the types     out when the asker's digest is the
               the asker holds)                                        current one), ``scripts``, ``versions``,
                                                                       ``live`` ({name: [[number, since]]})
``commit``     ``script``, ``base`` (the version number it was made     ``committed``, ``conflict``, ``decision``,
               against, or null for a new name), ``meta``              ``version``, ``replaced``, ``current``, ``seq``
``undo``       ``name`` (optional: else the last change of any name)   ``kind``, ``name``, ``undone`` (the record),
                                                                       ``version`` (null: forgotten), ``forgotten``,
                                                                       ``script``, ``before``
``meet``       ``names`` (people met: agents from now on)                ``added``
``forget``     ``name``                                                 ``kind``, ``name``, ``forgotten``, ``before``
``use_version````name``, ``number`` (optional: the one before)         ``kind``, ``name``, ``version``, ``script``,
                                                                       ``before``
``primitives`` --                                                      ``declared``, ``announced``, ``performable``
``announce``   ``primitives``: [{``name``, ``params``: [types]}]       ``performable``
=============  =====================================================  ==========================================

Undo takes back the newest change a person asked for (not an import, not a script a transcript or test
set the store up with: ``meta.source``), and not one undone already, so each "undo that" goes one change
further back; the name's live versions become exactly what they were before it (the same version
numbers, the same file). Undoing the teaching of a new script forgets it (its history stays).

Events: ``actiondb/events/changed`` {``name``, ``version``, ``decision``, ``seq``, ``meta``} after each change.
"""

from __future__ import annotations

import hashlib
import json
import logging
import threading
from pathlib import Path
from typing import Any, Mapping

from minidiarc.agent import codec
from minidiarc.agent.component import Component, event_key
from minidiarc.agent.decision import Decision, decide
from minidiarc.agent.errors import MessageError, MinidiarcError, NotFoundError, StoreError, TypeCheckError
from minidiarc.agent.messages import Message
from minidiarc.agent.script import ActionScript, Param
from minidiarc.agent.store import ScriptStore, Version, seed_store, with_new_version
from minidiarc.agent.terms import NAME_RE, Compound, Term, Var
from minidiarc.agent.types import TypeSystem
from minidiarc.agent.vocabulary import ACTIONDB, BODY

log = logging.getLogger(__name__)

CHANGED = "changed"
"""The event topic of a change to the store."""


def default_db_dir(robot: str) -> Path:
    """``~/.local/share/minidiarc/<robot>/``, seeded from the shipped scripts (the common ones and the
    robot's own) on first use."""
    d = Path.home() / ".local" / "share" / "minidiarc" / robot
    seed_store(d, robot)
    return d


# --- argument types -----------------------------------------------------------------------------------

def argument_type(types: TypeSystem, arg: Term) -> str | None:
    """The type of a goal's argument, or None when it is a variable (fits anything)."""
    if type(arg) is Var:
        return None
    return types.type_of(arg, {}, where="the goal")


def fits(types: TypeSystem, script: ActionScript, goal: Compound) -> str | None:
    """None when ``goal``'s arguments fit ``script``'s parameters; else why not."""
    if len(goal.args) != len(script.params):
        return (f"{script.name} takes {len(script.params)} argument(s) "
                f"({', '.join(p.type for p in script.params)}), {goal} has {len(goal.args)}")
    for i, (arg, p) in enumerate(zip(goal.args, script.params)):
        try:
            got = argument_type(types, arg)
        except TypeCheckError as e:
            return str(e)
        if got is not None and not types.is_subtype(got, p.type):
            return f"argument {i + 1} of {goal} ({arg}) is of type {got}, {script.name} wants {p.type}"
    return None


def partial_binding(types: TypeSystem, script: ActionScript, goal: Compound) -> dict | None:
    """Bind the arguments of a goal that names only some of the parameters (``show(knife)``) to the
    first unbound parameter whose type each fits, in order; None when one fits none."""
    binding, free = {}, list(script.params)
    for arg in goal.args:
        try:
            got = argument_type(types, arg)
        except TypeCheckError:
            return None
        for p in free:
            if got is None or types.is_subtype(got, p.type):
                binding[p.var] = arg
                free.remove(p)
                break
        else:
            return None
    return binding


def live_entries(records: list[dict]) -> list[tuple[int, int]]:
    """The live versions ``[(number, since)]`` after a name's journal records, replayed by the store's
    rule (versions are numbered 1, 2, ... in record order; a restore sets the list)."""
    live: tuple = ()
    number = 0
    for rec in records:
        if rec["event"] == "restore":
            live = tuple(tuple(x) for x in rec["live"])
        else:
            number += 1
            live = with_new_version(live, number, rec["event"], rec["seq"])
    return list(live)


def _name(msg: Message, field: str = "name") -> str:
    name = msg.text(field)
    if not name or not all(ch.isalnum() or ch == "_" for ch in name):
        raise MessageError(f"{msg.kind} message: field {field!r} must be an action name, found {name!r}")
    return name


class ActionDB(Component):
    """The store of scripts and the register of performable primitives."""

    name = ACTIONDB
    workers = 4

    def __init__(self, db: str | Path, name: str | None = None, body: str = BODY, people=()):
        super().__init__(name)
        self.db = Path(db)
        self.people = tuple(people)
        """Names of persons the robot meets (its scene, roles, speakers): agents, besides the store's types."""
        self.body_name = body
        self.store: ScriptStore | None = None
        self._lock = threading.RLock()          # one writer at a time; readers see whole changes
        self._announced: dict[str, ActionScript] = {}
        self._performable: frozenset[str] = frozenset()
        self._watch = None
        self._dicts: dict[str, tuple[ActionScript, dict]] = {}
        """name -> (script, its codec dict): scripts are immutable, so a reply reuses the dict of a script
        it gave before (a listing or a catalog re-encodes only what changed since)."""
        self._listed: dict[str, tuple[tuple, dict]] = {}
        """name -> (what its listing item depends on, the item)."""

    # --- lifecycle ------------------------------------------------------------------------------

    def setup(self) -> None:
        self.store = ScriptStore.open(self.db)
        new = {p: "agent" for p in self.people if p not in self.store.types.constants}
        if new:
            self.store.types = self.store.types.with_constants(new)

    def teardown(self) -> None:
        if self.store is not None:
            self.store.close()
            self.store = None

    def start(self, bus) -> None:
        super().start(bus)
        try:
            bus.wait_alive(self.name, timeout=2.0)  # warms the liveliness tracker (see the modifier)
            self._watch = bus.watch_alive(self.body_name, self._on_body)
        except Exception:
            self.stop()
            raise

    def stop(self) -> None:
        if self._watch is not None:
            self._watch.close()
            self._watch = None
        super().stop()

    def requests(self):
        return {"lookup": self.lookup, "by_effect": self.by_effect, "list": self.list,
                "versions": self.versions, "history": self.history, "catalog": self.catalog,
                "commit": self.commit, "undo": self.undo, "forget": self.forget, "meet": self.meet, "use_version": self.use_version,
                "primitives": self.primitives, "announce": self.announce}

    def subscriptions(self):
        return {event_key(self.body_name, "primitives"): self._on_primitives_event}

    # --- the body's primitives ------------------------------------------------------------------

    def _on_body(self, name: str, alive: bool) -> None:
        if not alive:
            with self._lock:
                self._performable = frozenset()
            return
        try:
            info = self.call(self.body_name, "info", timeout=5.0)
        except MinidiarcError as e:
            log.warning("actiondb: the body came up but did not say what it can do: %s", e)
            return
        self._record_announcement(info.body.get("primitives", []))

    def _on_primitives_event(self, key: str, msg: Message) -> None:
        try:
            self._record_announcement(msg.body.get("primitives", []))
        except MinidiarcError as e:
            log.warning("actiondb: bad primitives announcement: %s", e)

    def _record_announcement(self, items) -> frozenset[str]:
        if not isinstance(items, list):
            raise MessageError(f"primitives must be a list of {{name, params}}, found {items!r}")
        names, announced = set(), {}
        for item in items:
            if not isinstance(item, Mapping) or not isinstance(item.get("name"), str):
                raise MessageError(f"a primitive must be {{name, params: [types]}}, found {item!r}")
            pname = item["name"]
            ptypes = item.get("params") or []
            if not isinstance(ptypes, list) or not all(isinstance(t, str) for t in ptypes):
                raise MessageError(f"primitive {pname}: params must be a list of type names, found {ptypes!r}")
            declared = self.store.lookup(pname) if self.store is not None else None
            if declared is not None and not declared.primitive:
                log.warning("actiondb: the body announces %s, which is a script here; ignored", pname)
                continue
            if declared is None:
                try:
                    announced[pname] = ActionScript(
                        name=pname, params=tuple(Param(f"p{i + 1}", t) for i, t in enumerate(ptypes)),
                        primitive=True, description="announced by the body")
                except MinidiarcError as e:
                    raise MessageError(f"primitive {pname}: {e}") from None
            names.add(pname)
        with self._lock:
            self._announced = announced
            self._performable = frozenset(names)
        return self._performable

    def announce(self, msg: Message):
        return {"performable": sorted(self._record_announcement(msg.field("primitives", list)))}

    def primitives(self, msg: Message):
        with self._lock:
            declared = sorted(n for n in self.store.names() if self.store.lookup(n).primitive)
            return {"declared": declared, "announced": sorted(self._announced),
                    "performable": sorted(self._performable)}

    # --- reading ----------------------------------------------------------------------------------

    def _dict(self, script: ActionScript) -> dict:
        """``codec.to_dict(script)``, made once per script (the dict is shared: replies never change it)."""
        cached = self._dicts.get(script.name)
        if cached is not None and cached[0] is script:
            return cached[1]
        d = codec.to_dict(script)
        self._dicts[script.name] = (script, d)
        return d

    def _script(self, name: str) -> ActionScript | None:
        return self.store.lookup(name) or self._announced.get(name)

    def _live(self, name: str) -> list[tuple[int, int]]:
        return self.store.live_entries(name)

    def lookup(self, msg: Message):
        as_of = msg.field("as_of", (int, type(None)), None)
        partial = msg.field("partial", bool, False)
        if "goal" in msg.body:
            goal = msg.formula("goal")
            name = goal.functor
        else:
            goal, name = None, _name(msg)
        with self._lock:
            store = self.store
            if name not in store:
                announced = self._announced.get(name)
                if announced is None:
                    return {"found": False, "known": False, "name": name,
                            "why": f"no script or primitive named {name!r}"}
                why = fits(store.types, announced, goal) if goal is not None else None
                if why:
                    return {"found": False, "known": True, "name": name, "why": why}
                return self._found(announced, None, 0, name, goal)
            whys = []
            for version, since in store.preferred(name, as_of):
                why = fits(store.types, version.script, goal) if goal is not None else None
                if why is None:
                    return self._found(version.script, version, since, name, goal)
                if partial and len(goal.args) < len(version.script.params):
                    binding = partial_binding(store.types, version.script, goal)
                    if binding is not None:
                        return self._found(version.script, version, since, name, binding=binding)
                whys.append(why)
            return {"found": False, "known": True, "name": name, "why": "; ".join(dict.fromkeys(whys))}

    def _found(self, script: ActionScript, version: Version | None, since: int, name: str,
               goal: Compound | None = None, binding: dict | None = None):
        if binding is None and goal is not None:
            binding = script.binding(goal)
        return {"found": True, "binding": {str(k): str(v) for k, v in (binding or {}).items()}, "known": True, "name": name, "script": self._dict(script),
                "version": version.number if version else 0, "since": since,
                "primitive": script.primitive, "performable": script.primitive and name in self._performable,
                "versions": len(self.store.live_versions(name)) if name in self.store else 1}

    def by_effect(self, msg: Message):
        goal = msg.formula("goal")
        with self._lock:
            matches = []
            for script, theta in self.store.by_effect(goal):
                params = set(script.variables)
                binding = {str(v): str(t) for v, t in theta.items() if v in params}
                matches.append({"script": self._dict(script), "version": self.store.current(script.name).number,
                                "binding": binding})
            return {"matches": matches}

    def list(self, msg: Message):
        with self._lock:
            out = []
            for name in sorted(set(self.store.names()) | set(self._announced)):
                s = self._script(name)
                key = (s, s.primitive and name in self._performable,
                       len(self.store.live_entries(name)) if name in self.store else 1)
                cached = self._listed.get(name)
                if cached is None or cached[0][0] is not s or cached[0][1:] != key[1:]:
                    cached = self._listed[name] = (key, {"name": name, "head": str(s.head), "primitive": s.primitive,
                                                         "performable": key[1], "steps": len(s.steps),
                                                         "versions": key[2], "script": self._dict(s)})
                out.append(cached[1])
            return {"scripts": out}

    def versions(self, msg: Message):
        name = _name(msg)
        every = msg.field("all", bool, False)
        with self._lock:
            if not self.store.known(name):
                raise NotFoundError(f"no script named {name!r}")
            current = self.store.current(name) if name in self.store else None
            live = dict(self._live(name))
            chosen = self.store.all_versions(name) if every or current is None else self.store.live_versions(name)
            return {"name": name, "current": current.number if current is not None else None,
                    "versions": [{"number": v.number, "seq": v.seq, "event": v.event, "live": v.number in live,
                                  "since": live.get(v.number), "script": codec.to_dict(v.script),
                                  "meta": _jsonable(v.meta)} for v in chosen]}

    def history(self, msg: Message):
        name = _name(msg) if "name" in msg.body else None
        with self._lock:
            return {"records": [_jsonable(r) for r in self.store.history(name)]}

    def catalog(self, msg: Message):
        """Everything the operators need: the types and the current scripts, at one seq. With
        ``around`` (names), only the scripts a change to those can touch (the store's neighbourhood:
        callers and callees, transitively), so a modification's copy does not grow with the store."""
        around = msg.field("around", (list, type(None)), None)
        if around is not None and not all(isinstance(n, str) for n in around):
            raise MessageError("catalog: 'around' must be a list of script names")
        held = msg.field("types_digest", (str, type(None)), None)
        with self._lock:
            store = self.store
            names = sorted(store.neighbourhood(around)) if around is not None else store.names()
            names = [n for n in names if store.lookup(n) is not None]
            scripts = [self._dict(store.lookup(n)) for n in names]
            scripts += [self._dict(s) for n, s in sorted(self._announced.items())]
            types, digest = self._types_dict()
            out = {"seq": store.seq, "types_digest": digest, "scripts": scripts,
                   "versions": {n: store.current(n).number for n in names},
                   "live": {n: [list(x) for x in store.live_entries(n)] for n in names},
                   "complete": around is None}
            if held != digest:             # the asker has not got these types yet: ~1 KB it need not get again
                out["types"] = types
            return out

    def _types_dict(self) -> tuple[dict, str]:
        """The store's types as a dict and its digest, made once per TypeSystem (immutable) rather than
        per catalog."""
        cached = getattr(self, "_types_cache", None)
        if cached is None or cached[0] is not self.store.types:
            d = self.store.types.to_dict()
            digest = hashlib.sha256(json.dumps(d, sort_keys=True).encode()).hexdigest()[:32]
            cached = self._types_cache = (self.store.types, d, digest)
        return cached[1], cached[2]

    # --- writing ----------------------------------------------------------------------------------

    def commit(self, msg: Message):
        script = codec.from_dict(msg.field("script", dict), "the committed script")
        base = msg.field("base", (int, type(None)))
        meta = msg.field("meta", dict, {})
        with self.store.deferred_sync(), self._lock:
            store = self.store
            current = store.current(script.name) if script.name in store else None
            now = current.number if current else None
            if now != base:
                return {"committed": False, "conflict": True, "current": now, "seq": store.seq,
                        "why": f"{script.name} is at version {now}, the change was made against {base}"}
            decision = decide(current.script if current else None, script)
            if decision is Decision.UNCHANGED:
                return {"committed": False, "conflict": False, "decision": decision.value,
                        "version": now, "replaced": now, "current": now, "seq": store.seq}
            version = store.add(script, dict(meta))
            out = {"committed": True, "conflict": False, "decision": decision.value, "version": version.number,
                   "replaced": now, "current": version.number, "seq": store.seq}
        self._changed(script.name, version.number, decision.value, meta)
        return out

    def undo(self, msg: Message):
        """Undo the last change people asked for (of one name, or of any): the name's live versions go
        back to exactly what they were before it. Undoing again goes further back (an undo is not itself
        undone); undoing the teaching of a new script forgets it."""
        name = _name(msg) if "name" in msg.body else None
        with self.store.deferred_sync(), self._lock:
            store = self.store
            last = last_undoable(store.history(name, imports=False))     # an import is never undone
            if last is None:
                if name is not None and not store.known(name):
                    raise NotFoundError(f"no script named {name!r}")
                raise StoreError("there is no change to undo" if name is None
                                 else f"{name} is as it was first stored; there is nothing to undo")
            target = last["name"]
            before = live_entries([r for r in store.history(target) if r["seq"] < last["seq"]])
            previous = store.current(target) if target in store else None
            version = store.restore(target, before, {"undo": last["seq"], **_caller_meta(msg)})
        number = version.number if version is not None else None
        self._changed(target, number or 0, "restore", {"undo": last["seq"]})
        return {"kind": "undo", "name": target, "undone": _jsonable(last), "version": number,
                "forgotten": version is None, "script": codec.to_dict(version.script) if version else None,
                "before": codec.to_dict(previous.script) if previous is not None else None}

    def meet(self, msg: Message):
        """People met while the robot runs (a new speaker): known as agents from now on; the store's own
        constants are never retyped."""
        names = msg.field("names", list, [])
        if not all(isinstance(n, str) and n and NAME_RE.match(n) and n == n.lower() for n in names):
            raise MessageError(f"meet: names must be lower-case names, found {names!r}")
        with self._lock:
            new = {n: "agent" for n in names if n not in self.store.types.constants}
            if new:
                self.store.types = self.store.types.with_constants(new)
        return {"added": sorted(new)}

    def forget(self, msg: Message):
        """Forget a script ("forget how to nod"): lookups find it no more; its history stays, and an undo
        brings it back."""
        name = _name(msg)
        with self.store.deferred_sync(), self._lock:
            store = self.store
            if name not in store:
                raise NotFoundError(f"no script named {name!r}")
            previous = store.current(name)
            if previous.script.primitive:
                raise StoreError(f"{name} is a basic action of the body; it cannot be forgotten")
            store.restore(name, [], {"forget": True, **_caller_meta(msg)})
        self._changed(name, 0, "restore", {"forget": True})
        return {"kind": "forget", "name": name, "version": None, "forgotten": True, "script": None,
                "before": codec.to_dict(previous.script)}

    def use_version(self, msg: Message):
        name = _name(msg)
        number = msg.field("number", (int, type(None)), None)
        with self.store.deferred_sync(), self._lock:
            store = self.store
            current = store.current(name)
            if number is None:  # the other live version; else the newest older one; else the newest other
                live = [n for n, _ in self._live(name) if n != current.number]
                others = [v.number for v in store.all_versions(name) if v.number != current.number]
                older = [n for n in others if n < current.number]
                pick = live or older or others
                if not pick:
                    raise StoreError(f"{name} has only one version")
                number = pick[-1]
            if number == current.number:
                return {"kind": "use_version", "name": name, "version": number,
                        "script": codec.to_dict(current.script), "unchanged": True}
            version = store.make_current(name, number, _caller_meta(msg))
        self._changed(name, version.number, "restore", {"use_version": number})
        return {"kind": "use_version", "name": name, "version": version.number, "replaced": current.number,
                "script": codec.to_dict(version.script), "before": codec.to_dict(current.script)}

    def _changed(self, name: str, version: int, decision: str, meta: Mapping) -> None:
        try:
            self.emit(CHANGED, CHANGED, {"name": name, "version": version, "decision": decision,
                                         "seq": self.store.seq, "meta": _jsonable(dict(meta))})
        except MinidiarcError as e:
            log.warning("actiondb: could not publish the change of %s: %s", name, e)


def is_undo(rec: Mapping) -> bool:
    return rec.get("event") == "restore" and "undo" in (rec.get("meta") or {})


def asked_for(rec: Mapping) -> bool:
    """A change a person (or a program acting for one) asked for, as opposed to the scripts a store was
    set up with: an import, or a script a transcript or test brings along (``meta.source``)."""
    return rec.get("event") != "import" and "source" not in (rec.get("meta") or {})


def last_undoable(records: list[dict]) -> dict | None:
    """The newest record that an undo would take back: asked for, not an undo itself, not undone yet."""
    undone = {r["meta"]["undo"] for r in records if is_undo(r)}
    for rec in reversed(records):
        if not is_undo(rec) and rec["seq"] not in undone and asked_for(rec):
            return rec
    return None


def _caller_meta(msg: Message) -> dict:
    meta = msg.body.get("meta")
    return dict(meta) if isinstance(meta, Mapping) else {}


def _jsonable(value: Any) -> Any:
    if isinstance(value, Mapping):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, (str, int, float, bool)) or value is None:
        return value
    return str(value)
