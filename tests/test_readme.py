"""README's examples: the "Where the paper lives" table names real files and real functions, so it stays a
true map; the "Use it from Python" block runs and prints what README says it prints."""

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def paper_table() -> list[str]:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("## Where the paper lives", 1)[1].split("\n## ", 1)[0]
    return [line for line in section.splitlines() if line.startswith("| ") and not line.startswith("| the paper")
            and not line.startswith("| ---")]


def test_every_file_and_name_in_the_paper_table_exists():
    rows = paper_table()
    assert len(rows) >= 15
    checked = 0
    for row in rows:
        where = row.split(" | ", 1)[1]
        # "`agent/operators.py` — `insert_step`, `append_step`; ..." : each file, then the names after its dash
        for part in re.split(r";|, validated|, with its|, applied|, stored|, raised|, said", where):
            files = re.findall(r"`([\w/]+\.(?:py|lark|yaml))`", part)
            if not files:
                continue
            path = ROOT / files[0]
            assert path.exists(), f"{files[0]} (in: {row})"
            after = part.split("—", 1)[1] if "—" in part else ""
            source = path.read_text(encoding="utf-8") if path.is_file() else ""
            for name in re.findall(r"`([A-Za-z_][\w.]*)`", after):
                if name.endswith(".py") or "." in name and name.split(".")[0] in ("generator", "reference", "run"):
                    continue
                leaf = name.split(".")[-1]
                assert re.search(rf"^\s*(def|class) {re.escape(leaf)}\b", source, re.M), f"{name} in {files[0]}"
                checked += 1
    assert checked >= 25


def section(title: str) -> str:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    return text.split(f"## {title}\n", 1)[1].split("\n## ", 1)[0]


def test_the_python_example_runs_and_prints_what_readme_says(tmp_path):
    part = section("Use it from Python")
    code = re.search(r"```python\n(.*?)```", part, re.S).group(1)
    printed = re.search(r"It prints:\n\n```text\n(.*?)```", part, re.S).group(1)
    assert "from minidiarc.app import" in code
    run = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr[-3000:]
    assert run.stdout == printed, run.stdout


def test_every_name_the_python_example_imports_is_the_package_roots():
    import minidiarc.app
    code = re.search(r"```python\n(.*?)```", section("Use it from Python"), re.S).group(1)
    names = re.search(r"from minidiarc\.app import \(?([^)]*?)\)?\n\n", code, re.S).group(1)
    for name in re.findall(r"\w+", names):
        assert name in minidiarc.app.__all__, name
    assert set(minidiarc.app.__all__) <= set(dir(minidiarc.app))


def test_every_transcript_the_cases_table_names_exists():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("## The paper's cases and its user-study tasks", 1)[1].split("\n## ", 1)[0]
    rows = [ln for ln in section.splitlines() if ln.startswith("| `")]
    named = [n for row in rows for n in re.findall(r"`([^`]+)`", row.split(" | ")[0])]
    assert len(rows) == 6 and len(named) == 8, named
    for name in named:
        assert (ROOT / "transcripts" / f"{name}.yaml").is_file(), f"README's cases table names {name}"


# --- README's shell examples, run as written ------------------------------------------------------------
#
# Every ```sh block of README.md runs here as a newcomer would type it, each command through bash, with two
# things of the machine's replaced so that runs never meet: HOME is a temporary directory (the default
# stores, the REPL's history) and "/tmp/" a temporary one (README's stores /tmp/db, /tmp/naos). The two-host
# example's addresses become two loopback ports (nothing here may leave 127.0.0.1). Commands that serve
# (web, up, router, component) run in the background until they say they are up, and are stopped with
# Ctrl-C (SIGINT) as README says, each required to exit 0; the REPL is fed the lines its comment quotes; the
# test suite runs for a time limit. README's blocks that are no commands (the team file, the JSON5 config)
# are written as the files they name.

import json
import os
import shlex
import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass

import pytest

if os.environ.get("MINIDIARC_README_RUN"):      # README's own `python -m pytest`, run below: not again inside it
    pytest.skip("running inside README's test-suite example", allow_module_level=True)


