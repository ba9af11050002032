"""A disk that holds or fails at will, for tests of what waits on it and what does not (no wall clock)."""

from __future__ import annotations

import os
import threading


class HeldFsync:
    """A stand-in for os.fsync: each call is counted, and the ``hold``-th one tells :attr:`entered`,
    waits for :attr:`release`, and then fails with ``error`` if one is given (else really syncs)."""

    def __init__(self, hold: int = 1, error: OSError | None = None):
        self.calls, self.hold, self.error = 0, hold, error
        self.entered, self.release = threading.Event(), threading.Event()
        self._real = os.fsync

    def __call__(self, fd: int) -> None:
        self.calls += 1
        if self.calls == self.hold:
            self.entered.set()
            if not self.release.wait(30):
                raise AssertionError("the test never released the held fsync")
            if self.error is not None:
                raise self.error
        self._real(fd)

    def install(self, monkeypatch) -> "HeldFsync":
        """Replace the fsync the store's journal calls (os.fsync: every fsync of the process)."""
        monkeypatch.setattr("minidiarc.agent.store.journal.os.fsync", self)
        return self


def fail_writes_to(fd: int, monkeypatch, error: OSError) -> None:
    """Make the journal's os.write fail with ``error`` on ``fd`` only (every other write goes through)."""
    real = os.write

    def failing(to, data):
        if to == fd:
            raise error
        return real(to, data)
    monkeypatch.setattr("minidiarc.agent.store.journal.os.write", failing)
