import json
import subprocess
import sys
import threading

import pytest

from minidiarc.agent import codec
from minidiarc.agent.decision import Decision
from minidiarc.agent.errors import NoMatchError, StoreError, StoreLockedError
from minidiarc.agent.modification import parse_modification
from minidiarc.agent.store import ScriptStore
from minidiarc.agent.terms import parse_term
from held_fsync import fail_writes_to
from zoo import PAPER_MODS


def test_plain_directory_is_imported_then_journalled(db_dir):
    assert not (db_dir / ".minidiarc").exists()
    with ScriptStore.open(db_dir) as s:
        assert s.current("pass").number == 1 and s.current("pass").event == "import"
    lines = (db_dir / ".minidiarc" / "journal.jsonl").read_text().splitlines()
    assert {json.loads(ln)["name"] for ln in lines} >= {"pass", "squat", "pickUp", "handOver"}


def test_overwrite_and_retain_are_persisted_and_visible_at_once(db_dir):
    with ScriptStore.open(db_dir) as s:
        o = s.modify(parse_modification(PAPER_MODS["pass"]), {"speaker": "brad"})
        assert o.decision is Decision.OVERWRITE
        assert "toward(?act2)" in str(s.lookup("pass").steps[3])          # visible to the next lookup
        assert len(s.live_versions("pass")) == 1 and len(s.all_versions("pass")) == 2
        o = s.modify(parse_modification(PAPER_MODS["pickUp"]), {"speaker": "brad"})
        assert o.decision is Decision.RETAIN
        assert [v.number for v in s.live_versions("pickUp")] == [1, 2]
        assert [sc.name for sc, _ in s.by_effect(parse_term("holding(self,knife)"))] == ["pickUp", "handOver"]  # newest first
    assert "toward(?act2)" in (db_dir / "pass.yaml").read_text()
    with ScriptStore.open(db_dir) as s:                                    # and after a restart
        assert str(s.lookup("pass").steps[3]) == "moveObj(?act1,?obj,toward(?act2))"
        assert [v.number for v in s.live_versions("pickUp")] == [1, 2]
        assert s.history("pickUp")[-1]["meta"]["speaker"] == "brad"


def test_callers_written_against_the_original_keep_it(db_dir):
    with ScriptStore.open(db_dir) as s:
        caller = codec.loads("name: fetch\nparams: [{a: agent}, {o: object}]\nsteps:\n  - pickUp(?a,?o)\n")
        s.add(caller)
        written_at = s.since("fetch")
        s.modify(parse_modification(PAPER_MODS["pickUp"]))
        assert s.resolve("pickUp", written_at).post == set()            # retained original
        assert s.resolve("pickUp").post != set()                        # a person's new goal: current
        s.modify(parse_modification(PAPER_MODS["squat"]))
        assert len(s.resolve("squat", 0).steps) == 4                    # overwrite: everyone sees it


def test_failed_modification_changes_nothing_on_disk(db_dir):
    with ScriptStore.open(db_dir) as s:
        before = (db_dir / ".minidiarc" / "journal.jsonl").read_bytes()
        with pytest.raises(NoMatchError):
            s.modify(parse_modification("modifyAction(pass(self,brad,knife),remove(locate(self,brad)),step())"))
        assert (db_dir / ".minidiarc" / "journal.jsonl").read_bytes() == before
        assert s.current("pass").number == 1


def test_unchanged_modification_stores_nothing(db_dir):
    with ScriptStore.open(db_dir) as s:
        n = s.seq
        o = s.modify(parse_modification(
            "modifyAction(handOver(self,brad,knife),insert(holding(self,knife)),pre-condition())"))
        assert o.decision is Decision.UNCHANGED and o.version is None and s.seq == n


def test_one_writer_at_a_time(db_dir):
    with ScriptStore.open(db_dir):
        with pytest.raises(StoreLockedError, match="open for writing by another process"):
            ScriptStore.open(db_dir)
        with ScriptStore.open(db_dir, writable=False) as reader:
            assert "pass" in reader
            with pytest.raises(StoreError, match="read-only"):
                reader.modify(parse_modification(PAPER_MODS["pass"]))


