"""Rendering a benchmark run: a rich table (by family) or one JSON object. Reads figures, never measures."""

from __future__ import annotations

import json

from rich.console import Console
from rich.table import Table

from .figures import Figure
from .runner import Run


def number(x: float | None) -> str:
    """A figure's number with three significant digits (thousands separated), or an em dash."""
    if x is None:
        return "—"
    a = abs(x)
    if a >= 1000:
        return f"{x:,.0f}"
    if a >= 100:
        return f"{x:.0f}"
    if a >= 10:
        return f"{x:.1f}"
    if a >= 1:
        return f"{x:.2f}"
    return f"{x:.3g}"


def _met(f: Figure) -> str:
    if f.met is None:
        return "" if f.available else "[dim]n/a[/]"
    return "[green]yes[/]" if f.met else "[bold red]no[/]"


def table(run: Run) -> Table:
    mode = "smoke" if run.smoke else "quick" if run.quick else "full"
    m = run.machine
    t = Table(title=f"minidiarc bench ({mode}, {run.seconds:.0f} s) — {m.get('cpu') or '?'}, "
                    f"{m.get('cpus')} CPUs, Python {m.get('python')}"
                    + (f", commit {m['commit']}" if m.get("commit") else ""),
              title_justify="left")
    t.add_column("figure", no_wrap=True)
    for col in ("median", "p90"):
        t.add_column(col, justify="right", no_wrap=True)
    t.add_column("unit", no_wrap=True)
    t.add_column("baseline", justify="right", no_wrap=True)
    t.add_column("ratio", justify="right", no_wrap=True)
    t.add_column("target", no_wrap=True)
    t.add_column("met", no_wrap=True)
    t.add_column("note", overflow="fold", min_width=20)
    family = None
    for f in run.figures:
        if f.family != family:
            if family is not None:
                t.add_section()
            family = f.family
        target = " and ".join(map(str, f.targets))
        if not f.available:
            t.add_row(f.name, "[dim]n/a[/]", "", f.unit, "", "", target, _met(f), f"[yellow]{f.note}[/]")
            continue
        t.add_row(f.name, number(f.value), number(f.p90), f.unit, number(f.baseline),
                  "" if f.ratio is None else f"{f.ratio:.2f}", target, _met(f), f"[dim]{f.note}[/]")
    return t


def legend(run: Run) -> list[str]:
    """One line per figure: what it measures and what its baseline is."""
    out = []
    for f in run.figures:
        line = f"[bold]{f.name}[/]: {f.what}"
        if f.baseline_what:
            line += f" [dim]— baseline: {f.baseline_what}[/]"
        out.append(line)
    return out


def print_table(run: Run, console: Console | None = None) -> None:
    console = console or Console(width=None if Console().is_terminal else 160)
    console.print(table(run))
    for line in legend(run):
        console.print(line, highlight=False, soft_wrap=False)
    if run.errors:
        for name, err in run.errors.items():
            console.print(f"[bold red]{name} failed:[/] {err}", highlight=False)


def dumps(run: Run) -> str:
    return json.dumps(run.to_json(), indent=2, ensure_ascii=False)
