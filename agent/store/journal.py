"""A store's journal: its history, one JSON record per line, appended and fsynced before a change is
acknowledged (one fsync shared by the changes made at once); the authority over the script files once
it exists.

A record is ``{"event", "name", "seq", "script" | "live", "meta"}`` (sorted keys, no spaces). A writer
that closes with every file synced appends a ``clean`` marker (a record with no seq); the names changed
after the last marker are the ones whose files an open must check. Anything after the last newline was
never acknowledged (the writer died mid-append): replay drops it, and a writable open cuts it off.
"""

from __future__ import annotations

import json
import os
import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator

from ..errors import StoreError

JOURNAL = "journal.jsonl"
CLEAN = "clean"
"""The event of the marker a writer appends when it closes with every file synced (it has no seq)."""


def encode(record: dict) -> bytes:
    """One journal line."""
    return json.dumps(record, separators=(",", ":"), sort_keys=True).encode() + b"\n"


@dataclass
class Replay:
    """What replaying a journal found besides its records."""
    unsettled: set[str] = field(default_factory=set)   # names changed since the last clean marker
    torn_at: int | None = None                         # the offset of a torn last line, if any


def replay(path: Path, replayed: Replay) -> Iterator[tuple[int, bytes, dict]]:
    """Every record of the journal at ``path`` as ``(line number, raw line, record)``, oldest first,
    clean markers left out (they only settle ``replayed.unsettled``). A line that is not a JSON object
    is a StoreError naming the file and the line; a torn last line is noted and skipped."""
    decode = json.JSONDecoder().decode
    offset = 0
    with open(path, "rb") as f:
        for n, raw in enumerate(f, 1):
            if not raw.endswith(b"\n"):
                replayed.torn_at = offset
                return
            offset += len(raw)
            try:
                rec = decode(raw.decode("utf-8"))
            except ValueError as e:        # UnicodeDecodeError is one
                raise StoreError(f"{path}:{n}: corrupt journal record ({e})") from None
            if type(rec) is not dict:
                raise StoreError(f"{path}:{n}: corrupt journal record (not an object)")
            if rec.get("event") == CLEAN:
                replayed.unsettled.clear()
                continue
            replayed.unsettled.add(rec.get("name"))
            yield n, raw, rec


def cut_torn_tail(path: Path, offset: int) -> None:
    with open(path, "r+b") as f:
        f.truncate(offset)
        os.fsync(f.fileno())


class Journal:
    """The journal open for appending, shared by the threads that change a store.

    :meth:`write` puts records in the file (the OS's cache, not yet the disk) and returns a ticket;
    :meth:`sync` returns once the records of a ticket are durable. Syncs are shared (group commit): the
    first waiter fsyncs everything written so far, and a waiter whose records were written while that
    fsync ran waits for the next one, which then covers every record written meanwhile, so N changes
    made at once cost one or two fsyncs, not N. Writing goes on while an fsync runs.

    A write or an fsync that fails leaves the journal closed for good (what reached the disk is unknown
    then): :attr:`broken` says why, every waiter whose records were not durable yet gets a StoreError
    saying so, and the store must be opened again (the open replays whatever reached the disk whole).
    """

    def __init__(self, path: Path):
        self.path = path
        self._fd: int | None = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT | os.O_CLOEXEC, 0o666)
        self.broken: str | None = None
        self._cv = threading.Condition(threading.Lock())
        self._written = 0          # tickets handed out: one per write
        self._synced = 0           # every ticket up to this one is durable
        self._syncing = False      # an fsync is running (outside the lock)
        self.fsyncs = 0            # fsyncs of records done (what group commit saves is visible in it)

    @property
    def writable(self) -> bool:
        return self._fd is not None and self.broken is None

    @property
    def written(self) -> int:
        """The ticket of the newest write."""
        return self._written

    def write(self, lines: bytes) -> int:
        """Put ``lines`` (encoded records) at the end of the file, not yet durable; their ticket for
        :meth:`sync`. A StoreError means nothing may be taken as written (a torn last line is dropped by
        the next open) and the journal is closed."""
        with self._cv:
            if self._fd is None or self.broken is not None:
                raise StoreError(self.broken or f"{self.path} is closed")
            try:
                view = memoryview(lines)
                while view:
                    view = view[os.write(self._fd, view):]
            except OSError as e:
                self._break(f"{self.path}: cannot write the journal ({e.strerror or e}); nothing was "
                            f"changed, and the store must be opened again to be written")
                raise StoreError(self.broken) from None
            self._written += 1
            return self._written

    def sync(self, ticket: int) -> None:
        """Return once the records of ``ticket`` (and every earlier one) are durable: fsync them, or wait
        for the fsync that covers them. StoreError if the journal broke before they were."""
        with self._cv:
            while self._synced < ticket:
                if self._fd is None or self.broken is not None:
                    raise StoreError(self.broken or f"{self.path} was closed before a change was stored")
                if self._syncing:
                    self._cv.wait()
                    continue
                self._syncing, upto, fd = True, self._written, self._fd
                self._cv.release()
                try:
                    os.fsync(fd)
                    error = None
                except OSError as e:
                    error = e
                finally:
                    self._cv.acquire()
                    self._syncing = False
                    self._cv.notify_all()
                self.fsyncs += 1
                if error is not None:
                    self._break(f"{self.path}: cannot sync the journal ({error.strerror or error}); the "
                                f"change(s) made since the last one stored may be lost and were not "
                                f"confirmed, and the store must be opened again to be written")
                    raise StoreError(self.broken)
                self._synced = max(self._synced, upto)

    def append(self, lines: bytes) -> None:
        """Write and fsync ``lines``: once this returns they are durable."""
        self.sync(self.write(lines))

    def mark_clean(self) -> bool:
        """Append the clean marker; False if it could not be written (the next open then checks the
        files of every change since the last marker)."""
        try:
            self.append(json.dumps({"event": CLEAN}).encode() + b"\n")
            return True
        except StoreError:
            return False

    def close(self) -> None:
        """Let go of the file (after an fsync that is running: its descriptor must not be reused under it)."""
        with self._cv:
            self._close()

    def _break(self, why: str) -> None:
        self.broken = why
        self._close()

    def _close(self) -> None:
        while self._syncing:
            self._cv.wait()
        fd, self._fd = self._fd, None
        self._cv.notify_all()
        if fd is not None:
            try:
                os.close(fd)
            except OSError:
                pass