def test_torn_last_journal_line_is_dropped_and_stale_file_repaired(db_dir):
    with ScriptStore.open(db_dir) as s:
        s.modify(parse_modification(PAPER_MODS["pass"]))
    journal = db_dir / ".minidiarc" / "journal.jsonl"
    lines = journal.read_bytes().splitlines(keepends=True)
    assert json.loads(lines[-1]) == {"event": "clean"}       # the writer closed cleanly ...
    good = b"".join(lines[:-1])                               # ... but say it had died instead:
    # a crash in the middle of appending the next record, and the yaml file not yet on disk
    journal.write_bytes(good + b'{"event":"overwrite","name":"pass","scr')
    (db_dir / "pass.yaml").write_text((db_dir / "pass.yaml").read_text().replace("toward(?act2)", "forward"))
    with ScriptStore.open(db_dir) as s:
        assert str(s.lookup("pass").steps[3]) == "moveObj(?act1,?obj,toward(?act2))"
        assert journal.read_bytes() == good                   # the torn record is gone
        assert "toward(?act2)" in (db_dir / "pass.yaml").read_text()   # the file agrees with the journal
    assert json.loads(journal.read_bytes().splitlines()[-1]) == {"event": "clean"}


def test_a_clean_close_syncs_and_marks_so_the_next_open_checks_nothing(db_dir):
    with ScriptStore.open(db_dir) as s:
        s.modify(parse_modification(PAPER_MODS["squat"]))
        s.flush()
        assert s._dirty == {"squat"}
    with ScriptStore.open(db_dir) as s:
        assert s._since_clean == set()
    journal = (db_dir / ".minidiarc" / "journal.jsonl").read_bytes().splitlines()
    assert journal.count(b'{"event": "clean"}') == 1     # an open that changed nothing adds no marker


def test_corrupt_journal_record_is_reported_with_its_line(db_dir):
    with ScriptStore.open(db_dir):
        pass
    journal = db_dir / ".minidiarc" / "journal.jsonl"
    lines = journal.read_text().splitlines(keepends=True)
    lines[1] = "{not json}\n"
    journal.write_text("".join(lines))
    with pytest.raises(StoreError, match=r"journal.jsonl:2: corrupt journal record"):
        ScriptStore.open(db_dir)


def test_restore_and_make_current(db_dir):
    with ScriptStore.open(db_dir) as s:
        s.modify(parse_modification(PAPER_MODS["pickUp"]))
        s.make_current("pickUp", 1, {"speaker": "brad"})
        assert s.lookup("pickUp").post == set()
        assert [v.number for v in s.live_versions("pickUp")] == [2, 1]
    with ScriptStore.open(db_dir) as s:
        assert s.lookup("pickUp").post == set()


def test_users_and_neighbourhood_come_from_an_index_kept_up_to_date(db_dir):
    with ScriptStore.open(db_dir) as s:
        assert s.users_of("squat") == []
        s.add(codec.loads("name: exercise\nparams: [{act: agent}]\nsteps:\n  - raise(?act,arms)\n  - squat(?act)\n"))
        assert s.users_of("squat") == ["exercise"]
        assert s.neighbourhood(["squat"]) == {"squat", "exercise", "raise", "crouch", "standUp"}
        assert s.neighbourhood(["pass"]) == {"pass", "findObj", "graspObj", "moveObj", "releaseObj"}
        s.modify(parse_modification(
            "modifyAction(exercise(self),replace(crouch(self),squat(self)),step())"))
        assert s.users_of("squat") == [] and s.users_of("crouch") == ["exercise", "squat"]
        assert "squat" not in s.neighbourhood(["exercise"])
    with ScriptStore.open(db_dir, writable=False) as s:      # rebuilt from the journal
        assert s.users_of("crouch") == ["exercise", "squat"]


def test_script_files_are_written_behind_the_reply_and_flush_waits_for_them(db_dir):
    with ScriptStore.open(db_dir) as s:
        for _ in range(3):        # the same file queued again and again: the newest version is what is written
            s.modify(parse_modification(PAPER_MODS["squat"]))
            s.modify(parse_modification("modifyAction(squat(self),remove(lower(self,arms)),step())"))
        s.modify(parse_modification(PAPER_MODS["pass"]))
        s.flush()
        for name in ("squat", "pass"):
            assert codec.load(db_dir / f"{name}.yaml") == s.lookup(name)
        assert not list(db_dir.glob(".*.tmp"))


def test_changes_from_several_threads_leave_every_file_current(db_dir):
    """Request threads change the store under their own lock (as the action database does); the
    writer thread reads none of the store's state, only what was queued."""
    lock = threading.Lock()
    names = [f"w{i}" for i in range(8)]

    def teach(i):
        for k in range(6):
            with lock:
                s.add(codec.loads(f"name: {names[i]}\nparams: [{{act: agent}}]\nsteps:\n" +
                                  "".join("  - raise(?act,arms)\n" for _ in range(k + 1))))

    with ScriptStore.open(db_dir) as s:
        threads = [threading.Thread(target=teach, args=(i,)) for i in range(len(names))]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        s.flush()
        for name in names:
            assert len(codec.load(db_dir / f"{name}.yaml").steps) == 6 == len(s.lookup(name).steps)


