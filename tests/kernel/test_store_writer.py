"""The file writer: script files written behind the journal by one thread, each replaced atomically;
a file that cannot be written is told, and a thread stopped by a BaseException says why."""

import pytest

from minidiarc.agent import codec
from minidiarc.agent.errors import StoreError
from minidiarc.agent.store.writer import FileWriter, atomic_write, remove_stale_temporaries, sync_files

SQUAT = codec.loads("name: squat\nparams: [{act: agent}]\nsteps:\n  - crouch(?act)\n")
SQUAT2 = codec.loads("name: squat\nparams: [{act: agent}]\nsteps:\n  - crouch(?act)\n  - standUp(?act)\n")


@pytest.mark.parametrize("durable", [True, False])
def test_atomic_write_replaces_the_file_and_leaves_no_temporary(tmp_path, durable):
    path = tmp_path / "squat.yaml"
    path.write_text("old")
    atomic_write(path, "new ✓", durable=durable)
    assert path.read_text(encoding="utf-8") == "new ✓" and [p.name for p in tmp_path.iterdir()] == ["squat.yaml"]


def test_the_newest_queued_script_is_written_and_forgotten_ones_removed(tmp_path):
    w = FileWriter(tmp_path)
    try:
        w.put("squat", SQUAT)
        w.put("squat", SQUAT2)
        w.put("gone", None)
        (tmp_path / "gone.yaml").write_text("x")
        assert w.wait() == {}
        assert codec.load(tmp_path / "squat.yaml") == SQUAT2
        assert w.taken() == {"squat", "gone"} and w.taken() == set()
        w.put("gone", None)
        assert w.wait() == {} and not (tmp_path / "gone.yaml").exists()
    finally:
        w.stop()


def test_a_file_that_cannot_be_written_is_told_until_it_is(tmp_path):
    (tmp_path / "squat.yaml").mkdir()          # the rename over a directory fails
    w = FileWriter(tmp_path)
    try:
        w.put("squat", SQUAT)
        failed = w.wait()
        assert list(failed) == ["squat"] and "squat.yaml" in failed["squat"]
        (tmp_path / "squat.yaml").rmdir()
        w.put("squat", SQUAT)
        assert w.wait() == {} and codec.load(tmp_path / "squat.yaml") == SQUAT
    finally:
        w.stop()


def test_a_thread_stopped_by_a_base_exception_says_why(tmp_path, monkeypatch):
    def gremlin(path, text, durable=True):
        raise KeyboardInterrupt("gremlin")
    monkeypatch.setattr("minidiarc.agent.store.writer.atomic_write", gremlin)
    w = FileWriter(tmp_path)
    w.put("squat", SQUAT)
    w._thread.join(timeout=10)
    w.put("pass", SQUAT)                       # queued, but no thread is left to write it
    with pytest.raises(StoreError, match=r"stopped \(.*squat\.yaml: KeyboardInterrupt: gremlin\) with pass\.yaml, "
                                         r"squat\.yaml not written"):
        w.wait()
    w.stop()


def test_sync_skips_missing_files_and_stale_temporaries_go(tmp_path):
    (tmp_path / "a.yaml").write_text("a")
    sync_files(tmp_path, {"a", "missing"})
    (tmp_path / ".a.yaml.123.tmp").write_text("half")
    remove_stale_temporaries(tmp_path)
    assert [p.name for p in tmp_path.iterdir()] == ["a.yaml"]
