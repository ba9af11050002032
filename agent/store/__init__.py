"""The script store: a directory of script files, with versions, history and crash-safe writes.

Layout of a store directory::

    DIR/<name>.yaml              the current version of each script, in the script file format
    DIR/types.yaml               optional; without it the shipped types apply
    DIR/.minidiarc/journal.jsonl append-only history: one JSON record per event, fsynced before it is
                                 acknowledged; the authority once it exists
    DIR/.minidiarc/lock          held (flock) by the one process that may write

A plain directory of YAML files is a store too: its files are imported as version 1 when it is first
opened for writing. The store is a :class:`~.catalog.Catalog` (versions, live versions, resolution for
callers, the callers index) kept in its :mod:`~.journal`, with its files written by a
:mod:`~.writer` thread and an :mod:`~.effects` index for lookup by effect.

Durability is the journal's: a change is acknowledged once its record is fsynced, by an fsync it
shares with the changes other threads make at the same time (group commit). Changes are made one at a
time (the caller serialises them: the action database's lock); with :meth:`ScriptStore.deferred_sync`
the wait for the disk happens after the caller lets go of its lock, so readers see a change in memory a
few milliseconds before it is durable, while nobody is told of it before. Once durable, its
script file is replaced atomically (temporary file, rename), so readers see it old or new, never
half, but without an fsync of its own, and behind the reply: a thread of the store writes it
(:meth:`ScriptStore.flush` waits for it). A writer that closes writes and syncs the files and appends a
``clean`` marker, and an open that finds changes after the last marker (the writer died, or power was
lost) rewrites those files from the journal. A torn last journal line (never acknowledged) is dropped.
"""

from __future__ import annotations

import fcntl
import os
import marshal
import threading
import time
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from .. import codec
from ..decision import Decision, decide
from ..errors import (FormulaSyntaxError, MinidiarcError, NotFoundError, ScriptFileError, StoreError,
                      StoreLockedError, TypeCheckError, UnknownNameError)
from ..modification import Modification
from ..operators import ModResult, apply_modification
from ..script import CONDITION_KINDS, ActionScript
from ..terms import Compound, is_ground, parse_formula
from ..typecheck import check_formula, check_script, check_step
from ..types import TypeSystem, load_types, shipped_types_path
from .catalog import Catalog, MemoryCatalog, Version, resolve, with_new_version
from .effects import EffectIndex, first_unifier
from .journal import CLEAN, JOURNAL, Journal, Replay, cut_torn_tail, encode, replay
from .writer import FileWriter, atomic_write, fsync_dir, remove_stale_temporaries, sync_files

__all__ = ["CLEAN", "JOURNAL", "META_DIR", "Catalog", "MemoryCatalog", "StoredChange", "ScriptStore", "Version",
           "atomic_write", "copy_store", "fsync_dir", "resolve", "seed_store", "shipped_db_path",
           "with_new_version"]

META_DIR = ".minidiarc"


@dataclass(frozen=True)
class StoredChange:
    """What one modification did to the store (a body's result is :class:`minidiarc.sim.Outcome`)."""
    result: ModResult
    decision: Decision
    version: Version | None          # the version stored (None when nothing changed)
    replaced: Version | None         # the live version it overwrote or retained beside


class _Restore:
    """A restore record of the history (packed, as a version's record is)."""

    __slots__ = ("name", "seq", "_packed")
    event = "restore"

    def __init__(self, name: str, seq: int, record: dict):
        self.name, self.seq, self._packed = name, seq, marshal.dumps(record)

    @property
    def record(self) -> dict:
        return marshal.loads(self._packed)


