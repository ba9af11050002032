"""docs/protocol.md is enough to join: its client, written on raw zenoh from that page alone, drives a
running robot and prints what the page says it prints."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

from minidiarc.agent.bus import free_port, loopback_config, tcp_endpoint
from minidiarc.agent.store import copy_store, shipped_db_path
from minidiarc.app.launcher import Robot

DOC = Path(__file__).resolve().parents[2] / "docs" / "protocol.md"


def section(title: str) -> str:
    return DOC.read_text(encoding="utf-8").split(f"## {title}\n", 1)[1].split("\n## ", 1)[0]


def test_the_pages_client_drives_a_robot_listening_on_loopback(tmp_path):
    part = section("A client in Python")
    code = re.search(r"```python\n(.*?)```", part, re.S).group(1)
    printed = re.search(r"It prints:\n\n```text\n(.*?)```", part, re.S).group(1)
    assert "minidiarc" not in re.findall(r"^(?:import|from) (\w+)", code, re.M)     # raw zenoh only
    port = free_port()
    db = copy_store(shipped_db_path(), tmp_path / "db", "pr2")
    with Robot.start(db=db, zenoh_config=loopback_config("router", listen=[tcp_endpoint(port)])):
        run = subprocess.run([sys.executable, "-c", code, str(port)], cwd=tmp_path, capture_output=True,
                             text=True, timeout=300)
    assert run.returncode == 0, run.stderr[-3000:]
    assert run.stdout == printed, run.stdout
