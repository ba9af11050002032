"""The REPL driven as a person drives it: a real terminal (a pty), typed lines, Ctrl-C, Ctrl-D."""

import fcntl
import os
import re
import select
import signal
import struct
import subprocess
import sys
import termios
import time
from pathlib import Path

import pytest

from minidiarc.agent.store import copy_store, shipped_db_path

ANSI = re.compile(r"\x1b\[[0-9;?]*[A-Za-z]")


class Terminal:
    def __init__(self, args, env):
        self.master, slave = os.openpty()
        fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 50, 160, 0, 0))
        self.proc = subprocess.Popen(args, stdin=slave, stdout=slave, stderr=slave, env=env, close_fds=True)
        os.close(slave)
        self.seen = ""

    def read_until(self, pattern, timeout=60.0):
        deadline = time.monotonic() + timeout
        rx = re.compile(pattern)
        while True:
            m = rx.search(self.seen)
            if m:
                out, self.seen = self.seen[:m.end()], self.seen[m.end():]
                return out
            left = deadline - time.monotonic()
            if left <= 0:
                raise AssertionError(f"no {pattern!r} within {timeout} s; screen so far:\n{self.seen}")
            r, _, _ = select.select([self.master], [], [], min(left, 0.5))
            if r:
                try:
                    chunk = os.read(self.master, 65536).decode("utf-8", "replace")
                except OSError:  # the other end closed
                    raise AssertionError(f"the REPL ended; screen:\n{self.seen}") from None
                self.seen += ANSI.sub("", chunk).replace("\r", "")

    def type(self, text):
        os.write(self.master, text.encode())

    def interrupt_at_the_prompt(self, timeout: float = 60.0) -> str:
        """Ctrl-C at the prompt until the REPL says "(Ctrl-D quits)". Readline shows the prompt before it
        waits on the terminal; a Ctrl-C that lands in between is acted on only with the next signal (or
        after the next line), so it is sent again each half second until it is answered."""
        deadline = time.monotonic() + timeout
        while True:
            self.proc.send_signal(signal.SIGINT)
            try:
                return self.read_until(r"\(Ctrl-D quits\)", timeout=0.5)
            except AssertionError:
                if self.proc.poll() is not None or time.monotonic() > deadline:
                    raise

    def work_ticks(self) -> int:
        """Clock ticks of CPU the REPL's threads other than the reading one have used: the robot's work
        (its simulation, its bus); they stay still while the REPL waits at the prompt."""
        total = 0
        for task in Path(f"/proc/{self.proc.pid}/task").iterdir():
            if task.name != str(self.proc.pid):
                try:
                    fields = (task / "stat").read_text().rsplit(")", 1)[1].split()
                except OSError:     # the thread has just ended
                    continue
                total += int(fields[11]) + int(fields[12])      # utime, stime
        return total

    def wait_working(self, since: int, ticks: int = 2, timeout: float = 30.0) -> None:
        """Until the robot has worked ``ticks`` more than ``since``: the line was read and acted on, so
        the REPL waits on the robot now."""
        deadline = time.monotonic() + timeout
        while self.work_ticks() < since + ticks:
            if time.monotonic() > deadline:
                raise AssertionError(f"the robot did not start working within {timeout} s; screen:\n{self.seen}")
            time.sleep(0.005)

    def close(self):
        if self.proc.poll() is None:
            self.proc.kill()
        self.proc.wait(timeout=10)
        os.close(self.master)


@pytest.fixture
def repl(tmp_path):
    db = copy_store(shipped_db_path(), tmp_path / "db")
    env = dict(os.environ, XDG_STATE_HOME=str(tmp_path / "state"), COLUMNS="200", TERM="dumb")
    t = Terminal([sys.executable, "-m", "minidiarc.app.cli", "repl", "--db", str(db)], env)
    try:
        t.read_until(r"brad> ")
        yield t
    finally:
        t.close()


def test_a_session_with_nonsense_commands_ctrl_c_and_ctrl_d(repl, tmp_path):
    repl.type("Pass me the knife.\n")
    assert "robot: Ok." in repl.read_until(r"brad> ")
    repl.type("blorp the knife\n")
    assert "Sorry, I don't understand the word 'blorp'" in repl.read_until(r"brad> ")
    repl.type("%%%% ))) \u2603\u2603\n")
    assert "Sorry, I" in repl.read_until(r"brad> ")
    repl.type("When you pass me the knife replace move the knife forward with move the knife toward me.\n")
    assert "toward you instead of forward" in repl.read_until(r"brad> ")
    repl.type("/diff\n")
    screen = repl.read_until(r"brad> ")
    assert "-  - moveObj(?act1,?obj,forward)" in screen and "+  - moveObj(?act1,?obj,toward(?act2))" in screen
    repl.type("/show pass\n")
    assert "moveObj(?act1,?obj,toward(?act2))" in repl.read_until(r"brad> ")
    repl.type("/shwo pass\n")
    assert "Did you mean /show?" in repl.read_until(r"brad> ")
    repl.type("/show\n")
    assert "/show takes the name of one script" in repl.read_until(r"brad> ")
    repl.type("/beliefs\n")
    repl.read_until(r"brad> ")
    repl.type("/world\n")
    assert "on(knife,table)" in repl.read_until(r"brad> ")
    picture = tmp_path / "scene.png"
    repl.type(f"/picture {picture}\n")
    repl.read_until(r"brad> ")
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # Ctrl-C at the prompt: the session goes on
    assert "Ctrl-D quits" in repl.interrupt_at_the_prompt()
    # Ctrl-C while the robot acts: it stops (or had finished) and the session goes on
    idle = repl.work_ticks()
    repl.type("Pass me the knife.\n")
    repl.wait_working(since=idle)
    repl.proc.send_signal(signal.SIGINT)
    screen = repl.read_until(r"robot: [^\n]*\n")
    repl.type("Describe how to pass me the knife.\n")
    assert "To pass you the knife" in repl.read_until(r"brad> .*To pass you the knife[^\n]*\n|To pass you the knife[^\n]*\n")
    repl.read_until(r"brad> ")
    # Ctrl-D quits cleanly
    repl.type("\x04")
    assert repl.proc.wait(timeout=30) == 0
    history = tmp_path / "state" / "minidiarc" / "repl_history"
    assert "Pass me the knife." in history.read_text()


def test_history_shows_who_changed_what(repl):
    repl.type("When you pass me the knife replace move the knife forward with move the knife toward me.\n")
    repl.read_until(r"brad> ")
    repl.type("/history pass\n")
    screen = repl.read_until(r"brad> ")
    assert "version 1 (import, replaced" in screen
    assert re.search(r"version 2 \(overwrite, current, \d{4}-\d\d-\d\d \d\d:\d\d\) brad: 'When you pass me the knife", screen), screen
