"""Renderings of scripts and changes for people at a terminal (not English generation: that is ``nl``).

Only reads the model: a script as a table laid out like the paper's (Table 1), a one-line account of what
a modification did to the store, and a before/after diff of two versions.
"""

from __future__ import annotations

import difflib

from rich.table import Table

from minidiarc.agent import codec
from minidiarc.agent.script import ActionScript

_ROWS = (("Pre-Conditions", "pre"), ("Operating-Conditions", "operating"),
         ("Post-Conditions", "post"), ("Failure-Conditions", "failure"))


def script_rows(script: ActionScript) -> list[tuple[str, list[str]]]:
    """The rows of the paper's table (Table 1): a label and its lines, in the paper's order."""
    rows = [("Name", [script.name + ("  (primitive)" if script.primitive else "")]),
            ("Parameters", [f"{p.type.capitalize()}: {p.name}" for p in script.params]),
            (_ROWS[0][0], [str(c) for c in script.pre])]
    if not script.primitive:
        rows.append(("Steps", [str(s) for s in script.steps]))
    rows += [(label, [str(c) for c in script.conditions(kind)]) for label, kind in _ROWS[1:]]
    return rows


def script_table(script: ActionScript, title: str | None = None) -> Table:
    t = Table(title=title, show_header=False, box=None, padding=(0, 2))
    t.add_column(style="bold")
    t.add_column()
    for label, lines in script_rows(script):
        t.add_row(label, "\n".join(lines) or "-")
    return t


_PART = {"steps": "step", "pre": "pre-condition", "operating": "operating condition",
         "post": "success post-condition", "failure": "failure post-condition"}


def change_text(change) -> str:
    part = _PART[change.part]
    where = f" at {change.index + 1}" if change.index is not None and change.part == "steps" else ""
    if change.op == "insert":
        return f"inserted {part} {change.new}{where}"
    if change.op == "remove":
        return f"removed {part} {change.old}{where}"
    return f"replaced {part} {change.old} with {change.new}{where}"


def change_line(outcome) -> str:
    """``pass: replaced step moveObj(...) with moveObj(...) at 4 (overwrite, version 2)``."""
    r = outcome.result
    name = r.script.name
    if outcome.version is None:
        return f"{name}: unchanged (the modification changes nothing)"
    what = "; ".join(change_text(c) for c in r.changes)
    if r.based_on is not None:
        what = f"made like {r.based_on.name}" + (f", {what}" if what else "")
    via = f" (inside {' > '.join(r.path)})" if len(r.path) > 1 else ""
    return f"{name}: {what}{via} ({outcome.decision.value}, version {outcome.version.number})"


def diff(before: ActionScript | None, after: ActionScript) -> list[str]:
    """Unified-diff lines of two versions in the file format."""
    a = codec.dumps(before).splitlines() if before is not None else []
    b = codec.dumps(after).splitlines()
    return list(difflib.unified_diff(a, b, "before", "after", lineterm="", n=3))[2:]