class ScriptStore(Catalog):
    """Scripts by name, their versions, and lookup by effect, kept in a store directory."""

    def __init__(self, types: TypeSystem, directory: Path):
        super().__init__(types, callers=False)     # the callers index is built when first asked for
        self.directory = directory
        self._effects = EffectIndex()
        self._history: list[Version | _Restore] = []
        self._dirty: set[str] = set()          # files written since the last sync (as far as flush has seen)
        self._since_clean: set[str] = set()    # names changed in the journal since its last clean close
        self._files: FileWriter | None = None  # writes the script files behind the journal, from the first change
        self._journal: Journal | None = None
        self._lock = None
        self._deferring = threading.local()   # .ticket: this thread's newest unsynced write, in deferred_sync
        self._filing = threading.Lock()
        self._unfiled: list[tuple[int, str, ActionScript | None]] = []   # (ticket, name, script) not yet durable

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
                store._journal = Journal(journal)
                if fresh:
                    store._journal.append(b"".join(map(encode, fresh)))
                store._repair_files()
                remove_stale_temporaries(d)
        except BaseException:
            store._close(mark_clean=False)
            raise
        return store

    def _replay(self, path: Path, repair: bool) -> None:
        replayed = Replay()
        for n, _, rec in replay(path, replayed):
            try:
                self._apply(rec)
            except (ValueError, KeyError, TypeError, MinidiarcError) as e:
                raise StoreError(f"{path}:{n}: corrupt journal record ({e})") from None
        self._since_clean = replayed.unsettled
        if repair and replayed.torn_at is not None:
            cut_torn_tail(path, replayed.torn_at)

    def flush(self) -> None:
        """Wait until every script file agrees with the journal (the files are written behind it).

        A file that could not be written is tried once more, from the current version; if it fails
        again, StoreError names it (the journal has the change: the next open rewrites the file). A
        change another thread has written but not waited for yet is synced first."""
        journal = self._journal
        if journal is not None and self._unfiled:
            self._settle(journal, journal.written)
        if self._files is not None:
            self._flush(self._files)

    def _flush(self, files: FileWriter) -> None:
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
            journal = self._journal
            if journal is not None and journal.writable and self._unfiled:
                try:
                    self._settle(journal, journal.written)
                except StoreError:
                    pass    # the journal broke: no clean marker below, so the next open checks the files
            files, self._files = self._files, None
            if files is not None:
                try:
                    self._flush(files)
                except StoreError as e:
                    error = e
                finally:
                    files.stop()
            journal = self._journal
            if (mark_clean and journal is not None and journal.writable and error is None
                    and (self._dirty or self._since_clean)):
                try:
                    sync_files(self.directory, self._dirty)
                    self._dirty.clear()
                    self._since_clean.clear()
                    journal.mark_clean()
                except OSError:
                    pass   # no marker: the next open checks the files of every change since the last one
        finally:
            if self._journal is not None:
                self._journal.close()
            if self._lock is not None:
                try:
                    self._lock.close()
                except OSError:
                    pass
            self._journal = self._lock = None
        if error is not None:
            raise error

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

    def history(self, name: str | None = None, *, imports: bool = True) -> list[dict]:
        """The journal records (of one name, or all), oldest first; without ``imports``, the records of
        scripts taken from files are left out (only they are unpacked in a store that was imported)."""
        return [e.record for e in self._history
                if (name is None or e.name == name) and (imports or e.event != "import")]

    def by_effect(self, goal: Compound, limit: int | None = None) -> list[tuple[ActionScript, dict]]:
        """Current scripts whose success post-conditions unify with ``goal``, newest change first,
        with the unifiers; at most ``limit`` of them. Only the scripts returned are decoded: the
        index (:mod:`~.effects`) names the candidates, and one that only *may* unify has its
        post-conditions parsed and unified before it is decoded."""
        out: list[tuple[ActionScript, dict]] = []
        if limit is not None and limit <= 0:
            return out
        seen = set()
        ground = None                   # whether the goal is without variables, once it matters
        for name, sure in self._effects.candidates(goal):
            if name in seen:
                continue
            seen.add(name)
            version = self._live[name][-1][0]
            if sure:                    # a flat post-condition unifies with the goal of constants
                theta = first_unifier(version.script.post, goal, True)
            else:
                ground = is_ground(goal) if ground is None else ground
                theta = first_unifier(self._posts(version), goal, ground)
            if theta is not None:
                out.append((version.script, theta))
                if limit is not None and len(out) >= limit:
                    break
        return out

    @staticmethod
    def _posts(version: Version) -> list[Compound]:
        """The success post-conditions, parsed without decoding the rest of the script: the script's
        own, in its order, so the first that unifies is its (a text that does not parse: decoding it
        raises the error that says where)."""
        if version.decoded:
            return list(version.script.post)
        try:
            return [parse_formula(t) for t in version.post_texts]
        except (FormulaSyntaxError, TypeError):
            version.script      # raises the error that names the version and the text
            raise

    # --- changing ---------------------------------------------------------------------------------

    def modify(self, mod: Modification, meta: dict | None = None, *, dry_run: bool = False) -> StoredChange:
        """Apply a modification and store the result by the retain-or-overwrite rule (docs/scripts.md "Retain or overwrite")."""
        result = apply_modification(mod, self)
        decision = decide(result.original, result.script)
        replaced = self.current(result.script.name) if result.original is not None else None
        if decision is Decision.UNCHANGED or dry_run:
            return StoredChange(result, decision, None, replaced)
        meta = dict(meta or {})
        meta.setdefault("predicate", str(mod))
        version = self._commit(result.script, decision.value, meta)
        return StoredChange(result, decision, version, replaced)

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
        self._persist({"event": "restore", "name": name, "live": [list(x) for x in live], "meta": meta})
        return self.current_or_none(name)

    def make_current(self, name: str, number: int, meta: dict | None = None) -> Version:
        """Use an older version again: it becomes current (stays where it was if it is live)."""
        self.version(name, number)
        now = self.live_entries(name)
        live = [x for x in now if x[0] != number]
        since = next((s for n, s in now if n == number), self.seq + 1)
        return self.restore(name, live + [(number, since)], meta)

    # --- internals --------------------------------------------------------------------------------

    def _commit(self, script: ActionScript, event: str, meta: dict) -> Version:
        meta.setdefault("time", time.time())
        self._persist({"event": event, "name": script.name, "script": codec.to_dict(script), "meta": meta},
                      script)
        return self.current(script.name)

    def _persist(self, rec: dict, script: ActionScript | None = None) -> None:
        """Write the record to the journal, apply it in memory, and (unless this thread defers it, see
        :meth:`deferred_sync`) wait until it is durable; its script file is queued once it is. A record
        that cannot be written leaves memory as it was and the store closed for writing (StoreError); one
        whose fsync fails leaves the store closed for writing too, with the change in memory but never
        acknowledged (StoreError)."""
        journal = self._journal
        if journal is None or not journal.writable:
            raise StoreError(journal.broken if journal is not None and journal.broken
                             else f"store {self.directory} is open read-only")
        rec["seq"] = self.seq + 1
        ticket = journal.write(encode(rec))
        self._apply(rec, script)
        with self._filing:
            self._unfiled.append((ticket, rec["name"], self.lookup(rec["name"])))
        if getattr(self._deferring, "ticket", None) is None:
            self._settle(journal, ticket)
        else:
            self._deferring.ticket = ticket

    @contextmanager
    def deferred_sync(self):
        """Changes this thread makes inside the block return once they are in memory and written to the
        journal, before they are durable; leaving the block waits until they are (StoreError if the
        journal broke first). So a caller that serialises its changes under a lock of its own can let go
        of the lock before the disk is waited for, and its readers never wait on an fsync; changes made
        at once by several threads share one fsync (:class:`~.journal.Journal`).

        What a reader may see: a change from the moment it is in memory, a few milliseconds before it is
        durable. It must not be acknowledged (replied to, announced) before the block is left: if the
        fsync fails, the change stays in memory, the store refuses writes, and the next open has it only
        if its record reached the disk whole."""
        if getattr(self._deferring, "ticket", None) is not None:     # nested: the outer block waits
            yield
            return
        self._deferring.ticket = 0
        try:
            yield
        finally:
            ticket, self._deferring.ticket = self._deferring.ticket, None
            if ticket:
                self._settle(self._journal, ticket)

    def _settle(self, journal: Journal | None, ticket: int) -> None:
        """Wait until the journal has ``ticket`` durably, then queue the script files of every durable
        change not queued yet, oldest first (a file never shows a change the journal could lose, and
        a newer change to a name is never overtaken by an older one)."""
        if journal is None:
            raise StoreError(f"store {self.directory} was closed before a change was stored")
        journal.sync(ticket)
        with self._filing:
            unfiled, n = self._unfiled, 0
            while n < len(unfiled) and unfiled[n][0] <= ticket:
                n += 1
            if not n:
                return
            if self._files is None:
                self._files = FileWriter(self.directory)
            for _, name, script in unfiled[:n]:
                self._files.put(name, script)
            del unfiled[:n]

    def _apply(self, rec: dict, script: ActionScript | None = None) -> None:
        """Apply one journal record to the catalog (``script``: its script, decoded already)."""
        name, event, seq = rec["name"], rec["event"], rec["seq"]
        if type(name) is not str or type(event) is not str or type(seq) is not int:
            raise ValueError("name, event or seq of the wrong type")
        if event == "restore":
            self.set_live(name, rec["live"], seq)
            self._history.append(_Restore(name, seq, rec))
            return
        if script is None and type(rec.get("script")) is not dict:
            raise StoreError(f"journal record {seq} for {name} has no script")
        versions = self._versions.get(name)
        number = versions[-1].number + 1 if versions else 1
        version = Version(name, number, seq, event, record=rec, script=script)
        self.add_version(version)
        self._history.append(version)

    def _current_changed(self, name: str, old: Version | None, new: Version | None) -> None:
        super()._current_changed(name, old, new)
        if old is not None:
            self._effects.remove(name, old.post_texts)
        if new is not None:
            self._effects.add(name, new.post_texts, self.seq)

    def _import_new_files(self, check: bool) -> list[dict]:
        """Scripts in files the journal does not know yet (a plain directory, or a file added by hand)."""
        live, versions, unsettled = self._live, self._versions, self._since_clean
        # names only, no Path per file. A file of a name the journal changed since its last clean close
        # is the journal's to repair, not a new script: a script forgotten just before a crash may still
        # have its file, which must not come back as an import.
        fresh = sorted(f for f in os.listdir(self.directory) if f.endswith(".yaml") and f != "types.yaml"
                       and f[:-5] not in live and not (f[:-5] in unsettled and f[:-5] in versions))
        loaded = [codec.load_with_map(self.directory / fname) for fname in fresh]
        records = []
        for script, _ in loaded:
            rec = {"event": "import", "name": script.name, "script": codec.to_dict(script),
                   "meta": {"file": f"{script.name}.yaml"}, "seq": self.seq + 1}
            self._apply(rec, script)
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
        for kind in CONDITION_KINDS:
            for i, f in enumerate(script.conditions(kind)):
                try:
                    check_formula(self.types, f, script.param_types, where=f"{kind} condition {f}")
                except TypeCheckError as e:
                    raise ScriptFileError(smap.path, smap.line(kind, i), str(e)) from None
        for i, step in enumerate(script.steps):
            try:
                try:      # the known names only serve the "did you mean" of an unknown one
                    check_step(step, script, self.types, self.lookup, ())
                except UnknownNameError:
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