def test_a_file_that_cannot_be_written_is_reported_and_repaired_on_the_next_open(db_dir):
    journal = db_dir / ".minidiarc" / "journal.jsonl"
    for _ in range(2):      # imported, then checked and marked clean: the next open repairs nothing
        with ScriptStore.open(db_dir):
            pass
    (db_dir / "squat.yaml").unlink()
    (db_dir / "squat.yaml").mkdir()                     # a directory where the file goes: the rename fails
    (db_dir / "squat.yaml" / "keep").write_text("")
    s = ScriptStore.open(db_dir)
    s.modify(parse_modification(PAPER_MODS["squat"]))
    with pytest.raises(StoreError, match=r"could not write 1 script file\(s\): .*squat\.yaml"):
        s.flush()
    s.modify(parse_modification(PAPER_MODS["pass"]))   # the store goes on; other files are written
    with pytest.raises(StoreError, match=r"squat\.yaml"):
        s.close()                                        # still failing: reported, and no clean marker
    assert json.loads(journal.read_bytes().splitlines()[-1])["event"] != "clean"
    assert "toward(?act2)" in (db_dir / "pass.yaml").read_text()
    (db_dir / "squat.yaml" / "keep").unlink()
    (db_dir / "squat.yaml").rmdir()
    with ScriptStore.open(db_dir) as s:                  # the journal is the authority: the file is rewritten
        assert codec.load(db_dir / "squat.yaml") == s.lookup("squat")
        assert len(s.lookup("squat").steps) == 4
        assert not list(db_dir.glob(".*.tmp"))
    assert json.loads(journal.read_bytes().splitlines()[-1]) == {"event": "clean"}


def test_a_file_the_open_cannot_repair_is_a_store_error_naming_it(db_dir):
    for _ in range(2):
        with ScriptStore.open(db_dir):
            pass
    (db_dir / "squat.yaml").unlink()
    (db_dir / "squat.yaml").mkdir()
    (db_dir / "squat.yaml" / "keep").write_text("")
    s = ScriptStore.open(db_dir)
    s.modify(parse_modification(PAPER_MODS["squat"]))
    with pytest.raises(StoreError):
        s.close()                                        # no clean marker: the next open must repair squat
    with pytest.raises(StoreError, match=r"squat\.yaml: cannot bring the script file up to date"):
        ScriptStore.open(db_dir)                         # not a bare OSError
    (db_dir / "squat.yaml" / "keep").unlink()
    (db_dir / "squat.yaml").rmdir()
    with ScriptStore.open(db_dir) as s:                  # nothing was lost: the journal still has the change
        assert len(s.lookup("squat").steps) == 4 and codec.load(db_dir / "squat.yaml") == s.lookup("squat")


def test_flush_tries_a_failed_file_again(db_dir, caplog):
    for _ in range(2):
        with ScriptStore.open(db_dir):
            pass
    (db_dir / "squat.yaml").unlink()
    (db_dir / "squat.yaml").mkdir()
    with ScriptStore.open(db_dir) as s:
        s.modify(parse_modification(PAPER_MODS["squat"]))
        with pytest.raises(StoreError, match=r"squat\.yaml"):
            s.flush()
        assert "could not write the script file" in caplog.text and "squat.yaml" in caplog.text   # logged too
        (db_dir / "squat.yaml").rmdir()                  # the obstacle gone, the next flush writes it
        s.flush()
        assert codec.load(db_dir / "squat.yaml") == s.lookup("squat")
    assert json.loads((db_dir / ".minidiarc" / "journal.jsonl").read_bytes().splitlines()[-1]) == {"event": "clean"}


EXIT_AFTER_REPLY = """
import os, sys
from minidiarc.agent.modification import parse_modification
from minidiarc.agent.store import ScriptStore
s = ScriptStore.open(sys.argv[1])
s.modify(parse_modification(sys.argv[2]))
print("ACK", flush=True)
os._exit(0)        # dies right after the reply: its files may or may not have been written
"""


def test_a_writer_that_dies_right_after_the_reply_loses_no_file(db_dir):
    for _ in range(3):
        out = subprocess.run([sys.executable, "-c", EXIT_AFTER_REPLY, str(db_dir), PAPER_MODS["pass"]],
                             capture_output=True, text=True, timeout=60)
        assert out.stdout.strip() == "ACK", out.stderr
        with ScriptStore.open(db_dir) as s:
            assert codec.load(db_dir / "pass.yaml") == s.lookup("pass")
        out = subprocess.run([sys.executable, "-c", EXIT_AFTER_REPLY, str(db_dir),
                              "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,forward),"
                              "moveObj(self,knife,toward(brad))),step())"], capture_output=True, text=True, timeout=60)
        assert out.stdout.strip() == "ACK", out.stderr
        with ScriptStore.open(db_dir) as s:
            assert codec.load(db_dir / "pass.yaml") == s.lookup("pass")
            assert "forward" in str(s.lookup("pass").steps[3])


