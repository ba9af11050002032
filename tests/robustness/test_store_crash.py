"""The store survives SIGKILL at any moment: every file is a complete version, the journal agrees with
the files, and no acknowledged modification is lost, with one writer or with several threads sharing the
journal's fsyncs. Two writers cannot both open it."""

import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from minidiarc.agent import codec
from minidiarc.agent.errors import StoreLockedError
from minidiarc.agent.store import ScriptStore, copy_store, shipped_db_path

WRITER = Path(__file__).with_name("store_writer.py")
ROUNDS = int(os.environ.get("MINIDIARC_CRASH_ROUNDS", "25"))


def start_writer(db, threads: int = 1):
    return subprocess.Popen([sys.executable, str(WRITER), str(db), str(threads)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


@pytest.mark.parametrize("threads", [1, 4], ids=["one writer", "four threads sharing fsyncs"])
def test_sigkill_at_random_moments_loses_nothing_acknowledged(tmp_path, threads):
    db = copy_store(shipped_db_path(), tmp_path / "db")
    rng = random.Random(1234 + threads)
    acked: dict[str, int] = {}     # name -> highest acknowledged version number
    killed_mid_run = 0
    for round_ in range(ROUNDS):
        proc = start_writer(db, threads)
        try:
            first = proc.stdout.readline()       # wait until it is really writing
            assert first.startswith("ACK"), proc.stderr.read()
            time.sleep(rng.uniform(0.0, 0.05))
            proc.send_signal(signal.SIGKILL)
            out, _ = proc.communicate(timeout=10)
        finally:
            if proc.poll() is None:
                proc.kill()
        for line in (first + out).splitlines():
            if line.startswith("ACK"):
                _, _, name, number = line.split()
                acked[name] = max(acked.get(name, 0), int(number))
                killed_mid_run += 1
        with ScriptStore.open(db) as store:     # reopening repairs and checks
            for name, number in acked.items():
                assert len(store.all_versions(name)) >= number, f"round {round_}: acknowledged {name} v{number} lost"
            for path in db.glob("*.yaml"):
                if path.name == "types.yaml":
                    continue
                on_disk = codec.load(path)                           # a complete, valid file
                assert on_disk == store.lookup(path.stem), f"round {round_}: {path.name} disagrees with the journal"
                assert any(v.script == on_disk for v in store.all_versions(path.stem))
            assert not list(db.glob(".*.tmp")), "a writable open clears a dead writer's temporary files"
            records = store.history()
            assert [r["seq"] for r in records] == list(range(1, len(records) + 1))
    assert killed_mid_run > ROUNDS  # the writer really got work done between kills


def test_a_second_writer_process_is_refused(tmp_path):
    db = copy_store(shipped_db_path(), tmp_path / "db")
    proc = start_writer(db)
    try:
        assert proc.stdout.readline().startswith("ACK")
        with pytest.raises(StoreLockedError):
            ScriptStore.open(db)
    finally:
        proc.kill()
        proc.communicate(timeout=10)
    with ScriptStore.open(db) as store:       # once it is gone the lock is free again
        assert "pass" in store