def shipped_db_path() -> Path:
    from importlib import resources
    return Path(str(resources.files("minidiarc.scripts_db")))


def copy_store(src: str | Path, dst: str | Path, robot: str | None = None) -> Path:
    """A fresh store at ``dst`` holding ``src``'s current scripts (and its types file), and with ``robot``
    the scripts of ``src/<robot>/`` too: scripts are grouped by robot where they differ, and a robot's
    own version of a name wins over the common one."""
    import shutil
    src, dst = Path(src), Path(dst)
    dst.mkdir(parents=True, exist_ok=True)
    for p in src.glob("*.yaml"):
        shutil.copyfile(p, dst / p.name)
    if robot is not None:
        for p in (src / robot).glob("*.yaml"):
            shutil.copyfile(p, dst / p.name)
    return dst


def seed_store(db: str | Path, robot: str | None = None) -> int:
    """Make ``db`` a store, the one way every command that takes ``--db`` does it: a missing or empty
    directory is created and given the shipped scripts (the common ones, and with ``robot`` that robot's
    own); the number of scripts given, 0 when ``db`` already held a store (script files or a journal).
    A file, or a directory holding other things and no store, is refused: scripts are never scattered
    among someone's files."""
    d = Path(db).expanduser()
    if d.exists() and not d.is_dir():
        raise StoreError(f"{d} is a file, not a store directory")
    if d.is_dir():
        if any(d.glob("*.yaml")) or (d / META_DIR).exists():
            return 0
        if any(d.iterdir()):
            raise StoreError(f"{d} holds no scripts but is not empty: give a new or empty directory for a store")
    copy_store(shipped_db_path(), d, robot)
    return len([p for p in d.glob("*.yaml") if p.stem != "types"])
