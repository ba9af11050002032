"""The user study's two tasks as a user plays them: `minidiarc play` on transcripts 24-27, in one process and
with one process per component; the robot says its corrections back in words, and every turn leaves a picture."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
TRANSCRIPTS = sorted((ROOT / "transcripts").glob("2[4-7]-*.yaml"))


@pytest.mark.parametrize("mode", [[], ["--processes"]], ids=["one-process", "processes"])
def test_the_table_tasks_pass(mode, tmp_path):
    assert [p.name for p in TRANSCRIPTS] == ["24-set-the-table.yaml", "25-clear-the-plate.yaml",
                                             "26-set-the-table-wordings.yaml", "27-clear-the-plate-wordings.yaml"]
    p = subprocess.run([sys.executable, "-m", "minidiarc.app.cli", "play", *map(str, TRANSCRIPTS), "--json",
                        "--snapshots", str(tmp_path), *mode], capture_output=True, text=True, timeout=900, cwd=ROOT)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    out = json.loads(p.stdout)
    assert out["ok"] and len(out["transcripts"]) == 4
    replies = {Path(t["path"]).name: [turn["reply"] for turn in t["turns"]] for t in out["transcripts"]}
    assert replies["24-set-the-table.yaml"][2] == ("Ok. When I set the table I will now put the second fork left of "
                                                   "the plate instead of placing the second fork on the fork.")
    assert replies["25-clear-the-plate.yaml"][1] == ("Ok. When I clear the plate I will now also take the cutlery off "
                                                     "the plate before I empty it into the trash bin.")
    for name in ("26-set-the-table-wordings.yaml", "27-clear-the-plate-wordings.yaml"):
        confirmations = [r for r in replies[name] if "I will now" in r]
        assert len(confirmations) == 4 and len(set(confirmations)) == 1     # four wordings, one change
    pngs = sorted(tmp_path.glob("*.png"))
    assert len(pngs) == sum(len(t["turns"]) for t in out["transcripts"])
    assert all(png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for png in pngs)
