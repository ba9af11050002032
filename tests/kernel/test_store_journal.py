"""The journal: records appended and fsynced, replayed oldest first, the clean marker, a torn last line
dropped and cut off, corrupt lines named, a failed write that closes it for good."""

import json

import pytest

from minidiarc.agent.errors import StoreError
from minidiarc.agent.store.journal import CLEAN, Journal, Replay, cut_torn_tail, encode, replay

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
    monkeypatch.setattr("minidiarc.agent.store.journal.os.fsync",
                        lambda fd: (_ for _ in ()).throw(OSError(28, "No space left on device")))
    with pytest.raises(StoreError, match=r"cannot write the journal \(No space left on device\); nothing was changed"):
        j.append(encode(RECS[1]))
    monkeypatch.undo()
    assert not j.writable
    with pytest.raises(StoreError, match="must be opened again"):
        j.append(encode(RECS[2]))
    assert not j.mark_clean()
    assert [rec for _, _, rec in replay(path, Replay())][0] == RECS[0]
