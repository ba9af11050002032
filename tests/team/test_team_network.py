"""Components spread over machines, on loopback: routers run by `minidiarc router`, config files handed to
every process (spawned children too), two routers standing in for two hosts, and a router killed
mid-dialogue."""

import json
import subprocess
import sys
import threading
import time
from pathlib import Path

from minidiarc.app.launcher import Robot
from minidiarc.app.player import play
from minidiarc.app.team import TeamConfig
from minidiarc.app.team_dialogue import TeamDialogue
from minidiarc.app.transcript import load_transcript
from minidiarc.agent import vocabulary as V
from minidiarc.agent.bus import free_port
from minidiarc.agent.component import event_key
from minidiarc.agent.terms import parse_term
from minidiarc.bench.team import stop_processes

from helpers import Background

ROOT = Path(__file__).resolve().parents[2]
NAOS = TeamConfig({"dempster": "nao", "shafer": "nao"})
LOWER = "When you do a squat make sure you lower your arms after you stand up."


def cli(*args, **kw):
    return subprocess.Popen([sys.executable, "-m", "minidiarc.app.cli", *args], stdin=subprocess.DEVNULL,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)


def router(port, *connect):
    p = cli("router", "--listen", f"tcp/127.0.0.1:{port}", *[a for c in connect for a in ("--connect", c)])
    assert "listening" in p.stdout.readline()
    return p


def client_file(tmp_path, name, port):
    f = tmp_path / f"{name}.json5"
    f.write_text(json.dumps({"mode": "client", "connect": {"endpoints": [f"tcp/127.0.0.1:{port}"],
                                                          "timeout_ms": 20000, "exit_on_failure": True},
                             "scouting": {"multicast": {"enabled": False}},
                             "transport": {"link": {"protocols": ["tcp"]}}}))
    return f


def cmdline(pid):
    return Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")


def test_the_zenoh_config_reaches_every_spawned_component(tmp_path, db_dir):
    port = free_port()
    hub = router(port)
    conf = client_file(tmp_path, "client", port)
    try:
        with Robot.start(robot="nao", db=db_dir, processes=True, zenoh_config=conf, agent="lone") as agent:
            assert agent.hear("do a squat", "brad")["ok"]
            for name, child in agent.children.items():
                argv = cmdline(child.pid)
                assert b"--zenoh-config" in argv and str(conf).encode() in argv, (name, argv)
                assert b"--connect" not in argv
            assert agent.config.get("router") is None        # no router of the launcher's own: only the file's
    finally:
        stop_processes([hub])
    assert hub.returncode == 0


def replies_of(result):
    assert result.ok, [(t.said, t.reply, [c for c in t.checks if not c.ok]) for t in result.turns] or result.error
    return [t.reply for t in result.turns]


def test_two_routers_for_two_hosts_give_the_same_results_as_one_process(tmp_path):
    transcript = load_transcript(ROOT / "transcripts" / "20-team-dance.yaml")
    alone = replies_of(play(transcript, lambda t: TeamDialogue.open(NAOS, scripts=t.scripts, fresh=True)))
    pa, pb = free_port(), free_port()
    host_a = router(pa)
    host_b = router(pb, f"tcp/127.0.0.1:{pa}")
    team_file = tmp_path / "team.yaml"
    team_file.write_text("robots: {dempster: nao, shafer: nao}\n")
    bodies = cli("component", "bodies", "--team", str(team_file), "--zenoh-config",
                 str(client_file(tmp_path, "a", pa)))
    try:
        spread = replies_of(play(transcript, lambda t: TeamDialogue.open(
            NAOS, scripts=t.scripts, fresh=True, processes=True, bodies=False,
            zenoh_config=client_file(tmp_path, "b", pb))))
        assert bodies.poll() is None
    finally:
        stop_processes([bodies, host_b, host_a])
    assert spread == alone


def test_a_router_killed_mid_dialogue(tmp_path):
    port = free_port()
    hub = router(port)
    team = TeamDialogue.open(NAOS, fresh=True, processes=True, zenoh_config=client_file(tmp_path, "c", port))
    try:
        assert team.say(f"dempster, {LOWER}", "brad").ok
        shafer = team.team.agent("shafer")
        shafer.call("body", "configure", {"pace": 0.1})      # a squat of many seconds, each step several
        under_way = threading.Event()
        sub = shafer.bus.subscribe(event_key(V.SEQUENCER, "step"), lambda k, m: under_way.set()
                                   if m.body["status"] == "started" else None)
        try:
            squat = Background(team.say, "shafer, do a squat", "brad")
            assert under_way.wait(30)                        # a step of the squat is being done
        finally:
            sub.close()
        hub.kill()
        hub.wait()
        # both fail with the router, long before their requests' own timeouts (minutes) would end them
        r = squat.result(timeout=30)
        assert r.text == "Shafer is not responding." and not r.ok
        r = Background(team.say, "dempster, do a squat", "brad").result(timeout=30)
        assert r.text == "Dempster is not responding." and not r.ok
        hub = router(port)
        deadline = time.monotonic() + 30
        while True:
            r = team.say("what can you do, shafer", "brad")
            if r.ok or time.monotonic() > deadline:
                break
            time.sleep(0.5)
        assert r.ok and r.text.startswith("Shafer: "), r.text
        team.team.agent("shafer").call("body", "configure", {"pace": None})
        r = team.say("shafer, do a squat", "brad")
        assert r.ok, r.text
        assert team.holds(parse_term("not(raised(shafer,arms))"))      # the change, kept through it all
        assert [str(s) for s in team.script("squat", "shafer").steps][-1] == "lower(?act,arms)"
    finally:
        team.close()
        stop_processes([hub])
