"""The catalog: scripts by name, every version of each, the live ones, which one a caller resolves to,
and who calls whom.

Every name has *live* versions — one, or several after a change that was retained (docs/scripts.md
"Retain or overwrite") — as ``(number, since)`` pairs, oldest first; the newest live version is the name's
*current* version. ``since`` is the seq a version counts as written at: a script written at seq ``s``
calls the newest live version of each name no newer than ``s`` (:func:`resolve`), so callers written
against a retained original keep it, while a person's new goal gets the current version. An overwrite
takes the place, and the since, of the version it replaces.

One class serves the store (which adds persistence), the in-memory catalog of the evaluation and the
tests (:class:`MemoryCatalog`), and the modifier's snapshot of the action database.
"""

from __future__ import annotations

import marshal
import sys
from typing import Iterable

from .. import codec
from ..errors import NotFoundError, ScriptFileError
from ..script import ActionScript
from ..types import TypeSystem

Live = tuple[tuple, ...]
"""``((version, since), ...)``, oldest first: the version as its number, or (in a catalog) itself."""


def resolve(live: Live, as_of: int | None):
    """The live version a script written at ``as_of`` calls: the newest one no newer than it, else the
    newest (None: nothing is live)."""
    if not live:
        return None
    if as_of is not None:
        for number, since in reversed(live):
            if since <= as_of:
                return number
    return live[-1][0]


def with_new_version(live: Live, version, event: str, seq: int) -> Live:
    """The live versions once ``version`` is stored at ``seq``: an overwrite stands where the current
    version stood (with its since), anything else is added as the newest."""
    if event == "overwrite" and live:
        return live[:-1] + ((version, live[-1][1]),)
    return live + ((version, seq),)


class Version:
    """One stored version of a script, with why it exists.

    A version the store read from its journal keeps its record packed (``marshal``: a few hundred bytes,
    a microsecond to unpack) and decodes the script on first use, so opening a store of 100,000 scripts
    keeps neither a parsed record nor a script per version. Its success post-conditions' texts are kept
    apart too (interned: a store repeats them), for the index by effect.
    """

    __slots__ = ("name", "number", "seq", "event", "post_texts", "_packed", "_script")

    def __init__(self, name: str, number: int, seq: int, event: str, *, record: dict | None = None,
                 script: ActionScript | None = None):
        self.name, self.number, self.seq, self.event = name, number, seq, event
        self._packed = marshal.dumps(record) if record is not None else None
        self._script = script
        self.post_texts: tuple = _post_texts(record.get("script")) if record is not None else \
            tuple(str(f) for f in script.post) if script is not None else ()

    @property
    def record(self) -> dict:
        """The journal record that made this version (a fresh dict; empty for a version held in
        memory only)."""
        return marshal.loads(self._packed) if self._packed is not None else {}

    @property
    def meta(self) -> dict:
        return self.record.get("meta") or {}

    @property
    def decoded(self) -> bool:
        return self._script is not None

    @property
    def script(self) -> ActionScript:
        script = self._script
        if script is None:
            data = self.record.get("script")
            try:
                script = codec.from_dict(data)
            except ScriptFileError:          # again, for the error that says which version it is
                script = codec.from_dict(data, f"version {self.number} of {self.name} (journal seq {self.seq})")
            self._script = script
        return script

    def step_names(self) -> set[str]:
        """The names the steps call (read off the record's texts when there is one)."""
        if self._packed is None:
            return {st.functor for st in self._script.steps}
        data = self.record.get("script")
        steps = data.get("steps") if type(data) is dict else None
        return {t.partition("(")[0].strip() for t in steps if type(t) is str} if type(steps) is list else set()

    def __repr__(self) -> str:
        return f"Version({self.name!r}, {self.number}, seq={self.seq}, {self.event})"


def _post_texts(data) -> tuple:
    """The success post-conditions of a script record as it has them, whatever they are (only
    decoding checks them)."""
    texts = data.get("post") if type(data) is dict else None
    if type(texts) is not list:
        return ()
    return tuple(sys.intern(t) if type(t) is str else t for t in texts)


