"""The transcripts played as a user plays them: `minidiarc play` in a subprocess, with the whole robot in one
process and with a process per component."""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest


def play(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "minidiarc.app.cli", "play", *args], capture_output=True,
                          text=True, timeout=600, cwd=cwd)


ROOT = Path(__file__).resolve().parents[2]
ONE_PROCESS = {
    "paper-and-trust": "0[1-9]-*",
    "teaching": "1[0-5]-* 30-*",
    "participants": "32-*",
    "planning-and-nod": "1[6-8]-* 28-*",
    "team": "19-* 2[0-3]-* 29-* 31-*",
}
"""Every transcript played with the whole robot in one process, in groups that parallel workers share out;
the table tasks (24-27) are played in one process, and checked turn by turn, in
tests/sim/test_table_transcripts.py."""
PLAYED_ELSEWHERE = "2[4-7]-*"


def transcripts(patterns: str) -> list[str]:
    return sorted(str(p.relative_to(ROOT)) for pattern in patterns.split() for p in (ROOT / "transcripts").glob(pattern))


def test_every_transcript_is_played_in_one_process():
    grouped = [t for patterns in [*ONE_PROCESS.values(), PLAYED_ELSEWHERE] for t in transcripts(patterns)]
    assert sorted(grouped) == transcripts("*.yaml") and len(set(grouped)) == len(grouped)


def check_paper_cases(out):
    replies = {t["path"].split("/")[-1]: [turn["reply"] for turn in t["turns"]] for t in out["transcripts"]}
    assert replies["04-pickup-handover.yaml"][1] == "Sorry, I cannot hand you the knife because I am not holding the knife."
    assert replies["03-show.yaml"][0] == "Sorry, I do not know how to show you the knife."
    assert replies["02-squat.yaml"][1] == "To do a squat I raise my arms, I crouch down, and I stand up."


def check_snapshots(out, folder):
    pngs = sorted(folder.glob("*.png"))
    played = {t["path"]: t for t in out["transcripts"]}         # one played twice has its pictures once
    assert len(pngs) == sum(len(t["turns"]) for t in played.values())
    assert all(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in pngs)


@pytest.mark.parametrize("group", ONE_PROCESS)
def test_the_transcripts_pass_in_one_process(group, tmp_path):
    """Each group in one `minidiarc play` (each transcript starts a fresh agent). The first group is played
    as a folder, as README's first command plays transcripts/: the paper's four cases say what the paper
    has the robot say, and every turn leaves a picture."""
    played = transcripts(ONE_PROCESS[group])
    args = played
    if group == "paper-and-trust":
        folder = tmp_path / "transcripts"
        folder.mkdir()
        for t in played:
            shutil.copy(ROOT / t, folder)
        args = [str(folder), "--snapshots", str(tmp_path / "pictures")]
    p = play(*args, "--json", cwd=ROOT)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    out = json.loads(p.stdout)
    assert out["ok"] and [Path(t["path"]).name for t in out["transcripts"]] == [Path(t).name for t in played]
    if group == "paper-and-trust":
        check_paper_cases(out)
        check_snapshots(out, tmp_path / "pictures")


def test_a_failing_check_makes_play_fail(tmp_path):
    t = tmp_path / "wrong.yaml"
    t.write_text("robot: pr2\nspeaker: brad\nturns:\n  - say: Pass me the knife.\n"
                 "    world: [\"within_reach(knife,brad)\"]\n")      # forward: it lands out of his reach
    p = play(str(t))
    assert p.returncode == 1
    assert "FAIL" in p.stdout and "world within_reach(knife,brad)" in p.stdout
    assert "1 failed" in p.stdout


def test_a_broken_transcript_is_one_error_line(tmp_path):
    t = tmp_path / "broken.yaml"
    t.write_text("turns:\n  - sayy: hi\n")
    p = play(str(t))
    assert p.returncode == 1 and p.stderr.startswith(f"error: {t}:2: turn: unknown key 'sayy'")


PROCESSES = {
    "paper": "0[1-4]-*",
    "team": "19-* 2[01]-* 29-*",
}
"""The kinds played with a process per component as well (each transcript starts a fresh agent, its six
components built anew in processes of their own, the processes that ran the last transcript's): the paper's
four cases, and the team's shared squat change used by the other robot, the dance with the roles swapped,
own skills (19-21) and the dance taught over turns (29), each robot's components in processes of their own,
the bodies in one, the action databases in one. Every transcript is played in one process above; the
components do the same work either way, so the rest are not played twice. The table tasks:
tests/sim/test_table_transcripts.py."""


@pytest.mark.parametrize("group", PROCESSES)
def test_the_transcripts_pass_with_a_process_per_component(group, tmp_path):
    """The paper group plays its first case again last, in processes that have run four agents' components
    since: it still finds the robot as new (the knife on the table, the pass not yet changed)."""
    played = transcripts(PROCESSES[group])
    assert len(played) == {"paper": 4, "team": 4}[group], played
    if group == "paper":
        played.append(played[0])
    snapshots = ["--snapshots", str(tmp_path)] if group == "paper" else []
    p = play("--processes", *played, "--json", *snapshots, cwd=ROOT)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    out = json.loads(p.stdout)
    assert out["ok"] and [t["path"] for t in out["transcripts"]] == played
    if snapshots:
        check_paper_cases(out)
        check_snapshots(out, tmp_path)
