"""The script store: a directory of script files, with versions, history and crash-safe writes.

Layout of a store directory::

    DIR/<name>.yaml              the current version of each script, in the script file format
    DIR/types.yaml               optional; without it the shipped types apply
    DIR/.minidiarc/journal.jsonl append-only history: one JSON record per event, fsynced before it is
                                 acknowledged; the authority once it exists
    DIR/.minidiarc/lock          held (flock) by the one process that may write

A plain directory of YAML files is a store too: its files are imported as version 1 when it is first
opened for writing. Every name has *live* versions — one, or several after a change that was retained
(DESIGN.md "Retain or overwrite") — and the newest live version is the name's *current* version. A
script written against an older version keeps resolving to it (:meth:`ScriptStore.resolve`).

Durability is the journal's: a change is acknowledged once its record is fsynced (one fsync). The
script file is then replaced atomically (temporary file, rename), so readers see it old or new, never
half, but without an fsync of its own, and behind the reply: a thread of the store writes it
(:meth:`ScriptStore.flush` waits for it). A writer that closes writes and syncs the files and appends a
``clean`` marker, and an open that finds changes after the last marker (the writer died, or power was
lost) rewrites those files from the journal. A torn last journal line (never acknowledged) is dropped.
"""

from __future__ import annotations

import fcntl
import json
import logging
import os
import re
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Iterator

from . import codec
from .decision import Decision, decide
from .errors import (FormulaSyntaxError, MinidiarcError, NotFoundError, ScriptFileError, StoreError, StoreLockedError,
                     TypeCheckError, UnknownNameError)
from .modification import Modification
from .operators import ModResult, apply_modification
from .script import ActionScript, check_script, check_step
from .terms import _FLAT, _NAME, Compound, Const, Var, _atom, is_negation, parse_formula, unify
from .types import TypeSystem, check_formula, load_types, shipped_types_path

log = logging.getLogger(__name__)

JOURNAL = "journal.jsonl"
CLEAN = "clean"
"""The journal record a writer appends when it closes with every file synced (it has no seq)."""
META_DIR = ".minidiarc"


class Version:
    """One stored version of a script, with why it exists.

    A version read from the journal keeps its plain-dict form and is decoded on first use, so opening
    a store of 100,000 scripts costs a JSON parse per record, not a formula parse per condition.
    """

    __slots__ = ("name", "number", "seq", "event", "meta", "_data", "_script", "_flat")

    def __init__(self, name: str, number: int, seq: int, event: str, meta: dict,
                 script: ActionScript | None = None, data: dict | None = None):
        self.name, self.number, self.seq, self.event, self.meta = name, number, seq, event, meta
        self._script, self._data = script, data
        self._flat = False      # every post text is a flat canonical compound (set by post_functors)

    @property
    def script(self) -> ActionScript:
        script = self._script
        if script is None:
            data = self._data
            if data is None:                 # another thread decoded it meanwhile
                return self._script
            try:
                script = codec.from_dict(data)
            except ScriptFileError:          # again, for the error that says which version it is
                script = codec.from_dict(data, f"version {self.number} of {self.name} (journal seq {self.seq})")
            self._script = script
            self._data = None
        return script

    def post_formulas(self) -> tuple[Compound, ...] | None:
        """The success post-conditions, parsed without decoding the whole script (None: the record's
        post-conditions are not well-formed, and only decoding it says why)."""
        if self._script is not None:
            return self._script.post.items
        try:
            posts = self._data.get("post") or ()
            return tuple(parse_formula(t) for t in posts) if isinstance(posts, list) else None
        except (FormulaSyntaxError, TypeError, AttributeError):
            return None

    def post_functors(self) -> list[tuple[str, bool]]:
        """The (predicate, negated) keys of the success post-conditions, without decoding the script.

        On the way it notes whether every post text is a flat canonical compound (one ``_FLAT`` match,
        at about the cost of reading the key off the text): by_effect then unifies a ground goal
        with them by comparing texts, and need not check each of them again."""
        if self._script is not None:
            return [_effect_key(f) for f in self._script.post]
        posts = self._data.get("post")
        if type(posts) is not list:
            return []
        keys, flat, match = [], True, _FLAT.match
        for t in posts:
            if type(t) is not str:
                flat = False
            elif (m := match(t)) is not None:
                keys.append((m.group(1), False))
            else:
                flat = False
                keys.append(_text_effect_key(t))
        self._flat = flat
        return keys

    def step_functors(self) -> set[str]:
        """The names the steps call, without decoding the script."""
        if self._script is not None:
            return {st.functor for st in self._script.steps}
        return {t.partition("(")[0].strip() for t in self._data.get("steps") or ()}

    def __repr__(self) -> str:
        return f"Version({self.name!r}, {self.number}, seq={self.seq}, {self.event})"


def _effect_key(f: Compound) -> tuple[str, bool]:
    if is_negation(f) and type(f.args[0]) is Compound:
        return (f.args[0].functor, True)
    return (f.functor, False)