class Catalog:
    """Scripts by name with their versions, live versions and callers (see the module docstring).

    ``callers``: keep the index of callers from the start; without it the index is built when first
    asked for (:meth:`users_of`, :meth:`neighbourhood`), which reads every current version once.
    """

    def __init__(self, types: TypeSystem, *, callers: bool = True):
        self.types = types
        self.seq = 0
        self._versions: dict[str, list[Version]] = {}
        self._live: dict[str, Live] = {}          # name -> ((Version, since), ...), current last
        self._callers: dict[str, set[str]] | None = {} if callers else None   # callee -> its callers

    # --- reading ----------------------------------------------------------------------------------

    def lookup(self, name: str) -> ActionScript | None:
        live = self._live.get(name)
        return live[-1][0].script if live else None

    def names(self) -> list[str]:
        return sorted(self._live)

    def __contains__(self, name: str) -> bool:
        return name in self._live

    def __len__(self) -> int:
        return len(self._live)

    def current_or_none(self, name: str) -> Version | None:
        live = self._live.get(name)
        return live[-1][0] if live else None

    def current(self, name: str) -> Version:
        version = self.current_or_none(name)
        if version is None:
            raise NotFoundError(f"no script named {name!r}")
        return version

    def known(self, name: str) -> bool:
        """Whether ``name`` has ever had a version (it may be forgotten now)."""
        return name in self._versions

    def version(self, name: str, number: int) -> Version:
        versions = self._versions.get(name, ())
        if 0 < number <= len(versions) and versions[number - 1].number == number:
            return versions[number - 1]
        for v in versions:       # a copy holding only some versions (the modifier's snapshot)
            if v.number == number:
                return v
        raise NotFoundError(f"{name} has no version {number}")

    def all_versions(self, name: str) -> tuple[Version, ...]:
        """Every version ever stored under ``name``, oldest first (overwritten and forgotten ones too)."""
        if name not in self._versions:
            raise NotFoundError(f"no script named {name!r}")
        return tuple(self._versions[name])

    def live_entries(self, name: str) -> list[tuple[int, int]]:
        """The live versions as ``[(number, since)]``, oldest first (empty for an unknown or forgotten
        name): what :meth:`set_live` takes back."""
        return [(v.number, since) for v, since in self._live.get(name, ())]

    def live_versions(self, name: str) -> tuple[Version, ...]:
        """The versions in the database now, oldest first; the last is current."""
        self.current(name)
        return tuple(v for v, _ in self._live[name])

    def since(self, name: str) -> int | None:
        """The seq the current version of ``name`` counts as written at (None: nothing is live)."""
        live = self._live.get(name)
        return live[-1][1] if live else None

    def preferred(self, name: str, as_of: int | None) -> list[tuple[Version, int]]:
        """The live versions as ``(version, since)`` in the order a script written at ``as_of`` tries
        them: those no newer than it, newest first, then the newer ones (:func:`resolve` takes the
        first)."""
        live = list(reversed(self._live.get(name, ())))
        if as_of is not None:
            live = [x for x in live if x[1] <= as_of] + [x for x in live if x[1] > as_of]
        return live

    def resolve(self, name: str, as_of: int | None = None) -> ActionScript | None:
        """The script a script written at ``as_of`` (a seq) calls under ``name``."""
        version = resolve(self._live.get(name, ()), as_of)
        return version.script if version is not None else None

    # --- callers ----------------------------------------------------------------------------------

    def callers_of(self, name: str) -> set[str] | None:
        """Current scripts calling ``name``, once the callers index exists (None before it does)."""
        if self._callers is None:
            return None
        return self._callers.get(name, set())

    def users_of(self, name: str) -> list[str]:
        """Current scripts (other than ``name``) that have a step calling ``name``, sorted."""
        return sorted(self._callers_index().get(name, set()) - {name})

    def neighbourhood(self, names: Iterable[str]) -> set[str]:
        """Every script a change to ``names`` can touch or be checked against: the names, everything
        that calls them (transitively), and everything all of those call (transitively). The
        modifier's copy is this, not the whole store, so a change costs the same in a store of 100
        scripts or of 100,000."""
        callers = self._callers_index()
        up, stack = set(), [n for n in names if n in self._live]
        while stack:
            n = stack.pop()
            if n not in up:
                up.add(n)
                stack.extend(callers.get(n, ()))
        out, stack = set(), list(up)
        while stack:
            n = stack.pop()
            v = None if n in out else self.current_or_none(n)
            if v is not None:
                out.add(n)
                stack.extend(v.step_names())
        return out

    def _callers_index(self) -> dict[str, set[str]]:
        if self._callers is None:
            self._callers = {}
            for name in self._live:
                self._add_callers(name, self.current_or_none(name))
        return self._callers

    def _add_callers(self, name: str, version: Version) -> None:
        for callee in version.step_names():
            self._callers.setdefault(callee, set()).add(name)

    def _drop_callers(self, name: str, version: Version) -> None:
        for callee in version.step_names():
            callers = self._callers.get(callee)
            if callers is not None:
                callers.discard(name)
                if not callers:
                    del self._callers[callee]

    # --- changing ---------------------------------------------------------------------------------

    def add_version(self, version: Version) -> None:
        """Store a new version (numbered next for its name) by its event's rule, at its seq."""
        name = version.name
        versions = self._versions.setdefault(name, [])
        if version.number != (versions[-1].number + 1 if versions else 1):
            raise ValueError(f"version {version.number} of {name} follows version {len(versions)}")
        versions.append(version)
        self._set(name, with_new_version(self._live.get(name, ()), version, version.event, version.seq),
                  version.seq)

    def set_live(self, name: str, live: Iterable[tuple[int, int]], seq: int) -> None:
        """Make ``live`` the name's live versions (empty: nothing under the name is live any more)."""
        self._set(name, tuple((self.version(name, int(n)), int(s)) for n, s in live), seq)

    def place(self, version: Version, live: Iterable[tuple[int, int]]) -> None:
        """Make ``version`` current with the live versions ``live`` (numbers and since-seqs), as another
        catalog has them: the modifier's snapshot holds only the current versions, under their own
        numbers; the other live ones stand in it by number alone."""
        name = version.name
        versions = self._versions.setdefault(name, [])
        versions.append(version)
        entries = []
        for number, since in live:
            if number != version.number:
                versions.append(Version(name, number, 0, "elsewhere"))
            entries.append((self.version(name, number), since))
        self._set(name, tuple(entries) or ((version, version.seq),), self.seq)

    def _set(self, name: str, live: Live, seq: int) -> None:
        old = self._live.get(name)
        if live:
            self._live[name] = live
        else:
            self._live.pop(name, None)
        self.seq = seq
        self._current_changed(name, old[-1][0] if old else None, live[-1][0] if live else None)

    def _current_changed(self, name: str, old: Version | None, new: Version | None) -> None:
        """The current version of ``name`` went from ``old`` to ``new`` (either may be None, or the
        two the same: a restore that changes only which versions are live): keep the indexes."""
        if self._callers is not None:
            if old is not None:
                self._drop_callers(name, old)
            if new is not None:
                self._add_callers(name, new)


class MemoryCatalog(Catalog):
    """A catalog held in memory only (the evaluation, tests, a scratch copy): changed by :meth:`put`."""

    def __init__(self, types: TypeSystem, scripts: Iterable[ActionScript] = ()):
        super().__init__(types)
        for script in scripts:
            self.put(script)

    def put(self, script: ActionScript) -> Version:
        """Store ``script`` as its name's current version, overwriting the one there (in memory: the
        evaluation, tests, a scratch copy)."""
        versions = self._versions.get(script.name)
        number = versions[-1].number + 1 if versions else 1
        version = Version(script.name, number, self.seq + 1, "overwrite" if versions else "import", script=script)
        self.add_version(version)
        return version
