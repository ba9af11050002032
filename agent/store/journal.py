"""A store's journal: its history, one JSON record per line, appended and fsynced before a change is
acknowledged; the authority over the script files once it exists.

A record is ``{"event", "name", "seq", "script" | "live", "meta"}`` (sorted keys, no spaces). A writer
that closes with every file synced appends a ``clean`` marker (a record with no seq); the names changed
after the last marker are the ones whose files an open must check. Anything after the last newline was
never acknowledged (the writer died mid-append): replay drops it, and a writable open cuts it off.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import BinaryIO, Iterator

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
    """The journal open for appending. A write that fails leaves it closed for good (its position in
    the file is unknown then): :attr:`broken` says why, and the store must be opened again."""

    def __init__(self, path: Path):
        self.path = path
        self._file: BinaryIO | None = open(path, "ab")
        self.broken: str | None = None

    @property
    def writable(self) -> bool:
        return self._file is not None

    def append(self, lines: bytes) -> None:
        """Write and fsync ``lines`` (encoded records): once this returns they are durable."""
        if self._file is None:
            raise StoreError(self.broken or f"{self.path} is closed")
        try:
            self._file.write(lines)
            self._file.flush()
            os.fsync(self._file.fileno())
        except OSError as e:
            # unacknowledged: a record that reached the disk whole may be replayed by the next open, a
            # torn one is dropped
            self.close()
            self.broken = (f"{self.path}: cannot write the journal ({e.strerror or e}); nothing was "
                           f"changed, and the store must be opened again to be written")
            raise StoreError(self.broken) from None

    def mark_clean(self) -> bool:
        """Append the clean marker; False if it could not be written (the next open then checks the
        files of every change since the last marker)."""
        try:
            self.append(json.dumps({"event": CLEAN}).encode() + b"\n")
            return True
        except StoreError:
            return False

    def close(self) -> None:
        f, self._file = self._file, None
        if f is not None:
            try:
                f.close()
            except OSError:
                pass
