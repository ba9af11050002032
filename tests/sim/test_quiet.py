"""pybullet's start-up banner never reaches a person: not the terminal, not ``--json`` output."""

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_play_json_output_is_json_alone_without_the_banner():
    out = subprocess.run([sys.executable, "-m", "minidiarc.app.cli", "play", "--json",
                          str(ROOT / "transcripts" / "02-squat.yaml")], capture_output=True, text=True, timeout=300)
    for stream in (out.stdout, out.stderr):
        assert "pybullet build time" not in stream and "argv[0]=" not in stream
    assert json.loads(out.stdout)["ok"] is True


def test_python_streams_still_work_after_the_import():
    code = ("import sys; import minidiarc.sim; print('out after'); print('err after', file=sys.stderr)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.stdout == "out after\n" and out.stderr == "err after\n"
