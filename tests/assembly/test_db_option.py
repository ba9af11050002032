"""``--db DIR`` means the same for every command that takes it: a missing or empty directory is created
and seeded with the shipped scripts by one function, and the command says so (on stderr, once); a
directory holding something else is refused rather than filled with scripts."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import threading
import urllib.request
from pathlib import Path

import pytest

from minidiarc.agent.bus import Bus, client_config, free_port, open_router
from minidiarc.agent.component import rpc_key
from minidiarc.agent.errors import StoreError
from minidiarc.agent.store import seed_store

CLI = [sys.executable, "-m", "minidiarc.app.cli"]
SEEDED = "had no scripts: it now holds"
README_MODIFY = "modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))"


def where(tmp_path: Path, kind: str) -> Path:
    db = tmp_path / "fresh" / "db"
    if kind == "empty":
        db.mkdir(parents=True)
    return db


class Background:
    """A long-running command in a subprocess; its output lines as they come."""

    def __init__(self, argv: list[str], cwd: Path):
        self.proc = subprocess.Popen(CLI + argv, cwd=cwd, text=True, stdout=subprocess.PIPE,
                                     stderr=subprocess.STDOUT)
        self.lines: list[str] = []
        self._new = threading.Condition()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        for line in self.proc.stdout:
            with self._new:
                self.lines.append(line)
                self._new.notify_all()
        with self._new:
            self.lines.append("")       # the end
            self._new.notify_all()

    def wait_for(self, words: str, timeout: float = 120.0) -> str:
        with self._new:
            ok = self._new.wait_for(lambda: any(words in ln for ln in self.lines) or "" in self.lines, timeout)
        text = "".join(self.lines)
        assert ok and words in text, f"no {words!r} in:\n{text}"
        return text

    def stop(self) -> int:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
        try:
            return self.proc.wait(30)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            return self.proc.wait()


# --- the one function ---------------------------------------------------------------------------------

def test_seeding_gives_the_robots_own_scripts_and_leaves_a_store_alone(tmp_path):
    assert seed_store(tmp_path / "kinova", "kinova") > seed_store(tmp_path / "plain") > 0
    assert (tmp_path / "kinova" / "setTable.yaml").is_file() and not (tmp_path / "plain" / "setTable.yaml").exists()
    assert seed_store(tmp_path / "plain") == 0


def test_a_file_or_a_directory_of_other_things_is_refused(tmp_path):
    (tmp_path / "f").write_text("x")
    with pytest.raises(StoreError, match="is a file"):
        seed_store(tmp_path / "f")
    (tmp_path / "home").mkdir()
    (tmp_path / "home" / "notes.txt").write_text("mine")
    with pytest.raises(StoreError, match="not empty"):
        seed_store(tmp_path / "home")
    assert sorted(p.name for p in (tmp_path / "home").iterdir()) == ["notes.txt"]
    r = subprocess.run(CLI + ["scripts", "list", "--db", str(tmp_path / "home")], capture_output=True, text=True)
    assert r.returncode == 1 and r.stderr.startswith("error: ") and "not empty" in r.stderr


# --- the commands that end -----------------------------------------------------------------------------

@pytest.mark.parametrize("kind", ["missing", "empty"])
def test_readmes_modify_example_works_on_a_new_directory(tmp_path, kind):
    db = where(tmp_path, kind)
    r = subprocess.run(CLI + ["modify", "--db", str(db), README_MODIFY], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert SEEDED in r.stderr and "pickUp: inserted success post-condition holding(?act1,?obj)" in r.stdout
    again = subprocess.run(CLI + ["scripts", "show", "pickUp", "--db", str(db), "--all-versions", "--format", "yaml"],
                           capture_output=True, text=True)
    assert again.returncode == 0 and SEEDED not in again.stderr
    assert again.stdout.count("name: pickUp") == 2 and "holding(?act1,?obj)" in again.stdout


@pytest.mark.parametrize("kind", ["missing", "empty"])
def test_scripts_seeds_and_keeps_stdout_for_the_data(tmp_path, kind):
    db = where(tmp_path, kind)
    r = subprocess.run(CLI + ["scripts", "show", "pass", "--db", str(db), "--format", "yaml"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert SEEDED in r.stderr and r.stdout.startswith("name: pass")


# --- the commands that serve ---------------------------------------------------------------------------

@pytest.mark.parametrize("kind", ["missing", "empty"])
def test_component_actiondb_seeds_and_serves_the_shipped_scripts(tmp_path, kind):
    db = where(tmp_path, kind)
    port = free_port()
    with open_router(port, agent="robot") as hub:
        run = Background(["component", "actiondb", "--connect", f"tcp/127.0.0.1:{port}", "--db", str(db)], tmp_path)
        try:
            run.wait_for("is up")
            assert hub.wait_alive("actiondb", timeout=20)
            found = hub.request(rpc_key("actiondb"), "lookup", {"name": "pass"}, timeout=5).body
            assert found["found"]
        finally:
            assert run.stop() == 0, "".join(run.lines)
    text = "".join(run.lines)
    assert SEEDED in text and text.index(SEEDED) < text.index("is up")


def test_up_seeds_the_robots_scripts_and_serves_them(tmp_path):
    db = where(tmp_path, "missing")
    port = free_port()
    run = Background(["up", "--robot", "kinova", "--db", str(db), "--listen", f"tcp/127.0.0.1:{port}"], tmp_path)
    try:
        run.wait_for("is up")
        with Bus("robot", client_config(port)) as bus:
            assert bus.wait_alive("actiondb", timeout=20)
            found = bus.request(rpc_key("actiondb"), "lookup", {"name": "setTable"}, timeout=5).body
            assert found["found"]
    finally:
        assert run.stop() == 0, "".join(run.lines)
    assert "had no scripts: it now holds the kinova robot's" in "".join(run.lines)


def test_web_seeds_an_empty_directory_and_serves_pass(tmp_path):
    db = where(tmp_path, "empty")
    run = Background(["web", "--port", "0", "--db", str(db)], tmp_path)
    try:
        text = run.wait_for("open http://")
        url = next(ln.split()[1] for ln in text.splitlines() if ln.startswith("open http://"))
        with urllib.request.urlopen(url + "api/scripts", timeout=60) as r:
            names = {s["name"] for s in json.loads(r.read())["scripts"]}
        assert "pass" in names and "handOver" in names
    finally:
        assert run.stop() == 0, "".join(run.lines)
    assert SEEDED in "".join(run.lines)


def test_a_team_store_given_with_db_is_seeded_and_said(tmp_path):
    team = tmp_path / "team.yaml"
    team.write_text("robots: {dempster: nao, shafer: nao}\n")
    db = where(tmp_path, "missing")
    port = free_port()
    run = Background(["up", "--team", str(team), "--db", str(db), "--listen", f"tcp/127.0.0.1:{port}"], tmp_path)
    try:
        run.wait_for("is up")
    finally:
        assert run.stop() == 0, "".join(run.lines)
    assert SEEDED in "".join(run.lines) and (db / "squat.yaml").is_file()