_NEG_FLAT = re.compile(rf"not\(({_NAME})\([^()]*\)\)\Z")
"""``not(`` a flat compound ``)``, the common negated post-condition: its key needs no parse."""


def _text_effect_key(text: str) -> tuple[str, bool]:
    """:func:`_effect_key` of the formula ``text``, read off the text (a JSON parse per record is all
    opening a big store may cost). Rare negations (``not(?x)``, ``not(a,b)``, nested) are parsed, so the
    key is the decoded script's: the name is unindexed by that one after a lookup decoded it."""
    head, _, rest = text.partition("(")
    head = head.strip()
    if head != "not":
        return (head, False)
    m = _NEG_FLAT.match(text)
    if m is not None:
        return (m.group(1), True)
    try:
        return _effect_key(parse_formula(text))
    except FormulaSyntaxError:      # malformed: decoding it reports why; any key will do
        return (rest.partition("(")[0].strip(), True)


class _Undecided:
    """The answer of :func:`_text_unifier` when only parsing the texts can tell."""

    def __repr__(self) -> str:
        return "UNDECIDED"


UNDECIDED = _Undecided()


def _ground_goal(goal: Compound) -> tuple | None:
    """For a goal whose arguments are all constants, bare or under one ``not``: (negated, functor,
    constant names, constants, the goal under the ``not``), what :func:`_text_unifier` and
    :func:`_formula_unifier` compare post-conditions with; None for any other goal."""
    negated = is_negation(goal) and type(goal.args[0]) is Compound
    inner = goal.args[0] if negated else goal
    for a in inner.args:
        if type(a) is not Const:
            return None
    return (negated, inner.functor, tuple(a.name for a in inner.args), inner.args, inner)


def _formula_unifier(posts, ground: tuple) -> dict | None:
    """:func:`unify` of the goal ``ground`` describes with the first of the (parsed) ``posts`` that
    unifies, done for a goal of constants in one pass over each post's arguments: a constant must be the
    goal's, a variable is bound to it (consistently), a compound never unifies with a constant. The
    same unifier, bound in the same order (last argument first), as :func:`unify` gives."""
    negated, functor, names, consts = ground[0], ground[1], ground[2], ground[3]
    n = len(names)
    for f in posts:
        if negated:
            if f.functor != "not" or len(f.args) != 1:
                continue
            f = f.args[0]
            if type(f) is not Compound:
                if type(f) is Var:
                    return {f: ground[4]}
                continue
        if f.functor != functor or len(f.args) != n:
            continue
        theta: dict = {}
        args = f.args
        for i in range(n - 1, -1, -1):
            a = args[i]
            t = type(a)
            if t is Const:
                if a.name != names[i]:
                    break
            elif t is Var:
                b = theta.get(a)
                if b is None:
                    theta[a] = consts[i]
                elif b.name != names[i]:
                    break
            else:
                break
        else:
            return theta
    return None


def _text_unifier(texts, ground: tuple):
    """What unifying the goal ``ground`` describes with the post-condition texts gives, decided on the
    texts: the unifier with the first text that unifies, None when none does, or UNDECIDED.

    Exact for flat canonical texts (one ``_FLAT`` match: each argument a name or ``?name``) and for
    ``not(`` such a text ``)``: an argument unifies with the goal's constant when it is that constant
    or a variable, the same variable with the same constant everywhere. Anything else met before a
    text that unifies (nesting, spaces, a malformed text, ``not(?x)`` against a negated goal) is
    UNDECIDED, as is a list that is not one: the caller then parses, as before. Texts after the one
    that unifies are not looked at: the script found is decoded, which parses (and checks) them all.
    The unifier binds its variables in the order :func:`unify` does (last argument first), to the
    goal's own constants.
    """
    if type(texts) is not list:
        return UNDECIDED
    negated, functor = ground[0], ground[1]
    match = _FLAT.match
    for text in texts:
        if type(text) is not str:
            return UNDECIDED
        m = match(text)
        if m is None:
            if not text.startswith("not(") or text[-1] != ")" or (m := match(text, 4, len(text) - 1)) is None:
                return UNDECIDED
            if not negated:
                continue               # not(f(...)) against f(c,...) or not(c): never unifies
        elif negated:
            if m.group(1) == "not":
                return UNDECIDED       # not(?x) unifies with not(f(c,...)): left to unify
            continue
        f, args = m.groups()
        if f == functor and (theta := _args_unifier(args or "", ground)) is not None:
            return theta
    return None


def _args_unifier(args: str, ground: tuple) -> dict | None:
    """The unifier of the arguments of a flat canonical text (``args``, between its parentheses) with
    the goal's constants, or None: each is the constant, or a variable bound to it consistently."""
    names = ground[2]
    if not args:
        return None if names else {}
    args = args.split(",")
    n = len(names)
    if len(args) != n:
        return None
    bound: dict[str, int] = {}
    for i in range(n - 1, -1, -1):
        a = args[i]
        if a[0] == "?":
            j = bound.setdefault(a, i)
            if j != i and names[j] != names[i]:
                return None
        elif a != names[i]:
            return None
    consts = ground[3]
    return {_atom(a): consts[i] for a, i in bound.items()}


