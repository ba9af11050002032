"""Running transcripts: say each turn to a live robot session and check what the transcript expects.

The player knows nothing of components or simulators: it drives a :class:`Session` (what the dialogue
assembly provides — one process or many) and records, for every turn, what was said, what the robot
answered and each check with its outcome. Results render as rich text or JSON.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Protocol

from minidiarc.agent import codec
from minidiarc.agent.script import CONDITION_KINDS, ActionScript
from minidiarc.agent.terms import Compound
from minidiarc.app.reply import Reply
from minidiarc.app.transcript import Transcript, Turn


class Session(Protocol):
    """A live robot that a transcript can talk to and inspect."""

    def say(self, text: str, speaker: str) -> Reply: ...

    def holds(self, formula: Compound) -> bool: ...

    def believes(self, formula: Compound) -> bool: ...

    def script(self, name: str) -> ActionScript | None: ...

    def snapshot(self, path: Path) -> None: ...

    def reset_scene(self) -> None: ...

    def close(self) -> None: ...


@dataclass
class Check:
    what: str
    ok: bool
    detail: str = ""


@dataclass
class TurnResult:
    line: int
    speaker: str
    said: str
    reply: str
    goal: str | None
    checks: list[Check] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return all(c.ok for c in self.checks)


@dataclass
class TranscriptResult:
    path: str
    turns: list[TurnResult] = field(default_factory=list)
    error: str | None = None

    @property
    def ok(self) -> bool:
        return self.error is None and all(t.ok for t in self.turns)

    @property
    def counts(self) -> tuple[int, int]:
        checks = [c for t in self.turns for c in t.checks]
        return sum(c.ok for c in checks), sum(not c.ok for c in checks) + (self.error is not None)

    def to_json(self) -> dict:
        return {"path": self.path, "ok": self.ok, "error": self.error,
                "turns": [{"line": t.line, "speaker": t.speaker, "say": t.said, "reply": t.reply, "goal": t.goal,
                           "ok": t.ok, "checks": [vars(c) for c in t.checks]} for t in self.turns]}


def compare_script(expected: dict, actual: ActionScript | None) -> Check:
    """The excerpt's keys against the stored current version: steps in order, conditions as sets."""
    name = expected["name"]
    if actual is None:
        return Check(f"script {name}", False, f"no script named {name}")
    have = codec.to_dict(actual)
    diffs = []
    for key, want in expected.items():
        if key == "name":
            continue
        got = have.get(key, [])
        if key in CONDITION_KINDS:
            same = set(want) == set(got)
        else:
            same = list(want) == list(got)
        if not same:
            diffs.append(f"{key}: expected {want}, stored {got}")
    return Check(f"script {name}", not diffs, "; ".join(diffs))


def play_turn(session: Session, turn: Turn, speaker: str) -> TurnResult:
    if turn.reset:
        session.reset_scene()
    reply = session.say(turn.say, speaker)
    goal = str(reply.goal) if reply.goal is not None else None
    result = TurnResult(turn.line, speaker, turn.say, reply.text, goal)
    checks = result.checks
    if turn.goal is not None:
        checks.append(Check(f"goal {turn.goal}", goal == str(turn.goal),
                            "" if goal == str(turn.goal) else f"understood {goal or 'nothing'}"))
    if turn.reply is not None:
        ok = turn.reply.search(reply.text) is not None
        checks.append(Check(f"reply /{turn.reply.pattern}/", ok, "" if ok else f"replied {reply.text!r}"))
    if turn.script is not None:
        checks.append(compare_script(turn.script, session.script(turn.script["name"])))
    for f in turn.world:
        ok = session.holds(f)
        checks.append(Check(f"world {f}", ok, "" if ok else "does not hold in the simulator"))
    for f in turn.belief:
        ok = session.believes(f)
        checks.append(Check(f"belief {f}", ok, "" if ok else "the robot does not believe it"))
    return result


def play(transcript: Transcript, open_session: Callable[[Transcript], Session],
         snapshots: Path | None = None, on_turn: Callable[[TurnResult], None] | None = None) -> TranscriptResult:
    """Play one transcript on a fresh session; a turn that raises ends the transcript as failed."""
    out = TranscriptResult(transcript.path)
    session = None
    try:
        session = open_session(transcript)
        for i, turn in enumerate(transcript.turns, 1):
            result = play_turn(session, turn, turn.speaker or transcript.speaker)
            out.turns.append(result)
            if snapshots is not None:
                snapshots.mkdir(parents=True, exist_ok=True)
                session.snapshot(snapshots / f"{transcript.name}-{i:02d}.png")
            if on_turn:
                on_turn(result)
    except Exception as e:  # reported as the transcript's failure, with what was reached
        out.error = f"{type(e).__name__}: {e}"
    finally:
        if session is not None:
            session.close()
    return out


def render(console, result: TranscriptResult, verbose: bool = True) -> None:
    from rich.markup import escape
    console.print(f"[bold]{escape(result.path)}[/bold]", soft_wrap=True)
    for t in result.turns:
        mark = "[green]pass[/green]" if t.ok else "[red]FAIL[/red]"
        console.print(f"  {mark} line {t.line}  [cyan]{escape(t.speaker)}:[/cyan] {escape(t.said)}", soft_wrap=True)
        console.print(f"         [magenta]robot:[/magenta] {escape(t.reply)}", soft_wrap=True)
        for c in t.checks:
            if verbose or not c.ok:
                sign = "[green]✓[/green]" if c.ok else "[red]✗[/red]"
                detail = f" — {escape(c.detail)}" if c.detail else ""
                console.print(f"         {sign} {escape(c.what)}{detail}", soft_wrap=True)
    if result.error:
        console.print(f"  [red]error:[/red] {escape(result.error)}", soft_wrap=True)
