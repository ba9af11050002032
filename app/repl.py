"""The interactive dialogue: a person talks to the robot at a terminal.

Lines are read with :mod:`readline` (editing, and a history file that persists between sessions);
replies are styled apart from the person's words by one theme. A line starting with ``/`` is a command
for looking at the robot (its scripts, one script as a table, the last change as a diff, beliefs, the
world, a picture); anything else is said to the robot. Whatever is typed gets an answer and the session
goes on; Ctrl-C cancels the goal that is running (or the line being typed), Ctrl-D quits.

The REPL drives a dialogue object (:class:`minidiarc.app.dialogue.Dialogue`) and never a component.
"""

from __future__ import annotations

import concurrent.futures
import os
import shlex
import time
from pathlib import Path
from typing import Callable

from rich.console import Console
from rich.markup import escape
from rich.theme import Theme

from minidiarc.app.describe import diff, script_table
from minidiarc.app.dialogue import RESET
from minidiarc.agent.errors import MinidiarcError

THEME = Theme({"person": "bold cyan", "robot": "magenta", "robot.fail": "bold red", "hint": "dim",
               "diff.add": "green", "diff.del": "red", "title": "bold"})

HELP = """\
Talk to the robot in plain English, for example:
  Pass me the knife.
  Describe how to do a squat.
  When you pass me the knife replace move the knife forward with move the knife toward me.
Commands:
  /scripts            the scripts the robot knows
  /show NAME          one script, laid out like the paper's tables
  /history NAME       every version of a script, with who changed it
  /diff               the last change, before and after
  /beliefs            what the robot believes
  /world              what is true in the simulator
  /picture [FILE]     a picture of the scene, what it shows labelled (PNG)
  /reset [SCENE]      lay the scene out again, or a named one of the robot's
                      (kinova: set-the-table, clear-the-plate); skills and beliefs stay
  /speaker NAME       who is talking (now: {speaker})
  /help               this text
  /quit               leave (or Ctrl-D)
Ctrl-C stops the robot's current action."""


def _block_sigint() -> None:
    """Ctrl-C is the reading thread's business; the thread that waits on the robot must not take it."""
    import signal
    signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})


def history_path() -> Path:
    base = Path(os.environ.get("XDG_STATE_HOME", Path.home() / ".local" / "state"))
    return base / "minidiarc" / "repl_history"