def _goal_sieve(goal: Compound) -> tuple | None:
    """For a compound goal with a variable somewhere (not a negation): (functor + "(", arity,
    ((position, constant name), ...)), what :func:`_may_unify` sifts texts with."""
    if goal.functor == "not":
        return None
    return (goal.functor + "(", len(goal.args), tuple((i, a.name) for i, a in enumerate(goal.args) if type(a) is Const))


def _may_unify(texts, sieve: tuple, flat: bool) -> bool:
    """False only when no text in ``texts`` can unify with the goal ``sieve`` describes: every text is
    a flat canonical compound (``flat``: known to be so) of another predicate or arity, or with another
    constant where the goal has one. Anything else says True, and is parsed and unified."""
    if type(texts) is not list:
        return True
    prefix, arity, consts = sieve
    start = len(prefix)
    for text in texts:
        if not flat and (type(text) is not str or _FLAT.match(text) is None):
            return True
        if not text.startswith(prefix):
            continue
        args = text[start:-1]
        args = args.split(",") if args else ()
        if len(args) != arity:
            continue
        for i, name in consts:
            a = args[i]
            if a != name and a[0] != "?":
                break
        else:
            return True
    return False


def _unify_posts(version: "Version", goal: Compound) -> dict | None:
    """The unifier of ``goal`` with the first of the version's success post-conditions that unifies
    (parsing them, or decoding the version when they are malformed, which raises the error)."""
    posts = version.post_formulas()
    if posts is None:
        posts = version.script.post.items
    for f in posts:
        theta = unify(f, goal)
        if theta is not None:
            return theta
    return None


@dataclass(frozen=True)
class Outcome:
    """What one modification did to the store."""
    result: ModResult
    decision: Decision
    version: Version | None          # the version stored (None when nothing changed)
    replaced: Version | None         # the live version it overwrote or retained beside


class MemoryCatalog:
    """A catalog held in memory only (the evaluation, tests, a scratch copy)."""

    def __init__(self, types: TypeSystem, scripts: Iterable[ActionScript] = ()):
        self.types = types
        self._scripts = {s.name: s for s in scripts}
        self._callers: dict[str, set[str]] | None = None     # callee -> callers, built when first asked

    def lookup(self, name: str) -> ActionScript | None:
        return self._scripts.get(name)

    def names(self) -> Iterable[str]:
        return self._scripts.keys()

    def put(self, script: ActionScript) -> None:
        old = self._scripts.get(script.name)
        self._scripts[script.name] = script
        callers = self._callers
        if callers is not None:
            if old is not None:
                for st in old.steps:
                    callers.get(st.functor, set()).discard(old.name)
            for st in script.steps:
                callers.setdefault(st.functor, set()).add(script.name)

    def callers_of(self, name: str) -> set[str]:
        """The names whose script has a step calling ``name`` (an index kept up to date by put)."""
        if self._callers is None:
            callers: dict[str, set[str]] = {}
            for s in self._scripts.values():
                for st in s.steps:
                    callers.setdefault(st.functor, set()).add(s.name)
            self._callers = callers
        return self._callers.get(name, ())


class _FileWriter:
    """The thread that writes a store's script files behind the journal.

    Writing a file (~0.2 ms) need not delay the reply to a change: the change is durable once its
    journal record is fsynced, and a file left stale by a crash is rewritten from the journal on the
    next open. Each name is queued with the script to write (scripts are immutable, so the thread never
    reads the store, which its owner changes under a lock of its own); a name queued again before its
    file is written is written once, newest. A file that cannot be written is logged and kept by name
    until it is written, for :meth:`ScriptStore.flush` to report.
    """

    def __init__(self, directory: Path):
        self.directory = directory
        self._cv = threading.Condition()
        self._pending: dict[str, ActionScript | None] = {}   # name -> script to write (None: remove the file)
        self._busy = False
        self._failed: dict[str, str] = {}                     # name -> why its file could not be written
        self._written: set[str] = set()                       # files written or removed, not yet taken
        self._thread: threading.Thread | None = None
        self._stopping = False
        self._fatal: str | None = None                         # what stopped the thread, if it died

    def put(self, name: str, script: ActionScript | None) -> None:
        with self._cv:
            self._pending[name] = script
            if self._thread is None:      # started on the first change, not by every open
                self._thread = threading.Thread(target=self._run, name=f"script files of {self.directory}",
                                                daemon=True)
                self._thread.start()
            self._cv.notify_all()

    def _run(self) -> None:
        cv = self._cv
        while True:
            with cv:
                while not self._pending and not self._stopping:
                    cv.wait()
                if not self._pending:
                    return
                name = next(iter(self._pending))
                script = self._pending.pop(name)
                self._busy = True
            path = self.directory / f"{name}.yaml"
            error = None
            try:
                if script is None:        # forgotten: its file goes (the journal keeps its versions)
                    path.unlink(missing_ok=True)
                else:
                    atomic_write(path, codec.dumps(script), durable=False)
            except BaseException as e:    # anything: the error must be told (and the thread go on if it can)
                error = f"{path}: {type(e).__name__}: {e}" if not isinstance(e, OSError) else f"{path}: {e}"
                log.error("store: could not write the script file %s", error, exc_info=not isinstance(e, OSError))
                if not isinstance(e, Exception):
                    with cv:
                        self._busy = False
                        self._failed[name] = error
                        self._fatal = error
                        cv.notify_all()
                    return                # told (logged, and by flush and close); the thread ends
            with cv:
                self._busy = False
                if error is None:
                    self._failed.pop(name, None)
                    self._written.add(name)
                else:
                    self._failed[name] = error
                cv.notify_all()

    def wait(self) -> dict[str, str]:
        """Block until every queued file is written; the files that could not be, by name."""
        with self._cv:
            while self._pending or self._busy:
                if self._thread is None or not self._thread.is_alive():
                    left = sorted(set(self._pending) | set(self._failed))
                    raise StoreError(f"the script file writer of {self.directory} stopped "
                                     f"({self._fatal or 'no error told'}) with "
                                     f"{', '.join(n + '.yaml' for n in left)} not written")
                self._cv.wait(1.0)
            return dict(self._failed)

    def taken(self) -> set[str]:
        """The names whose files were written (or removed) since the last call."""
        with self._cv:
            out, self._written = self._written, set()
            return out

    def stop(self) -> None:
        with self._cv:
            self._stopping = True
            self._cv.notify_all()
            thread = self._thread
        if thread is not None:
            thread.join()


