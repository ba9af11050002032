"""The paper's four cases, played as a user plays them: `minidiarc play` in a subprocess."""

import json
import subprocess
import sys

import pytest


def play(*args):
    return subprocess.run([sys.executable, "-m", "minidiarc.agent.app.cli", "play", *args], capture_output=True,
                          text=True, timeout=600)


PAPER_CASES = [f"transcripts/{name}.yaml" for name in ("01-pass-the-knife", "02-squat", "03-show",
                                                        "04-pickup-handover")]


@pytest.mark.parametrize("mode", [["transcripts/"], ["--processes", *PAPER_CASES]], ids=["one-process", "processes"])
def test_the_four_cases_pass(mode, tmp_path):
    """Every transcript in one process; the paper's four with a process per component (each transcript
    starts a fresh agent: six processes)."""
    p = play(*mode, "--json", "--snapshots", str(tmp_path))
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    out = json.loads(p.stdout)
    assert out["ok"] and len(out["transcripts"]) >= 4
    replies = {t["path"].split("/")[-1]: [turn["reply"] for turn in t["turns"]] for t in out["transcripts"]}
    assert replies["04-pickup-handover.yaml"][1] == "Sorry, I cannot hand you the knife because I am not holding the knife."
    assert replies["03-show.yaml"][0] == "Sorry, I do not know how to show you the knife."
    assert replies["02-squat.yaml"][1] == "To do a squat I raise my arms, I crouch down, and I stand up."
    pngs = sorted(tmp_path.glob("*.png"))
    assert len(pngs) == sum(len(t["turns"]) for t in out["transcripts"])
    assert all(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in pngs)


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


LANGUAGE_AND_PLANNING = sorted(str(p.relative_to(p.parents[1])) for p in
                               __import__("pathlib").Path(__file__).resolve().parents[2].glob("transcripts/1[0-8]-*.yaml")
                               ) + ["transcripts/28-teach-a-nod.yaml"]


def test_the_teaching_and_planning_transcripts_pass_with_a_process_per_component(tmp_path):
    """Teaching over turns, nested lessons, differences, conditions said DIARC's way, who may teach, people by
    name (10-15), the planned state goals (16-18) and the nod taught step by step (28), each with every
    component in a process of its own."""
    assert len(LANGUAGE_AND_PLANNING) == 10, LANGUAGE_AND_PLANNING
    p = play("--processes", *LANGUAGE_AND_PLANNING, "--json")
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    out = json.loads(p.stdout)
    assert out["ok"] and len(out["transcripts"]) == 10


def test_the_team_transcripts_pass_with_a_process_per_component():
    """The shared squat change used by the other robot, the dance with the roles swapped, own skills (19-21)
    and the dance taught over turns (29): each robot's components in processes of their own, the bodies in
    one, the action databases in one."""
    team = [f"transcripts/{n}.yaml" for n in ("19-team-shared-squat", "20-team-dance", "21-team-own-skills",
                                               "29-team-taught-dance")]
    p = play("--processes", *team, "--json")
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    out = json.loads(p.stdout)
    assert out["ok"] and len(out["transcripts"]) == 4