class Repl:
    def __init__(self, dialogue, speaker: str = "brad", console: Console | None = None,
                 read: Callable[[str], str] | None = None, history: Path | None = None,
                 snapshots: Path | None = None):
        self.dialogue = dialogue
        self.speaker = speaker
        self.console = console or Console(theme=THEME, highlight=False)
        self._read = read or input
        self._history = history
        self._snapshots = snapshots
        self._turn = 0
        self._pool = concurrent.futures.ThreadPoolExecutor(max_workers=1, thread_name_prefix="repl-goal",
                                                           initializer=_block_sigint)
        self.commands = {"scripts": self.cmd_scripts, "show": self.cmd_show, "history": self.cmd_history,
                         "diff": self.cmd_diff, "beliefs": self.cmd_beliefs, "world": self.cmd_world,
                         "picture": self.cmd_picture, "reset": self.cmd_reset, "speaker": self.cmd_speaker, "help": self.cmd_help}

    # --- the loop -----------------------------------------------------------------------------------

    def run(self) -> int:
        self._setup_readline()
        self.console.print(f"[title]minidiarc[/title] [hint]— talking to the robot as {escape(self.speaker)}; "
                           f"/help for help, Ctrl-D to quit[/hint]")
        try:
            while True:
                try:
                    line = self._read(f"{self.speaker}> ")
                except KeyboardInterrupt:
                    self.console.print("[hint](Ctrl-D quits)[/hint]")
                    continue
                except EOFError:
                    self.console.print()
                    return 0
                line = line.strip()
                if not line:
                    continue
                if line in ("/quit", "/exit"):
                    return 0
                self.handle(line)
        finally:
            self._save_history()
            self._pool.shutdown(wait=False, cancel_futures=True)

    def handle(self, line: str) -> None:
        """Answer one line; never raises."""
        try:
            if line.startswith("/"):
                self.command(line[1:])
            else:
                self.say(line)
        except MinidiarcError as e:
            self.console.print(f"[robot.fail]{escape(str(e))}[/robot.fail]")
        except Exception as e:  # the session must go on whatever broke; say what it was
            self.console.print(f"[robot.fail]Something went wrong inside me: {escape(type(e).__name__)}: "
                               f"{escape(str(e))}[/robot.fail]")

    def say(self, text: str) -> None:
        future = self._pool.submit(self.dialogue.say, text, self.speaker)
        while True:
            try:
                reply = future.result(timeout=0.2)
                break
            except concurrent.futures.TimeoutError:
                continue
            except KeyboardInterrupt:
                self.dialogue.cancel()
                self.console.print("[hint](stopping)[/hint]")
                try:
                    reply = future.result(timeout=10)
                except (concurrent.futures.TimeoutError, KeyboardInterrupt):
                    self.console.print("[robot.fail]The robot did not stop in time.[/robot.fail]")
                    return
                break
        style = "robot" if getattr(reply, "ok", True) else "robot.fail"
        self.console.print(f"[{style}]robot: {escape(reply.text)}[/{style}]", soft_wrap=True)
        if self._snapshots is not None:
            self._turn += 1
            self._snapshots.mkdir(parents=True, exist_ok=True)
            self.dialogue.snapshot(self._snapshots / f"turn-{self._turn:03d}.png")

    def command(self, text: str) -> None:
        try:
            words = shlex.split(text)
        except ValueError as e:
            self.console.print(f"[robot.fail]{escape(str(e))}[/robot.fail]")
            return
        if not words:
            return self.cmd_help([])
        fn = self.commands.get(words[0])
        if fn is None:
            import difflib
            close = difflib.get_close_matches(words[0], self.commands, n=1)
            hint = f" Did you mean /{close[0]}?" if close else ""
            self.console.print(f"[robot.fail]No command /{escape(words[0])}.{hint}[/robot.fail] [hint]/help lists them.[/hint]")
            return
        fn(words[1:])

    # --- commands -----------------------------------------------------------------------------------

    def cmd_help(self, args) -> None:
        self.console.print(escape(HELP.format(speaker=self.speaker)), markup=True)

    def cmd_scripts(self, args) -> None:
        for s in self.dialogue.scripts():
            kind = "primitive" if s.primitive else f"{len(s.steps)} steps"
            self.console.print(f"  {escape(str(s.head))}  [hint]{kind}[/hint]")

    def script_name(self, words: list[str]) -> str | None:
        """The script ``words`` name, in any case and with or without spaces ("pickup", "pick up" and
        "PICKUP" are pickUp); None, after saying which names come close, when there is none."""
        wanted = "".join(words)
        names = sorted({s.name for s in self.dialogue.scripts()})
        if wanted in names:
            return wanted
        lowered = {n.lower(): n for n in names}
        if wanted.lower() in lowered:
            return lowered[wanted.lower()]
        import difflib
        close = [lowered[c] for c in difflib.get_close_matches(wanted.lower(), lowered, n=3, cutoff=0.6)]
        hint = f" Did you mean {' or '.join(close)}?" if close else " /scripts lists the ones I know."
        self.console.print(f"[robot.fail]I know no script called {escape(' '.join(words))}.{escape(hint)}[/robot.fail]")
        return None

    def cmd_show(self, args) -> None:
        if not args:
            self.console.print("[robot.fail]/show takes the name of one script, e.g. /show pass[/robot.fail]")
            return
        name = self.script_name(args)
        s = self.dialogue.script(name) if name else None
        if s is not None:
            self.console.print(script_table(s))

    def cmd_history(self, args) -> None:
        if not args:
            self.console.print("[robot.fail]/history takes the name of one script[/robot.fail]")
            return
        name = self.script_name(args)
        for v in self.dialogue.versions(name) if name else []:
            mark = "current" if getattr(v, "current", False) else "live" if getattr(v, "live", False) else "replaced"
            when = v.meta.get("time")
            stamp = time.strftime("%Y-%m-%d %H:%M", time.localtime(when)) if isinstance(when, (int, float)) else ""
            who = v.meta.get("speaker", "")
            said = v.meta.get("utterance") or v.meta.get("predicate") or ""
            line = f"  version {v.number} [hint]({v.event}, {mark}{', ' + stamp if stamp else ''})[/hint]"
            if who or said:
                line += f" {escape(who)}{': ' if who and said else ''}{escape(repr(said) if said else '')}"
            self.console.print(line, soft_wrap=True)

    def cmd_diff(self, args) -> None:
        change = self.dialogue.last_change()
        if change is None:
            self.console.print("[hint]Nothing has been changed yet.[/hint]")
            return
        before, after = change
        for line in diff(before, after):
            style = "diff.add" if line.startswith("+") else "diff.del" if line.startswith("-") else None
            self.console.print(f"[{style}]{escape(line)}[/{style}]" if style else escape(line))

    def cmd_beliefs(self, args) -> None:
        facts = self.dialogue.beliefs()
        if not facts:
            self.console.print("[hint]I believe nothing in particular.[/hint]")
        for f in facts:
            self.console.print(f"  {escape(str(f))}")

    def cmd_world(self, args) -> None:
        for f in self.dialogue.facts():
            self.console.print(f"  {escape(str(f))}")

    def cmd_picture(self, args) -> None:
        from minidiarc.app.picture import SIZE, labelled
        path = Path(args[0]) if args else Path("minidiarc-scene.png")
        png, labels = self.dialogue.picture(*SIZE)
        try:
            path.write_bytes(labelled(png, labels))
        except OSError as e:
            self.console.print(f"[robot.fail]Cannot write {escape(str(path))}: {escape(e.strerror or str(e))}[/robot.fail]")
            return
        self.console.print(f"[hint]wrote {escape(str(path))} ({SIZE[0]}×{SIZE[1]}, "
                           f"{len(labels)} things labelled)[/hint]")

    def cmd_reset(self, args) -> None:
        name = "-".join(args).lower() or None          # "/reset clear the plate" names clear-the-plate
        if name is not None:
            names = self.dialogue.scene_names()
            if name not in names:
                known = f"the scenes I know: {', '.join(names)}" if names else "here there is only the one scene"
                self.console.print(f"[robot.fail]I know no scene called {escape(' '.join(args))}; "
                                   f"{escape(known)}.[/robot.fail]")
                return
        self.dialogue.reset_scene(name)
        self.console.print(f"[robot]robot: {escape(RESET)}[/robot]")

    def cmd_speaker(self, args) -> None:
        if len(args) != 1:
            self.console.print(f"[hint]The speaker is {escape(self.speaker)}.[/hint]")
            return
        self.speaker = args[0].lower()
        self.console.print(f"[hint]Now talking as {escape(self.speaker)}.[/hint]")

    # --- readline -----------------------------------------------------------------------------------

    def _setup_readline(self) -> None:
        if self._read is not input:
            return
        try:
            import readline
        except ImportError:  # no line editing on this platform: plain input still works
            return
        path = self._history or history_path()
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            if path.exists():
                readline.read_history_file(str(path))
        except OSError:
            pass
        readline.set_history_length(1000)
        self._history = path

    def _save_history(self) -> None:
        if self._history is None or self._read is not input:
            return
        try:
            import readline
            readline.write_history_file(str(self._history))
        except (ImportError, OSError):
            pass
