"""The journal: records appended and fsynced, replayed oldest first, the clean marker, a torn last line
dropped and cut off, corrupt lines named, a failed write that closes it for good; records written while
an fsync runs share the next one, and an fsync that fails fails every waiter it covered."""

import json
import threading

import pytest

from minidiarc.agent.errors import StoreError
from minidiarc.agent.store.journal import CLEAN, Journal, Replay, cut_torn_tail, encode, replay
from held_fsync import HeldFsync, fail_writes_to

RECS = [{"event": "import", "name": "a", "seq": 1, "script": {"name": "a"}, "meta": {}},
        {"event": "retain", "name": "b", "seq": 2, "script": {"name": "b"}, "meta": {"who": "brad"}},
        {"event": "restore", "name": "a", "seq": 3, "live": [[1, 1]], "meta": {}}]


def test_a_record_is_one_sorted_compact_line():
    assert encode({"seq": 1, "event": "import", "name": "a"}) == b'{"event":"import","name":"a","seq":1}\n'


def test_appended_records_replay_in_order_and_the_marker_settles_them(tmp_path):
    path = tmp_path / "journal.jsonl"
    j = Journal(path)
    j.append(b"".join(map(encode, RECS[:2])))
    assert j.mark_clean()
    j.append(encode(RECS[2]))
    j.close()
    assert path.read_bytes().splitlines()[2] == json.dumps({"event": CLEAN}).encode()
    replayed = Replay()
    out = list(replay(path, replayed))
    assert [rec for _, _, rec in out] == RECS and [n for n, _, _ in out] == [1, 2, 4]
    assert out[0][1] == encode(RECS[0])
    assert replayed.unsettled == {"a"} and replayed.torn_at is None     # only what came after the marker


def test_a_torn_last_line_is_skipped_and_can_be_cut_off(tmp_path):
    path = tmp_path / "journal.jsonl"
    whole = b"".join(map(encode, RECS[:2]))
    path.write_bytes(whole + b'{"event":"overwrite","name":"a","scr')
    replayed = Replay()
    assert [rec for _, _, rec in replay(path, replayed)] == RECS[:2]
    assert replayed.torn_at == len(whole)
    cut_torn_tail(path, replayed.torn_at)
    assert path.read_bytes() == whole


@pytest.mark.parametrize("line, why", [(b"{not json}\n", "corrupt journal record"),
                                       (b"[1, 2]\n", r"corrupt journal record \(not an object\)"),
                                       (b"\n", "corrupt journal record")])
def test_a_corrupt_line_is_named_with_its_file_and_number(tmp_path, line, why):
    path = tmp_path / "journal.jsonl"
    path.write_bytes(encode(RECS[0]) + line + encode(RECS[1]))
    with pytest.raises(StoreError, match=rf"journal\.jsonl:2: {why}"):
        list(replay(path, Replay()))


def test_a_write_that_fails_closes_the_journal_for_good(tmp_path, monkeypatch):
    path = tmp_path / "journal.jsonl"
    j = Journal(path)
    j.append(encode(RECS[0]))
    fail_writes_to(j._fd, monkeypatch, OSError(28, "No space left on device"))
    with pytest.raises(StoreError, match=r"cannot write the journal \(No space left on device\); nothing was changed"):
        j.append(encode(RECS[1]))
    monkeypatch.undo()
    assert not j.writable
    with pytest.raises(StoreError, match="must be opened again"):
        j.append(encode(RECS[2]))
    assert not j.mark_clean()
    assert [rec for _, _, rec in replay(path, Replay())] == RECS[:1]


def _write_then_sync(j: Journal, lines: bytes, written: threading.Barrier, out: dict, i: int) -> None:
    ticket = j.write(lines)
    written.wait()
    try:
        j.sync(ticket)
        out[i] = "durable"
    except StoreError as e:
        out[i] = str(e)


def _held_sync_then_writers(j: Journal, fsync: HeldFsync, writers: int) -> dict:
    """One record synced by a thread held in the held fsync, while ``writers`` threads write theirs and
    wait; then the fsync is let go. What each thread got, by number (0: the held one)."""
    out: dict = {}
    first = threading.Thread(target=_write_then_sync, args=(j, encode(RECS[0]), threading.Barrier(1), out, 0))
    first.start()
    assert fsync.entered.wait(30)
    written = threading.Barrier(writers + 1)
    threads = [threading.Thread(target=_write_then_sync,
                                args=(j, encode({**RECS[1], "seq": 10 + i}), written, out, i + 1))
               for i in range(writers)]
    for t in threads:
        t.start()
    written.wait()                  # every record is written, the first fsync still held
    fsync.release.set()
    for t in [first, *threads]:
        t.join(30)
    return out


def test_records_written_during_an_fsync_share_the_next_one(tmp_path, monkeypatch):
    fsync = HeldFsync(hold=1).install(monkeypatch)
    j = Journal(tmp_path / "journal.jsonl")
    out = _held_sync_then_writers(j, fsync, writers=6)
    assert out == {i: "durable" for i in range(7)}
    assert fsync.calls == 2 and j.fsyncs == 2          # the held one, and one for the six written meanwhile
    j.close()
    seqs = [rec["seq"] for _, _, rec in replay(tmp_path / "journal.jsonl", Replay())]
    assert seqs[0] == 1 and sorted(seqs[1:]) == list(range(10, 16))   # the six in the order their threads ran


def test_an_fsync_that_fails_fails_every_waiter_it_covered_and_closes_the_journal(tmp_path, monkeypatch):
    fsync = HeldFsync(hold=2, error=OSError(5, "Input/output error")).install(monkeypatch)
    j = Journal(tmp_path / "journal.jsonl")
    j.append(encode(RECS[0]))                          # fsync 1: durable before anything goes wrong
    out = _held_sync_then_writers(j, fsync, writers=3)
    assert sorted(out) == [0, 1, 2, 3]
    for why in out.values():       # every waiter told, in words, that its change may be lost
        assert "cannot sync the journal (Input/output error)" in why and "were not confirmed" in why
    assert not j.writable and fsync.calls == 2          # nobody tried the broken file again
    with pytest.raises(StoreError, match="must be opened again"):
        j.write(encode(RECS[2]))
    assert [rec for _, _, rec in replay(tmp_path / "journal.jsonl", Replay())][0] == RECS[0]
