"""Changes made at once by several threads of one store (its writers serialised by a lock of their own,
as the action database does) share the journal's fsyncs; with deferred_sync a reader never waits on a
write's fsync and sees the change before it is durable, while the writer is told only once it is; an
fsync that fails fails every change it covered; nothing acknowledged is lost when the store is opened
again."""

from __future__ import annotations

import threading
import time

import pytest

from minidiarc.agent import codec
from minidiarc.agent.errors import StoreError
from minidiarc.agent.store import ScriptStore
from held_fsync import HeldFsync

WRITERS = 8


def drill(k: int):
    return codec.from_dict({"name": f"drill_{k}", "params": [{"act": "agent"}],
                            "steps": ["raise(?act,arms)", "crouch(?act)", "standUp(?act)"]})


class Writers:
    """Threads changing one store as the action database does: in memory under ``lock``, the disk
    waited for after it (deferred_sync). ``told`` holds, by number, what each was told in the end."""

    def __init__(self, store: ScriptStore):
        self.store, self.lock = store, threading.Lock()
        self.told: dict[int, str] = {}
        self.threads: list[threading.Thread] = []

    def start(self, k: int) -> None:
        t = threading.Thread(target=self._change, args=(k,), daemon=True)
        self.threads.append(t)
        t.start()

    def _change(self, k: int) -> None:
        try:
            with self.store.deferred_sync(), self.lock:
                self.store.add(drill(k), {"writer": k})
            self.told[k] = "stored"
        except StoreError as e:
            self.told[k] = str(e)

    def in_memory(self, k: int) -> bool:
        with self.lock:           # a reader takes the writers' lock, as the action database's do
            return self.store.lookup(f"drill_{k}") is not None

    def wait_in_memory(self, ks) -> None:
        deadline = time.monotonic() + 30
        while not all(self.in_memory(k) for k in ks):
            assert time.monotonic() < deadline, "the writers never got their changes into memory"
            time.sleep(0.005)

    def join(self) -> None:
        for t in self.threads:
            t.join(30)


def test_a_reader_is_answered_while_a_change_waits_for_its_fsync(db_dir, monkeypatch):
    store = ScriptStore.open(db_dir)
    try:
        fsync = HeldFsync(hold=1).install(monkeypatch)
        w = Writers(store)
        w.start(0)
        assert fsync.entered.wait(30)
        with w.lock:        # not held by the writer, which waits on the disk outside it
            assert store.lookup("drill_0") == drill(0)           # visible in memory before it is durable
        assert w.told == {}                                      # but not acknowledged
        assert not (db_dir / "drill_0.yaml").exists()            # nor its file written: the journal could lose it
        fsync.release.set()
        w.join()
        assert w.told == {0: "stored"}
        store.flush()
        assert codec.load(db_dir / "drill_0.yaml") == drill(0)
    finally:
        store.close()


def test_changes_made_while_an_fsync_runs_share_the_next_one_and_none_is_lost(db_dir, monkeypatch):
    store = ScriptStore.open(db_dir)
    before = store._journal.fsyncs
    try:
        fsync = HeldFsync(hold=1).install(monkeypatch)
        w = Writers(store)
        w.start(0)
        assert fsync.entered.wait(30)
        for k in range(1, WRITERS):
            w.start(k)
        w.wait_in_memory(range(WRITERS))
        assert w.told == {}
        fsync.release.set()
        w.join()
        assert w.told == {k: "stored" for k in range(WRITERS)}
        assert store._journal.fsyncs - before == 2 and fsync.calls == 2     # not one per change
    finally:
        store.close()
    with ScriptStore.open(db_dir) as again:
        assert all(again.lookup(f"drill_{k}") == drill(k) for k in range(WRITERS))
        seqs = [r["seq"] for r in again.history()]
        assert seqs == list(range(1, len(seqs) + 1))


def test_an_fsync_that_fails_fails_every_change_it_covered_and_the_store_refuses_writes(db_dir, monkeypatch):
    store = ScriptStore.open(db_dir)
    seq = store.seq
    try:
        fsync = HeldFsync(hold=1, error=OSError(5, "Input/output error")).install(monkeypatch)
        w = Writers(store)
        w.start(0)
        assert fsync.entered.wait(30)
        for k in (1, 2, 3):
            w.start(k)
        w.wait_in_memory(range(4))
        fsync.release.set()
        w.join()
        assert sorted(w.told) == [0, 1, 2, 3]
        for why in w.told.values():
            assert "cannot sync the journal (Input/output error)" in why and "were not confirmed" in why
        with pytest.raises(StoreError, match="must be opened again"):
            store.add(drill(9))
        assert not list(db_dir.glob("drill_*.yaml"))      # no file shows a change that was not confirmed
    finally:
        store.close()
    monkeypatch.undo()
    with ScriptStore.open(db_dir) as again:    # what reached the disk whole is replayed, the history whole
        seqs = [r["seq"] for r in again.history()]
        assert seqs == list(range(1, len(seqs) + 1)) and len(seqs) in range(seq, seq + 5)
        again.add(drill(9))