FORGET_THEN_DIE = """
import os, sys
from minidiarc.agent.store import ScriptStore
s = ScriptStore.open(sys.argv[1])
s.restore("squat", [])          # forgotten: acknowledged once this returns; its file goes behind
print("ACK", flush=True)
os._exit(0)
"""


def test_a_script_forgotten_just_before_a_crash_stays_forgotten(db_dir):
    for _ in range(2):
        with ScriptStore.open(db_dir):
            pass
    for _ in range(5):          # whether or not the writer removed the file before the process died
        with ScriptStore.open(db_dir) as s:
            if "squat" not in s:
                s.make_current("squat", 1)
        out = subprocess.run([sys.executable, "-c", FORGET_THEN_DIE, str(db_dir)], capture_output=True, text=True)
        assert out.stdout.strip() == "ACK", out.stderr
        with ScriptStore.open(db_dir) as s:
            assert "squat" not in s and s.history("squat")[-1]["event"] == "restore"   # not imported again
        assert not (db_dir / "squat.yaml").exists()


def test_a_journal_that_cannot_be_written_changes_nothing(db_dir, monkeypatch):
    s = ScriptStore.open(db_dir)
    before, seq = s.lookup("squat"), s.seq
    fail_writes_to(s._journal._fd, monkeypatch, OSError(28, "No space left on device"))
    with pytest.raises(StoreError, match=r"journal\.jsonl: cannot write the journal \(No space left on device\); nothing was changed"):
        s.modify(parse_modification(PAPER_MODS["squat"]))
    monkeypatch.undo()
    assert s.lookup("squat") == before and s.seq == seq            # memory as it was
    with pytest.raises(StoreError, match="must be opened again"):
        s.modify(parse_modification(PAPER_MODS["squat"]))
    s.close()
    with ScriptStore.open(db_dir) as s:
        assert s.lookup("squat") == before
        s.modify(parse_modification(PAPER_MODS["pass"]))
        seqs = [r["seq"] for r in s.history()]
        assert seqs == sorted(set(seqs))                           # no seq written twice


def test_a_journal_that_cannot_be_synced_confirms_nothing_and_refuses_writes(db_dir, monkeypatch):
    s = ScriptStore.open(db_dir)
    seq = s.seq
    monkeypatch.setattr("minidiarc.agent.store.journal.os.fsync",
                        lambda fd: (_ for _ in ()).throw(OSError(5, "Input/output error")))
    with pytest.raises(StoreError, match=r"journal\.jsonl: cannot sync the journal \(Input/output error\); the "
                                         r"change\(s\) made since the last one stored may be lost and were not confirmed"):
        s.modify(parse_modification(PAPER_MODS["squat"]))
    monkeypatch.undo()
    assert s.seq == seq + 1                # in memory (never acknowledged), and refused from now on
    with pytest.raises(StoreError, match="must be opened again"):
        s.modify(parse_modification(PAPER_MODS["pass"]))
    s.close()
    with ScriptStore.open(db_dir) as s:      # the record reached the disk whole: replayed, as unacknowledged ones may be
        assert s.seq == seq + 1 and "lower(?act,arms)" in map(str, s.lookup("squat").steps)
        s.modify(parse_modification(PAPER_MODS["pass"]))
        seqs = [r["seq"] for r in s.history()]
        assert seqs == sorted(set(seqs))


def test_a_writer_stopped_by_a_base_exception_says_why(db_dir, monkeypatch):
    import minidiarc.agent.store.writer as writer_module

    def gremlin(path, text, durable=True):
        raise SystemExit("disk gremlin")
    for _ in range(2):
        with ScriptStore.open(db_dir):
            pass
    s = ScriptStore.open(db_dir)
    monkeypatch.setattr(writer_module, "atomic_write", gremlin)
    s.modify(parse_modification(PAPER_MODS["squat"]))
    with pytest.raises(StoreError, match=r"squat\.yaml: SystemExit: disk gremlin"):
        s.flush()
    with pytest.raises(StoreError, match="squat"):
        s.close()
    monkeypatch.undo()
    journal = db_dir / ".minidiarc" / "journal.jsonl"
    assert json.loads(journal.read_bytes().splitlines()[-1])["event"] != "clean"
    with ScriptStore.open(db_dir) as s:                  # repaired from the journal
        assert codec.load(db_dir / "squat.yaml") == s.lookup("squat")