@dataclass(frozen=True)
class Block:
    line: int           # where its fence opens
    lang: str
    text: str

    def commands(self) -> list[str]:
        """Its command lines (continuations joined), without the lines that are only comments."""
        out, joined = [], ""
        for raw in self.text.splitlines():
            joined += raw.rstrip()
            if joined.endswith("\\"):
                joined = joined[:-1] + " "
                continue
            if joined.strip() and not joined.lstrip().startswith("#"):
                out.append(joined.strip())
            joined = ""
        return out


def readme_blocks(langs=None) -> list[Block]:
    lines = (ROOT / "README.md").read_text(encoding="utf-8").splitlines()
    blocks, open_at, lang, body = [], None, "", []
    for n, line in enumerate(lines, 1):
        if line.startswith("```"):
            if open_at is None:
                open_at, lang, body = n, line[3:].strip(), []
            else:
                blocks.append(Block(open_at, lang, "\n".join(body) + "\n"))
                open_at = None
        elif open_at is not None:
            body.append(line)
    return [b for b in blocks if langs is None or b.lang in langs]


def shell_blocks() -> list[Block]:
    return readme_blocks({"sh", "bash", "shell", "console"})


def block_starting(words: str) -> Block:
    found = [b for b in shell_blocks() if b.commands() and b.commands()[0].startswith(words)]
    assert len(found) == 1, f"README has {len(found)} shell blocks starting with {words!r}"
    return found[0]


def block_after(block: Block, lang: str) -> Block:
    """The nearest block of ``lang`` around ``block`` (a file README shows with the commands that use it)."""
    near = sorted((abs(b.line - block.line), b.line, b) for b in readme_blocks({lang}))
    assert near, f"README has no {lang} block"
    return near[0][2]


class Shell:
    """Commands as README writes them, in ``cwd`` with a temporary HOME and "/tmp/"; what they print."""

    def __init__(self, tmp_path, cwd=ROOT, subs=()):
        self.cwd = cwd
        self.tmp = tmp_path / "tmp"
        self.tmp.mkdir()
        home = tmp_path / "home"
        home.mkdir()
        self.subs = [("/tmp/", f"{self.tmp}/"), *subs]
        self.env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTEST_", "MINIDIARC_"))}
        self.env.update(HOME=str(home), XDG_STATE_HOME=str(home / ".local" / "state"), COLUMNS="200",
                        TERM="dumb", PATH=f"{ROOT / '.venv' / 'bin'}{os.pathsep}{os.environ.get('PATH', '')}")
        self.env.pop("XDG_DATA_HOME", None)
        self.serving: list[tuple[str, subprocess.Popen, list[str]]] = []

    def _as_run(self, command: str) -> str:
        for old, new in self.subs:
            command = command.replace(old, new)
        return command

    def run(self, command: str, stdin: str = "", timeout: float = 600.0, exit: int = 0) -> str:
        """Run ``command`` to its end; it must exit ``exit``. Its output (stdout and stderr)."""
        r = subprocess.run(["bash", "-c", self._as_run(command)], cwd=self.cwd, env=self.env, input=stdin,
                           capture_output=True, text=True, timeout=timeout)
        assert r.returncode == exit, f"README's {command!r} exited {r.returncode}:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
        return r.stdout + r.stderr

    def run_for(self, command: str, seconds: float, said: bool = True) -> str:
        """Run ``command`` for at most ``seconds`` (then Ctrl-C): it must have exited 0 by then, or be
        still at work with no error said (``said``: as far as its output shows; the caller judges it
        otherwise). Its output."""
        proc = subprocess.Popen(["bash", "-c", self._as_run(command)], cwd=self.cwd, env=self.env,
                                stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                text=True, start_new_session=True)
        try:
            out, _ = proc.communicate(timeout=seconds)
            assert proc.returncode == 0, f"README's {command!r} exited {proc.returncode}:\n{out[-3000:]}"
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGINT)
            out, _ = proc.communicate(timeout=60)
            before = out.split("KeyboardInterrupt")[0].split("error: interrupted")[0]
            errors = [ln for ln in before.splitlines() if ln.lstrip().lower().startswith("error")]
            assert before.strip(), out[-3000:]
            assert not said or (not errors and "Traceback" not in before), out[-3000:]
        return out

    def start(self, command: str, ready: str, timeout: float = 180.0) -> list[str]:
        """Start a command that serves, in the background, and wait until it prints ``ready``."""
        proc = subprocess.Popen(["bash", "-c", "exec " + self._as_run(command)], cwd=self.cwd, env=self.env,
                                stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                text=True, start_new_session=True)
        lines: list[str] = []
        seen = threading.Event()

        def read():
            for line in proc.stdout:
                lines.append(line)
                if ready in line:
                    seen.set()
            seen.set()
        threading.Thread(target=read, daemon=True).start()
        self.serving.append((command, proc, lines))
        assert seen.wait(timeout) and any(ready in ln for ln in lines), \
            f"README's {command!r} did not say {ready!r}:\n{''.join(lines)[-3000:]}"
        return lines

    def stop_all(self) -> None:
        """Ctrl-C to each command still serving, the last started first; each must exit 0."""
        failures = []
        for command, proc, lines in reversed(self.serving):
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGINT)
            try:
                code = proc.wait(60)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                code = proc.wait()
            if code != 0:
                failures.append(f"{command!r} exited {code}:\n{''.join(lines)[-2000:]}")
        self.serving.clear()
        assert not failures, "\n".join(failures)


