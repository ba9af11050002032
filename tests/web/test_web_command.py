"""``minidiarc web`` as a person runs it: its own agent in one process, or joined to an agent whose
components run in processes of their own through a zenoh config file (as across machines)."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from minidiarc.app.cli import main
from minidiarc.app.launcher import Robot
from minidiarc.agent.store import copy_store, shipped_db_path

from web_helpers import Client

MINIDIARC = [sys.executable, "-m", "minidiarc.app.cli"]


def test_help_names_the_safe_defaults(capsys):
    with pytest.raises(SystemExit) as e:
        main(["web", "--help"])
    assert e.value.code == 0
    out = capsys.readouterr().out
    assert "--host" in out and "127.0.0.1" in out and "token" in out and "--zenoh-config" in out


@pytest.mark.parametrize("argv, words", [
    (["web", "--team", "/nonexistent/team.yaml"], "error: "),
    (["web", "--port", "70000"], "error: --port must be from 0 to 65535"),
    (["web", "--speaker", "<b>"], "error: --speaker: the speaker must be a name"),
    (["web", "--zenoh-config", "/nonexistent/z.json5"], "no such zenoh config file"),
])
def test_bad_options_are_one_line_errors(argv, words, capsys):
    assert main(argv) == 1
    err = capsys.readouterr().err
    assert words in err and "Traceback" not in err


class Running:
    """``minidiarc web`` in a subprocess; ``url`` once it printed where it serves."""

    def __init__(self, args: list[str], cwd: Path):
        self.proc = subprocess.Popen(MINIDIARC + ["web", "--port", "0", *args], cwd=cwd, text=True,
                                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        self.lines: list[str] = []
        self.url = None
        found = threading.Event()

        def read():
            for line in self.proc.stdout:
                self.lines.append(line)
                if line.startswith("open http://"):
                    self.url = line.split()[1]
                    found.set()
            found.set()
        threading.Thread(target=read, daemon=True).start()
        if not found.wait(120) or self.url is None:
            self.stop()
            raise AssertionError("minidiarc web did not say where it serves:\n" + "".join(self.lines))

    def stop(self) -> int:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
        try:
            return self.proc.wait(30)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            return self.proc.wait()


def test_web_starts_its_agent_serves_and_stops_on_sigterm(tmp_path):
    db = copy_store(shipped_db_path(), tmp_path / "db")
    web = Running(["--db", str(db)], tmp_path)
    try:
        assert web.url.startswith("http://127.0.0.1:")
        c = Client(web.url)
        assert c.get("/api/info").json["token_required"] is False
        said = c.post("/api/say", {"speaker": "brad", "text": "Pass me the knife."}).json
        assert said["ok"] and said["goal"] == "pass(self,brad,knife)"
        assert any("store " + str(db) in line for line in web.lines)
    finally:
        code = web.stop()
    assert code == 0, "".join(web.lines)


def test_web_serves_one_robot_of_a_team_it_starts(tmp_path):
    team = tmp_path / "team.yaml"
    team.write_text(f"robots: {{dempster: nao, shafer: nao}}\ndb: {tmp_path / 'db'}\n")
    assert main(["web", "--team", str(team), "--agent", "kasper"]) == 1
    web = Running(["--team", str(team), "--agent", "shafer"], tmp_path)
    try:
        assert any("robot shafer of the team dempster, shafer" in line for line in web.lines)
        c = Client(web.url)
        said = c.post("/api/say", {"speaker": "brad", "text": "Do a squat."}).json
        assert said["ok"] and said["goal"] == "squat(self)", said
        assert "squat" in {s["name"] for s in c.get("/api/scripts").json["scripts"]}
    finally:
        code = web.stop()
    assert code == 0, "".join(web.lines)


def test_web_joins_an_agent_running_in_processes(tmp_path):
    db = copy_store(shipped_db_path(), tmp_path / "db")
    agent = Robot.start(db=db, processes=True)
    try:
        config = tmp_path / "zenoh.json5"
        config.write_text(json.dumps({
            "mode": "client", "connect": {"endpoints": [f"tcp/127.0.0.1:{agent.config['router']}"]},
            "listen": {"endpoints": []}, "scouting": {"multicast": {"enabled": False}}}))
        web = Running(["--zenoh-config", str(config)], tmp_path)
        try:
            assert any(f"joined through {config}" in line for line in web.lines)
            c = Client(web.url)
            assert "pass" in {s["name"] for s in c.get("/api/scripts").json["scripts"]}
            said = c.post("/api/say", {"speaker": "brad", "text": "When you pass me the knife replace move the "
                                                                  "knife forward with move the knife toward me."})
            assert said.json["ok"] and said.json["changed"] == "pass"
            assert agent.script("pass")["steps"][3] == "moveObj(?act1,?obj,toward(?act2))"
            assert c.post("/api/undo", {"speaker": "andy", "name": "pass"}).status == 403
            deadline = time.monotonic() + 30
            while c.get("/api/picture").status != 200 and time.monotonic() < deadline:
                time.sleep(0.2)
            assert {"knife", "brad"} <= {x["name"] for x in c.get("/api/picture").json["labels"]}
        finally:
            code = web.stop()
        assert code == 0, "".join(web.lines)
    finally:
        agent.stop()
