"""The team's command line as a user runs it: `up --team` and `say` in processes of their own, and
`repl --team` at a terminal."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from minidiarc.agent.bus import free_port

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "assembly"))
from test_repl import Terminal  # noqa: E402


def cli(*args, **kw):
    return subprocess.run([sys.executable, "-m", "minidiarc.app.cli", *args], capture_output=True, text=True,
                          timeout=120, **kw)


def up(*args):
    """``minidiarc up ARGS`` in a process of its own, returned once it says it is up."""
    proc = subprocess.Popen([sys.executable, "-m", "minidiarc.app.cli", "up", *args], stdin=subprocess.DEVNULL,
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    line = ""
    while "is up" not in line:
        line = proc.stdout.readline()
        if not line:
            proc.wait(10)
            raise AssertionError(f"minidiarc up {' '.join(args)} did not come up (exit {proc.returncode})")
    return proc


@pytest.fixture
def team_file(tmp_path):
    f = tmp_path / "team.yaml"
    f.write_text(f"robots: {{dempster: nao, shafer: nao}}\ndb: {tmp_path / 'db'}\n")
    return f


def test_up_a_team_and_say_to_it(team_file, tmp_path):
    ep = f"tcp/127.0.0.1:{free_port()}"
    team = up("--team", str(team_file), "--listen", ep)
    try:
        r = cli("say", "hello shafer", "--connect", ep)
        assert (r.returncode, r.stdout) == (0, "Shafer: Hello, Brad.\n"), r.stderr
        r = cli("say", "When you do a squat make sure you lower your arms after you stand up.", "--robot",
                "dempster", "--connect", ep)
        assert r.returncode == 0 and r.stdout.startswith("Dempster: Ok."), r.stdout + r.stderr
        r = cli("say", "do a squat", "--connect", ep)                 # brad last addressed shafer... then dempster
        assert r.returncode == 0 and r.stdout == "Dempster: Ok.\n", r.stdout + r.stderr
        r = cli("say", "describe how to do a squat", "--speaker", "tyler", "--robot", "shafer", "--connect", ep)
        assert r.returncode == 0 and "and I lower my arms." in r.stdout         # the shared store, at once
        r = cli("say", "everyone, raise your arms", "--connect", ep)          # both act: both answer
        assert (r.returncode, r.stdout) == (0, "Dempster: Ok.\nShafer: Ok.\n"), r.stdout + r.stderr
        r = cli("say", "kasper, do a squat", "--connect", ep)
        assert (r.returncode, r.stdout) == (1, "There is no robot called Kasper here.\n")
        r = cli("say", "blorp", "--connect", ep)
        assert r.returncode == 1 and r.stdout.startswith("Dempster: Sorry, I don't understand")
    finally:
        team.terminate()
        assert team.wait(30) == 0
    assert "lower(?act,arms)" in (tmp_path / "db" / "squat.yaml").read_text()      # the team's store, kept
    r = cli("say", "hello", "--connect", ep)
    assert r.returncode == 1 and r.stderr.startswith("error: nothing answers at"), r.stderr


def test_the_repl_talks_to_a_team(team_file, tmp_path):
    env = dict(os.environ, XDG_STATE_HOME=str(tmp_path / "state"), COLUMNS="200", TERM="dumb")
    t = Terminal([sys.executable, "-m", "minidiarc.app.cli", "repl", "--team", str(team_file)], env)
    try:
        t.read_until(r"brad> ")
        for line, seen in (("hello shafer", "Shafer: Hello, Brad."), ("do a squat", "Shafer: Ok."),
                           ("/world", "standing(self)")):
            t.type(line + "\n")
            assert seen in t.read_until(r"brad> ")
        t.type("\x04")
        assert t.proc.wait(timeout=30) == 0
    finally:
        t.close()


def test_say_to_one_agent_by_its_name(tmp_path):
    from minidiarc.agent.store import copy_store, shipped_db_path
    db = copy_store(shipped_db_path(), tmp_path / "db")
    ep = f"tcp/127.0.0.1:{free_port()}"
    agent = up("--robot", "nao", "--agent", "nao1", "--db", str(db), "--listen", ep)
    try:
        r = cli("say", "do a squat", "--robot", "nao1", "--connect", ep)
        assert (r.returncode, r.stdout) == (0, "Ok.\n"), r.stdout + r.stderr
        r = cli("say", "do a squat", "--connect", ep)             # no team there: the one agent answers
        assert (r.returncode, r.stdout) == (0, "Ok.\n"), r.stdout + r.stderr
        r = cli("say", "do a squat", "--robot", "nao2", "--connect", ep)
        assert r.returncode == 1 and r.stderr.startswith("error: neither a team nor an agent called nao2"), r.stderr
        assert "(agents here: nao1)" in r.stderr
        # a second agent on the same network (a client of the first's router): now one must be named
        conf = tmp_path / "client.json5"
        conf.write_text('{ mode: "client", connect: { endpoints: ["%s"] }, scouting: { multicast: { enabled: false } } }'
                        % ep)
        other = up("--robot", "nao", "--agent", "nao2", "--db", str(tmp_path / "db2"), "--zenoh-config", str(conf))
        try:
            r = cli("say", "do a squat", "--connect", ep)
            assert r.returncode == 1 and "several agents answer at" in r.stderr and "nao1, nao2" in r.stderr, r.stderr
            r = cli("say", "do a squat", "--robot", "nao2", "--connect", ep)
            assert (r.returncode, r.stdout) == (0, "Ok.\n"), r.stdout + r.stderr
        finally:
            other.terminate()
            assert other.wait(30) == 0
    finally:
        agent.terminate()
        assert agent.wait(30) == 0


def test_say_through_a_dead_router_says_so_within_its_wait(tmp_path):
    """README's ws.json5 waits 20 s for its router (components may start first); a one-off `say` through
    it gives up after its --wait and says what is missing, instead of hanging 20 s."""
    import time
    conf = tmp_path / "ws.json5"
    conf.write_text('{ mode: "client", connect: { endpoints: ["tcp/127.0.0.1:%d"], timeout_ms: 20000 },\n'
                    '  scouting: { multicast: { enabled: false } } }' % free_port())
    t0 = time.monotonic()
    r = cli("say", "shafer, do a squat", "--zenoh-config", str(conf), "--wait", "2")
    took = time.monotonic() - t0
    assert r.returncode == 1 and r.stderr.startswith(f"error: nothing answers at {conf}: no zenoh router answered"), r.stderr
    assert "all interfaces" not in r.stderr and took < 15, took