def _kind(command: str) -> str:
    """What a README command is, by its ``minidiarc`` subcommand (or its program)."""
    words = shlex.split(command, comments=True)
    if not words:
        return ""
    if words[0].endswith("minidiarc"):
        return words[1]
    return os.path.basename(words[0])


READY = {"web": "open http://", "up": "is up", "router": "listening on", "component": "are up"}


def quoted(command: str) -> list[str]:
    """The utterances a command's comment quotes ("hello shafer", "do a squat", ...)."""
    comment = command.split("#", 1)[1] if "#" in command else ""
    return [q for q in comment.split('"')[1::2]]


@pytest.fixture
def shell(tmp_path):
    assert (ROOT / ".venv" / "bin" / "minidiarc").exists(), \
        "README's commands use .venv/bin/minidiarc: make .venv as README's first command does"
    s = Shell(tmp_path)
    try:
        yield s
    finally:
        s.stop_all()


def test_the_setup_and_the_test_suite_run_as_written_in_a_fresh_copy(tmp_path):
    """A fresh copy of the tracked files; README's first command (a venv, the install from the registry,
    every transcript) for up to six minutes, then its test command for a minute and a half (it is the suite
    this test is part of: it must collect, start its workers and fail nothing meanwhile)."""
    copy = tmp_path / "clone"
    files = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, text=True, check=True)
    for name in filter(None, files.stdout.split("\0")):
        if (ROOT / name).is_file():
            (copy / name).parent.mkdir(parents=True, exist_ok=True)
            (copy / name).write_bytes((ROOT / name).read_bytes())
    shell = Shell(tmp_path, cwd=copy)
    (setup,) = block_starting("python3 -m venv").commands()
    out = shell.run_for(setup, 360)
    assert (copy / ".venv" / "bin" / "minidiarc").exists(), out[-3000:]
    assert "FAIL" not in out and "✗" not in out and "01-pass-the-knife" in out, out[-3000:]
    if "transcripts: " in out:                                  # it finished within the limit: all of them
        assert " 0 failed" in out.split("transcripts: ")[1], out[-2000:]
    (suite,) = block_starting(".venv/bin/python -m pytest").commands()
    shell.env["MINIDIARC_README_RUN"] = "1"
    out = shell.run_for(suite, 90, said=False)    # the interrupt may land in a test: its traceback is no failure
    assert "bringing up nodes" in out and "ERROR" not in out and "FAILED" not in out, out[-3000:]
    progress = "".join(ln.split(" [")[0] for ln in out.splitlines() if ln and set(ln.split(" [")[0]) <= set(".sxXFE"))
    assert "F" not in progress and "E" not in progress, out[-3000:]


def test_the_web_console_and_the_curl_example(shell):
    (web,) = block_starting(".venv/bin/minidiarc web").commands()
    shell.start(web, READY["web"])
    (curl,) = block_starting("curl").commands()
    answer = json.loads(shell.run(curl))
    assert answer["ok"] and answer["text"].startswith("Ok")


