"""``minidiarc up`` and ``minidiarc component``: real processes, stopped by a signal, exiting cleanly."""

from __future__ import annotations

import signal
import subprocess
import sys
import time

from minidiarc.agent.bus import free_port, open_router
from minidiarc.agent.component import rpc_key
from minidiarc.agent.store import copy_store, shipped_db_path

CLI = [sys.executable, "-m", "minidiarc.app.cli"]


def test_component_joins_an_agent_through_its_router_and_stops_on_sigterm(tmp_path):
    db = copy_store(shipped_db_path(), tmp_path / "db")
    port = free_port()
    with open_router(port, agent="robot") as hub:
        p = subprocess.Popen(CLI + ["component", "actiondb", "--connect", f"tcp/127.0.0.1:{port}", "--db", str(db)],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            assert hub.wait_alive("actiondb", timeout=20)
            r = hub.request(rpc_key("actiondb"), "lookup", {"name": "pass"}, timeout=5)
            assert r.body["found"] and r.body["script"]["name"] == "pass"
        finally:
            p.send_signal(signal.SIGTERM)
            out, err = p.communicate(timeout=10)
        assert p.returncode == 0, err
        assert "component actiondb" in out


def test_component_refuses_an_unknown_name_and_a_missing_endpoint():
    r = subprocess.run(CLI + ["component", "brain", "--connect", "tcp/127.0.0.1:1"], capture_output=True, text=True)
    assert r.returncode != 0 and "unknown component 'brain'" in r.stderr
    r = subprocess.run(CLI + ["component", "goals"], capture_output=True, text=True)
    assert r.returncode != 0 and "--connect" in r.stderr


def test_up_runs_the_agent_until_interrupted(tmp_path):
    db = copy_store(shipped_db_path(), tmp_path / "db")
    p = subprocess.Popen(CLI + ["up", "--db", str(db), "--agent", "uptest"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    try:
        line = ""
        while "is up" not in line:   # pybullet prints a line of its own first
            line = p.stdout.readline()
            assert line, "minidiarc up exited before it was up"
        assert str(db) in line
        time.sleep(0.2)
    finally:
        p.send_signal(signal.SIGINT)
        try:
            out, err = p.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            p.kill()
            p.communicate()
            raise
    assert p.returncode == 0, err