class ScriptStore:
    """Scripts by name, their versions, and lookup by effect; persistent when it has a directory."""

    def __init__(self, types: TypeSystem, directory: Path | None = None):
        self.types = types
        self.directory = directory
        self._versions: dict[str, dict[int, Version]] = {}
        self._live: dict[str, list[tuple[int, int]]] = {}      # name -> [(version, since-seq)], current last
        self._history: list[dict] = []
        self._effects: dict[tuple[str, bool], dict[str, Version]] = {}  # (predicate, negated) -> name -> its
        #                                                    current version, oldest change first
        self._callers: dict[str, set[str]] | None = None              # callee -> callers, built when first asked
        self._dirty: set[str] = set()          # files written since the last sync (as far as flush has seen)
        self._since_clean: set[str] = set()    # names changed in the journal since its last clean close
        self._files: _FileWriter | None = None  # writes the script files behind the journal, from the first change
        self._seq = 0
        self._journal = None
        self._lock = None
        self._broken: str | None = None        # why the store can no longer be written, if it cannot

    # --- opening ----------------------------------------------------------------------------------

    @classmethod
    def open(cls, directory: str | Path, *, writable: bool = True, types: TypeSystem | None = None,
             check: bool = True) -> "ScriptStore":
        d = Path(directory)
        if not d.is_dir():
            raise StoreError(f"store directory {d} does not exist")
        if types is None:
            tpath = d / "types.yaml"
            types = load_types(tpath if tpath.exists() else shipped_types_path())
        store = cls(types, d)
        meta = d / META_DIR
        try:
            if writable:
                meta.mkdir(exist_ok=True)
                store._lock = open(meta / "lock", "a+")
                try:
                    fcntl.flock(store._lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
                except BlockingIOError:
                    raise StoreLockedError(f"store {d} is open for writing by another process") from None
            journal = meta / JOURNAL
            if journal.exists():
                store._replay(journal, repair=writable)
            fresh = store._import_new_files(check=check)
            if writable:
                store._journal = open(journal, "ab")
                if fresh:
                    store._append_many(fresh)
                store._repair_files()
                for stale in d.glob(".*.yaml.*.tmp"):   # a writer died between write and rename
                    stale.unlink(missing_ok=True)
        except BaseException:
            store._close(mark_clean=False)
            raise
        return store

    @classmethod
    def in_memory(cls, types: TypeSystem, scripts: Iterable[ActionScript] = (), check: bool = True) -> "ScriptStore":
        store = cls(types, None)
        scripts = list(scripts)
        for s in scripts:
            store._record_version(s.name, s, "import", {})
        if check:
            for s in scripts:
                check_script(s, types, store.lookup, store.names())
        return store

    def flush(self) -> None:
        """Wait until every script file agrees with the journal (the files are written behind it).

        A file that could not be written is tried once more, from the current version; if it fails
        again, StoreError names it (the journal has the change: the next open rewrites the file)."""
        if self._files is not None:
            self._flush(self._files)

    def _flush(self, files: _FileWriter) -> None:
        failed = files.wait()
        if failed:
            for name in failed:
                files.put(name, self.lookup(name))
            failed = files.wait()
        self._dirty |= files.taken()
        if failed:
            raise StoreError(f"could not write {len(failed)} script file(s): {'; '.join(failed.values())} "
                             f"(the journal has every change; the next open rewrites them)")

    def close(self) -> None:
        """Write the pending script files, sync them, mark the journal clean, and let go of the store.

        A file that could not be written leaves no clean marker, so the next open rewrites it from the
        journal; the StoreError naming it is raised once everything is closed."""
        self._close(mark_clean=True)

    def _close(self, mark_clean: bool) -> None:
        """``mark_clean=False``: an open that failed half-way (its repair of the files may not have
        run) lets go without claiming that the files agree with the journal."""
        error = None
        try:
            files, self._files = self._files, None
            if files is not None:
                try:
                    self._flush(files)
                except StoreError as e:
                    error = e
                finally:
                    files.stop()
            if mark_clean and self._journal is not None and error is None and (self._dirty or self._since_clean):
                try:
                    self._sync_files()
                    self._since_clean.clear()
                    self._journal.write(json.dumps({"event": CLEAN}).encode() + b"\n")
                    self._journal.flush()
                    os.fsync(self._journal.fileno())
                except OSError:
                    pass   # no marker: the next open checks the files of every change since the last one
        finally:
            for f in (self._journal, self._lock):
                if f is not None:
                    try:
                        f.close()
                    except OSError:
                        pass
            self._journal = self._lock = None
        if error is not None:
            raise error

    def _sync_files(self) -> None:
        for name in sorted(self._dirty):
            path = self.directory / f"{name}.yaml"
            try:
                fd = os.open(path, os.O_RDONLY)
            except FileNotFoundError:
                continue
            try:
                os.fsync(fd)
            finally:
                os.close(fd)
        if self._dirty:
            fsync_dir(self.directory)
        self._dirty.clear()

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc, tb):
        try:
            self.close()
        except StoreError:
            if exc_type is None:
                raise
            # an error is on its way out already; the writer logged the file it could not write

    # --- reading ----------------------------------------------------------------------------------

    def lookup(self, name: str) -> ActionScript | None:
        live = self._live.get(name)
        return self._versions[name][live[-1][0]].script if live else None

    def names(self) -> list[str]:
        return sorted(self._live)

    def __contains__(self, name: str) -> bool:
        return name in self._live

    def __len__(self) -> int:
        return len(self._live)

    def current(self, name: str) -> Version:
        live = self._live.get(name)
        if not live:
            raise NotFoundError(f"no script named {name!r}")
        return self._versions[name][live[-1][0]]

    def live_entries(self, name: str) -> list[tuple[int, int]]:
        """The live versions as ``[(number, since-seq)]``, oldest first (empty for an unknown or forgotten
        name): what :meth:`restore` takes back."""
        return list(self._live.get(name, ()))

    def known(self, name: str) -> bool:
        """Whether ``name`` has ever had a version (it may be forgotten now)."""
        return name in self._versions

    def live_versions(self, name: str) -> tuple[Version, ...]:
        """The versions in the database now, oldest first; the last is current."""
        self.current(name)
        return tuple(self._versions[name][n] for n, _ in self._live[name])

    def all_versions(self, name: str) -> tuple[Version, ...]:
        """Every version ever stored under ``name``, oldest first (overwritten and forgotten ones too)."""
        if name not in self._versions:
            raise NotFoundError(f"no script named {name!r}")
        return tuple(v for _, v in sorted(self._versions[name].items()))

    def version(self, name: str, number: int) -> Version:
        try:
            return self._versions[name][number]
        except KeyError:
            raise NotFoundError(f"{name} has no version {number}") from None

    def resolve(self, name: str, as_of: int | None = None) -> ActionScript | None:
        """The version a script written at ``as_of`` (a seq) calls: the newest live one no newer than it."""
        live = self._live.get(name)
        if not live:
            return None
        if as_of is not None:
            for number, since in reversed(live):
                if since <= as_of:
                    return self._versions[name][number].script
        return self._versions[name][live[-1][0]].script

    def since(self, name: str) -> int:
        """The seq a name's current version counts as written at (for resolving its own steps)."""
        return self._live[name][-1][1]

    def by_effect(self, goal: Compound, limit: int | None = None) -> list[tuple[ActionScript, dict]]:
        """Current scripts whose success post-conditions unify with ``goal``, newest change first,
        with the unifiers; at most ``limit`` of them.

        An effect has thousands of candidates in a big store, and most are not decoded: a goal of
        constants is unified with their texts (:func:`_text_unifier`), any other compound goal sifts
        them on the texts (:func:`_may_unify`) before parsing; only the scripts returned are decoded.

        Candidates are indexed by (predicate, negated): a post-condition negating a bare variable,
        ``not(?x)``, is found only by ``not(?y)``-style goals filed under the same key, and a goal
        ``not(?y)`` does not search every negated predicate (neither says what the robot achieves)."""
        out: list[tuple[ActionScript, dict]] = []
        if limit is not None and limit <= 0:
            return out
        candidates = self._effects.get(_effect_key(goal))
        if not candidates:
            return out
        ground = _ground_goal(goal)
        sieve = _goal_sieve(goal) if ground is None else None
        prefix = None if ground is None or ground[0] else ground[1] + "("
        start = len(prefix) if prefix else 0
        for version in reversed(candidates.values()):
            data = version._data
            if ground is None:
                if sieve is not None and data is not None and not _may_unify(data.get("post"), sieve, version._flat):
                    continue
                theta = _unify_posts(version, goal)
            elif data is None:                # decoded (data goes once the script is there)
                theta = _formula_unifier(version._script.post.items, ground)
            elif prefix and version._flat:    # texts known flat: _text_unifier's rule, inlined (the hot case);
                theta = None                  # only the texts of the goal's predicate can unify
                for text in data["post"]:
                    if text.startswith(prefix) and (theta := _args_unifier(text[start:-1], ground)) is not None:
                        break
            else:
                theta = _text_unifier(data.get("post"), ground)
                if theta is UNDECIDED:
                    theta = _unify_posts(version, goal)
            if theta is not None:
                out.append((version.script, theta))
                if limit is not None and len(out) >= limit:
                    break
        return out

    def callers_of(self, name: str) -> set[str] | None:
        """Current scripts calling ``name``, once the callers index exists (None before: building it
        reads every version, which a single change to a big store need not pay)."""
        if self._callers is None:
            return None
        return self._callers.get(name, ())

    def users_of(self, name: str) -> list[str]:
        """Current scripts that have a step calling ``name`` (from an index: no scan of the store)."""
        return sorted(self._callers_index().get(name, ()))

    def neighbourhood(self, names) -> set[str]:
        """Every script a change to ``names`` can touch or be checked against: the names, everything
        that calls them (transitively), and everything all of those call (transitively). The
        modifier's copy is this, not the whole store, so a change costs the same in a store of 100
        scripts or of 100,000."""
        callers = self._callers_index()
        up, stack = set(), [n for n in names if self._current_version(n) is not None]
        while stack:
            n = stack.pop()
            if n not in up:
                up.add(n)
                stack.extend(callers.get(n, ()))
        out, stack = set(), list(up)
        while stack:
            n = stack.pop()
            v = None if n in out else self._current_version(n)
            if v is None:
                continue
            out.add(n)
            stack.extend(v.step_functors())
        return out

    def _callers_index(self) -> dict[str, set[str]]:
        """callee -> the names whose current version calls it; built on first use (opening a big store
        stays a JSON parse), then kept up to date by every change."""
        if self._callers is None:
            self._callers = {}
            for name in self._live:
                for f in self._current_version(name).step_functors():
                    self._callers.setdefault(f, set()).add(name)
        return self._callers

    def history(self, name: str | None = None) -> list[dict]:
        """The journal records (of one name, or all), oldest first."""
        return [dict(r) for r in self._history if name is None or r["name"] == name]

    @property
    def seq(self) -> int:
        return self._seq

    # --- changing ---------------------------------------------------------------------------------

    def modify(self, mod: Modification, meta: dict | None = None, *, dry_run: bool = False) -> Outcome:
        """Apply a modification and store the result by the retain-or-overwrite rule (DESIGN.md)."""
        result = apply_modification(mod, self)
        decision = decide(result.original, result.script)
        replaced = self.current(result.script.name) if result.original is not None else None
        if decision is Decision.UNCHANGED or dry_run:
            return Outcome(result, decision, None, replaced)
        meta = dict(meta or {})
        meta.setdefault("predicate", str(mod))
        version = self._commit(result.script, decision.value, meta)
        return Outcome(result, decision, version, replaced)

    def add(self, script: ActionScript, meta: dict | None = None, *, check: bool = True) -> Version:
        """Teach a new script (or replace one wholesale): retain-or-overwrite against the current one."""
        if check:
            try:      # the known names only serve the "did you mean" of an unknown one: listing them is O(store)
                check_script(script, self.types, self.lookup, ())
            except UnknownNameError:
                check_script(script, self.types, self.lookup, self.names())
        original = self.lookup(script.name)
        if original is not None and original.primitive != script.primitive:
            raise StoreError(f"{script.name} is a {'primitive' if original.primitive else 'script'} already")
        decision = decide(original, script)
        if decision is Decision.UNCHANGED:
            return self.current(script.name)
        return self._commit(script, decision.value, dict(meta or {}))

    def restore(self, name: str, live: list[tuple[int, int]], meta: dict | None = None) -> Version | None:
        """Make ``live`` the name's live versions again (undo; "use the old way"). An empty ``live``
        forgets the name (undoing the teaching of a new script): lookups find nothing and its file goes,
        while its versions stay in the history."""
        if name not in self._versions:
            raise NotFoundError(f"no script named {name!r}")
        for number, _ in live:
            self.version(name, number)
        meta = dict(meta or {})
        meta.setdefault("time", time.time())
        rec = {"event": "restore", "name": name, "live": [list(x) for x in live], "meta": meta}
        self._persist([rec])
        return self._current_version(name)

    def make_current(self, name: str, number: int, meta: dict | None = None) -> Version:
        """Use an older version again: it becomes current (stays where it was if it is live)."""
        self.version(name, number)
        now = self._live.get(name, [])
        live = [x for x in now if x[0] != number]
        since = next((s for n, s in now if n == number), self._seq + 1)
        return self.restore(name, live + [(number, since)], meta)

    # --- internals --------------------------------------------------------------------------------

    def _commit(self, script: ActionScript, event: str, meta: dict) -> Version:
        meta.setdefault("time", time.time())
        rec = {"event": event, "name": script.name, "script": codec.to_dict(script), "meta": meta, "_script": script}
        self._persist([rec])
        return self.current(script.name)

    def _persist(self, records: list[dict]) -> None:
        """Journal (durable = acknowledged), then apply in memory, then queue the script files: the
        store's writer thread writes them after this returns. A journal that cannot be written leaves
        memory as it was and the store closed for writing (StoreError)."""
        if self.directory is not None and self._journal is None:
            raise StoreError(self._broken or f"store {self.directory} is open read-only")
        for i, rec in enumerate(records, 1):
            rec["seq"] = self._seq + i
        if self._journal is not None:
            self._append_many(records)
        for rec in records:
            self._apply_record(rec)
        if self._journal is not None:
            if self._files is None:
                self._files = _FileWriter(self.directory)
            for rec in records:
                self._files.put(rec["name"], self.lookup(rec["name"]))

    def _append_many(self, records: list[dict]) -> None:
        data = b"".join(json.dumps({k: v for k, v in r.items() if k != "_script"}, separators=(",", ":"),
                                   sort_keys=True).encode() + b"\n" for r in records)
        try:
            self._journal.write(data)
            self._journal.flush()
            os.fsync(self._journal.fileno())
        except OSError as e:
            # unacknowledged: a record that reached the disk whole may be replayed by the next open, a
            # torn one is dropped; this handle's position is unknown now, so it writes no more
            journal, self._journal = self._journal, None
            try:
                journal.close()
            except OSError:
                pass
            self._broken = (f"{self.directory / META_DIR / JOURNAL}: cannot write the journal "
                            f"({e.strerror or e}); nothing was changed, and the store must be opened "
                            f"again to be written")
            raise StoreError(self._broken) from None

    def _apply_record(self, rec: dict) -> None:
        name, event, seq = rec["name"], rec["event"], rec["seq"]
        self._seq = seq
        if name in self._live:
            self._unindex(name)
        if event == "restore":
            if rec["live"]:
                self._live[name] = [tuple(x) for x in rec["live"]]
            else:
                self._live.pop(name, None)
        else:
            versions = self._versions.setdefault(name, {})
            number = max(versions, default=0) + 1
            script = rec.pop("_script", None)
            data = rec.get("script") if script is None else None
            if script is None and not isinstance(data, dict):
                raise StoreError(f"journal record {seq} for {name} has no script")
            versions[number] = Version(name, number, seq, event, rec.get("meta", {}), script, data)
            live = self._live.setdefault(name, [])
            if event == "overwrite" and live:
                _, since = live.pop()
                live.append((number, since))
            else:
                live.append((number, seq))
        self._history.append(rec)
        self._index(name)

    def _record_version(self, name: str, script: ActionScript, event: str, meta: dict) -> None:
        rec = {"event": event, "name": name, "_script": script, "meta": meta, "seq": self._seq + 1}
        self._apply_record(rec)

    def _current_version(self, name: str) -> Version | None:
        live = self._live.get(name)
        return self._versions[name][live[-1][0]] if live else None

    def _index(self, name: str) -> None:
        v = self._current_version(name)
        if v is not None:
            for key in v.post_functors():
                self._effects.setdefault(key, {})[name] = v
            if self._callers is not None:
                for f in v.step_functors():
                    self._callers.setdefault(f, set()).add(name)

    def _unindex(self, name: str) -> None:
        v = self._current_version(name)
        if v is not None:
            for key in v.post_functors():
                self._effects.get(key, {}).pop(name, None)
            if self._callers is not None:
                for f in v.step_functors():
                    self._callers.get(f, set()).discard(name)

    def _replay(self, journal: Path, repair: bool) -> None:
        with open(journal, "rb") as f:
            data = f.read()
        cut = data.rfind(b"\n") + 1        # anything after the last newline is a torn, unacknowledged record
        lines = data[:cut].splitlines()
        try:  # one decode for the whole journal: a C-speed loop instead of 100,000 Python calls
            records = json.loads(b"[" + b",".join(lines) + b"]") if lines else []
        except ValueError:
            records = None
        if records is None or not all(isinstance(r, dict) for r in records):
            records = [self._decode_line(journal, n, raw) for n, raw in enumerate(lines, 1)]
        for n, rec in enumerate(records, 1):
            if rec.get("event") == CLEAN:
                self._since_clean.clear()
                continue
            self._since_clean.add(rec.get("name"))
            try:
                self._apply_record(rec)
            except (ValueError, KeyError, TypeError, MinidiarcError) as e:
                raise StoreError(f"{journal}:{n}: corrupt journal record ({e})") from None
        if repair and cut < len(data):
            with open(journal, "r+b") as f:
                f.truncate(cut)
                os.fsync(f.fileno())

    @staticmethod
    def _decode_line(journal: Path, n: int, raw: bytes) -> dict:
        try:
            rec = json.loads(raw)
        except ValueError as e:
            raise StoreError(f"{journal}:{n}: corrupt journal record ({e})") from None
        if not isinstance(rec, dict):
            raise StoreError(f"{journal}:{n}: corrupt journal record (not an object)")
        return rec

    def _import_new_files(self, check: bool) -> list[dict]:
        """Scripts in files the journal does not know yet (a plain directory, or a file added by hand)."""
        loaded = []
        live, versions, unsettled = self._live, self._versions, self._since_clean
        # names only: 100,000 Path objects sorted cost ~0.5 s. A file of a name the journal changed since
        # its last clean close is the journal's to repair, not a new script: a script forgotten just
        # before a crash may still have its file, which must not come back as an import.
        with os.scandir(self.directory) as entries:
            fresh = sorted(e.name for e in entries if e.name.endswith(".yaml") and e.name != "types.yaml"
                           and e.name[:-5] not in live
                           and not (e.name[:-5] in unsettled and e.name[:-5] in versions))
        for fname in fresh:
            script, smap = codec.load_with_map(self.directory / fname)
            loaded.append((script, smap))
        records = []
        for script, _ in loaded:
            rec = {"event": "import", "name": script.name, "_script": script,
                   "meta": {"file": f"{script.name}.yaml"}, "seq": self._seq + 1}
            self._apply_record(rec)
            rec["script"] = codec.to_dict(script)
            records.append(rec)
        if check:
            for script, smap in loaded:
                self._check_file(script, smap)
        return records

    def _check_file(self, script: ActionScript, smap: codec.SourceMap) -> None:
        try:
            for i, p in enumerate(script.params):
                self.types.require_type(p.type, where=f"parameter {p.name}")
        except TypeCheckError as e:
            raise ScriptFileError(smap.path, smap.line("params", i), str(e)) from None
        from .script import CONDITION_KINDS
        for kind in CONDITION_KINDS:
            for i, f in enumerate(script.conditions(kind)):
                try:
                    check_formula(self.types, f, script.param_types, where=f"{kind} condition {f}")
                except TypeCheckError as e:
                    raise ScriptFileError(smap.path, smap.line(kind, i), str(e)) from None
        for i, step in enumerate(script.steps):
            try:
                check_step(step, script, self.types, self.lookup, self.names())
            except TypeCheckError as e:
                raise ScriptFileError(smap.path, smap.line("steps", i), str(e)) from None

    def _repair_files(self) -> None:
        """Files of every change since the last clean close may be stale (the process died, or the
        machine lost power before the page cache reached the disk): make each agree with the journal."""
        for name in sorted(self._since_clean):
            path = self.directory / f"{name}.yaml"
            script = self.lookup(name)
            try:
                if script is None:
                    path.unlink(missing_ok=True)
                    continue
                text = codec.dumps(script)
                try:
                    if path.read_text(encoding="utf-8") == text:
                        continue
                except (OSError, UnicodeDecodeError):
                    pass
                atomic_write(path, text)
            except OSError as e:
                raise StoreError(f"{path}: cannot bring the script file up to date with the journal "
                                 f"({e.strerror or e})") from None
        if self._since_clean:
            try:
                fsync_dir(self.directory)
            except OSError as e:
                raise StoreError(f"{self.directory}: cannot sync the directory ({e.strerror or e})") from None


def atomic_write(path: Path, text: str, durable: bool = True) -> None:
    """Write a temporary file and rename it over ``path``: readers see the old file or the new, never
    half. ``durable`` also fsyncs the file and the directory, so the new file survives a power cut."""
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    data = text.encode("utf-8")
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC | os.O_CLOEXEC, 0o666)
    try:
        view = memoryview(data)
        while view:
            view = view[os.write(fd, view):]
        if durable:
            os.fsync(fd)
    finally:
        os.close(fd)
    os.replace(tmp, path)
    if durable:
        fsync_dir(path.parent)


def fsync_dir(directory: Path) -> None:
    dfd = os.open(directory, os.O_RDONLY)
    try:
        os.fsync(dfd)
    finally:
        os.close(dfd)


def shipped_db_path() -> Path:
    from importlib import resources
    return Path(str(resources.files("minidiarc.scripts_db")))


def copy_store(src: str | Path, dst: str | Path) -> Path:
    """A fresh store at ``dst`` holding ``src``'s current scripts (and its types file)."""
    import shutil
    src, dst = Path(src), Path(dst)
    dst.mkdir(parents=True, exist_ok=True)
    for p in src.glob("*.yaml"):
        shutil.copyfile(p, dst / p.name)
    return dst
