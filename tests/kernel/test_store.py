import json

import pytest

from minidiarc.agent import codec
from minidiarc.agent.decision import Decision
from minidiarc.agent.errors import NoMatchError, StoreError, StoreLockedError
from minidiarc.agent.modification import parse_modification
from minidiarc.agent.store import ScriptStore
from minidiarc.agent.terms import parse_term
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
