"""The script files of a store, written behind its journal by a thread, each replaced atomically.

A change is durable once its journal record is fsynced; writing its file (~0.2 ms) need not delay the
reply, and a file left stale by a crash is rewritten from the journal on the next open. So the files
are a view of the journal, kept up to date by :class:`FileWriter`: readers of the directory see each
file old or new, never half (:func:`atomic_write`), and a writer that closes syncs them all
(:func:`sync_files`) before it marks the journal clean.
"""

from __future__ import annotations

import logging
import os
import threading
from pathlib import Path

from .. import codec
from ..errors import StoreError
from ..script import ActionScript

log = logging.getLogger(__name__)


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


def sync_files(directory: Path, names) -> None:
    """fsync the script files of ``names`` (those that exist) and then the directory."""
    names = sorted(names)
    for name in names:
        try:
            fd = os.open(directory / f"{name}.yaml", os.O_RDONLY)
        except FileNotFoundError:
            continue
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
    if names:
        fsync_dir(directory)


def remove_stale_temporaries(directory: Path) -> None:
    """The temporary files of a writer that died between write and rename."""
    for stale in directory.glob(".*.yaml.*.tmp"):
        stale.unlink(missing_ok=True)


class FileWriter:
    """The thread that writes a store's script files.

    Each name is queued with the script to write (scripts are immutable, so the thread never reads the
    store, which its owner changes under a lock of its own); a name queued again before its file is
    written is written once, newest. A file that cannot be written is logged and kept by name until it
    is written, for :meth:`wait` to report.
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
            error = self._write(name, script)
            with cv:
                self._busy = False
                if error is None:
                    self._failed.pop(name, None)
                    self._written.add(name)
                else:
                    self._failed[name] = error
                cv.notify_all()
                if self._fatal is not None:
                    return                # told (logged, and by wait and close); the thread ends

    def _write(self, name: str, script: ActionScript | None) -> str | None:
        """Write (or remove) one file; what went wrong, if anything. Anything at all is caught: the
        error must be told, and the thread go on if it can."""
        path = self.directory / f"{name}.yaml"
        try:
            if script is None:        # forgotten: its file goes (the journal keeps its versions)
                path.unlink(missing_ok=True)
            else:
                atomic_write(path, codec.dumps(script), durable=False)
            return None
        except BaseException as e:
            error = f"{path}: {e}" if isinstance(e, OSError) else f"{path}: {type(e).__name__}: {e}"
            log.error("store: could not write the script file %s", error, exc_info=not isinstance(e, OSError))
            if not isinstance(e, Exception):
                self._fatal = error
            return error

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