def test_the_store_and_command_line_examples(shell):
    outputs = {}
    for command in block_starting(".venv/bin/minidiarc parse").commands():
        kind = _kind(command)
        outputs[kind] = shell.run_for(command, 30) if kind == "bench" else shell.run(command)
    assert outputs["parse"].startswith("modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))")
    assert "pickUp: inserted success post-condition holding(?act1,?obj)" in outputs["modify"]
    assert outputs["scripts"].count("name: pickUp") == 2
    assert "450/450" in outputs["eval"]                        # as its comment says
    assert "..." in outputs["bench"]                           # at work on its first families


def test_the_team_examples(shell):
    block = block_starting(".venv/bin/minidiarc repl --team")
    team_file = block_after(block, "yaml")
    assert team_file.text.startswith("robots:")
    shell.cwd = shell.tmp.parent / "work"
    shell.cwd.mkdir()
    (shell.cwd / "team.yaml").write_text(team_file.text)
    (shell.cwd / ".venv").symlink_to(ROOT / ".venv")
    said = []
    for command in block.commands():
        kind = _kind(command)
        if kind == "repl":
            lines = quoted(command)
            assert lines, command
            out = shell.run(command, stdin="\n".join(lines) + "\n")
            assert out.count("robot: ") >= len(lines) and "Shafer: Hello, Brad." in out, out
        elif kind in READY:
            shell.start(command, READY[kind])
        else:
            said.append(shell.run(command))
    assert said[-1].strip().endswith("Shafer: Ok.")             # as its comment says
    shell.stop_all()
    assert "lower(?act,arms)" in (shell.tmp / "naos" / "squat.yaml").read_text()


def test_the_two_hosts_example_on_two_loopback_ports(shell):
    from minidiarc.agent.bus import free_port
    block = block_starting("minidiarc router")
    config = block_after(block, "json5")
    pa, pb = free_port(), free_port()
    shell.subs += [("tcp/192.168.1.20:7447", f"tcp/127.0.0.1:{pa}"), ("tcp/192.168.1.10:7447", f"tcp/127.0.0.1:{pb}")]
    shell.cwd = shell.tmp.parent / "work"
    shell.cwd.mkdir()
    team_file = block_after(block_starting(".venv/bin/minidiarc repl --team"), "yaml")
    (shell.cwd / "team.yaml").write_text(team_file.text)
    text = "\n".join(ln for ln in config.text.splitlines() if not ln.lstrip().startswith("//"))
    assert "tcp/127.0.0.1:7447" in text
    (shell.cwd / "ws.json5").write_text(text.replace("tcp/127.0.0.1:7447", f"tcp/127.0.0.1:{pb}"))
    (shell.cwd / "robot-pc.json5").write_text(text.replace("tcp/127.0.0.1:7447", f"tcp/127.0.0.1:{pa}"))
    replies = []
    for command in block.commands():
        kind = _kind(command)
        if kind in READY:
            lines = shell.start(command, READY[kind])
            assert not any("all interfaces" in ln for ln in lines), "".join(lines)
        else:
            replies.append(shell.run(command))
    assert replies == ["Shafer: Ok.\n"] or replies[-1].strip().endswith("Shafer: Ok."), replies
    # the robot's computer's router dies: the robot says its body does not answer, at once
    command, robot_pc, _ = shell.serving[0]
    assert "192.168.1.20" in command
    os.killpg(robot_pc.pid, signal.SIGINT)
    assert robot_pc.wait(30) == 0
    said = shell.run(block.commands()[-1], exit=1)
    assert said.strip().endswith("Shafer: Sorry, I cannot do a squat because my body is not responding."), said
    # the workstation's own router dies: say gives up after its wait and says no router answered
    command, ws, _ = next(x for x in shell.serving if "192.168.1.10" in x[0])
    os.killpg(ws.pid, signal.SIGINT)
    assert ws.wait(30) == 0
    said = shell.run(block.commands()[-1], exit=1)
    assert "error: nothing answers at ws.json5: no zenoh router answered within 5 s" in said, said


def test_every_shell_block_of_the_readme_is_run_here():
    starts = {"python3 -m venv", ".venv/bin/python -m pytest", ".venv/bin/minidiarc web", "curl",
              ".venv/bin/minidiarc parse", ".venv/bin/minidiarc repl --team", "minidiarc router"}
    blocks = shell_blocks()
    assert len(blocks) == len(starts), [b.line for b in blocks]
    for b in blocks:
        assert any(b.commands()[0].startswith(s) for s in starts), f"README line {b.line}: no test runs {b.text!r}"
