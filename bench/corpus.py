"""The language corpora scored: how often what people write is understood, asked about, refused or misread.

Each item of ``tests/nl/corpus/`` (the frozen test set) and ``tests/nl/corpus/dev/`` is read the way
``minidiarc parse`` reads a dialogue: its ``before`` lines first, then the utterance, on the item's robot.
The last line's output is one of: goal predicates done at once, ``confirm: ...`` (a reading the robot asks
about before acting), or ``error: ...`` (a refusal). Four outcomes are counted:

- **understood**: done at once, and right;
- **confirmed**: asked about, and what was asked is right (a "yes" does what was meant);
- **refused**: not understood (a question back, never a change);
- **wrong**: done at once and not what was meant, or asked about a reading that is not what was meant.

Modifications are right by their effect: the expected and the produced changes are each applied, in order,
to a fresh copy of the robot's scripts, and the resulting scripts compared, so any equivalent placement of a
step counts. Other goals are compared as predicates; a variable in the produced goal stands for whatever the
person left unsaid ("talk me through how you pass the knife" leaves the recipient open).

``python -m minidiarc.bench.corpus [DIR ...] [--show wrong,refused]`` prints the report.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable

from minidiarc.agent import yamlsafe
from minidiarc.agent.errors import MinidiarcError
from minidiarc.agent.modification import parse_modification
from minidiarc.agent.operators import apply_modification
from minidiarc.agent.store import MemoryCatalog, ScriptStore, copy_store, shipped_db_path
from minidiarc.agent.codec import to_dict
from minidiarc.agent.terms import Compound, Term, Var, parse_term

OUTCOMES = ("understood", "confirmed", "refused", "wrong")

Parse = Callable[[list[str], str, str], list[str]]
"""(lines, robot, speaker) -> one output line per input line, as ``minidiarc parse`` prints them."""


def corpus_root() -> Path | None:
    here = Path(__file__).resolve().parents[1] / "tests" / "nl" / "corpus"
    return here if here.is_dir() else None


@dataclass(frozen=True)
class Item:
    file: str
    id: str
    robot: str
    speaker: str
    before: tuple[str, ...]
    say: str
    expect: tuple[tuple[str, ...], ...] | None     # None: the right answer is a refusal
    tags: tuple[str, ...] = ()


def load_items(folder: Path) -> list[Item]:
    items: list[Item] = []
    for path in sorted(folder.glob("*.yaml")):
        doc = yamlsafe.load(path.read_text(encoding="utf-8"), str(path))
        for it in doc["items"]:
            exp = it["expect"]
            expect = None if exp == "refuse" else tuple(
                [tuple(exp)] + [tuple(alt) for alt in it.get("alternatives") or ()])
            items.append(Item(path.stem, it["id"], it.get("robot", doc.get("robot", "pr2")),
                              it.get("speaker", doc.get("speaker", "brad")),
                              tuple(it.get("before", doc.get("before") or ())), it["say"], expect,
                              tuple(it.get("tags") or ())))
    return items


# --- comparing goals ------------------------------------------------------------------------------

_CATALOGS: dict[str, MemoryCatalog] = {}


def _catalog(robot: str) -> MemoryCatalog:
    """A fresh in-memory copy of ``robot``'s shipped scripts (made once, copied per comparison)."""
    if robot not in _CATALOGS:
        with tempfile.TemporaryDirectory() as tmp:
            store = ScriptStore.open(copy_store(shipped_db_path(), Path(tmp) / "db", robot), writable=False)
            _CATALOGS[robot] = MemoryCatalog(store.types, [store.lookup(n) for n in store.names()])
    base = _CATALOGS[robot]
    return MemoryCatalog(base.types, [base.lookup(n) for n in base.names()])


def _effect(goals: Iterable[str], robot: str) -> dict | None:
    """The current scripts after applying the modifications ``goals`` in order; None if one fails."""
    cat = _catalog(robot)
    try:
        for g in goals:
            cat.put(apply_modification(parse_modification(g), cat).script)
    except (MinidiarcError, ValueError):
        return None
    return {n: _shape(to_dict(cat.lookup(n))) for n in cat.names()}


def _shape(d: dict) -> dict:
    d = dict(d)
    d.pop("description", None)
    d.pop("say", None)
    return d


def _matches(produced: Term, expected: Term) -> bool:
    """``produced`` equals ``expected``, a variable in ``produced`` standing for anything."""
    if type(produced) is Var:
        return True
    if type(produced) is Compound:
        return (type(expected) is Compound and produced.functor == expected.functor
                and len(produced.args) == len(expected.args)
                and all(_matches(a, b) for a, b in zip(produced.args, expected.args)))
    return produced == expected


def same(produced: list[str], expected: tuple[str, ...], robot: str) -> bool:
    if not produced:
        return False
    mods = [g.startswith("modifyAction(") for g in (*produced, *expected)]
    if all(mods):
        a, b = _effect(produced, robot), _effect(expected, robot)
        return a is not None and a == b
    if any(mods) or len(produced) != len(expected):
        return False
    try:
        return all(_matches(parse_term(p), parse_term(e)) for p, e in zip(produced, expected))
    except ValueError:
        return False


def split_goals(text: str) -> list[str]:
    return [g.strip() for g in text.split(";") if g.strip()]


# --- scoring --------------------------------------------------------------------------------------

@dataclass
class Scored:
    item: Item
    output: str
    outcome: str
    seconds: float


@dataclass
class Report:
    scored: list[Scored] = field(default_factory=list)

    def counts(self, items: Iterable[Scored] | None = None) -> Counter:
        return Counter(s.outcome for s in (self.scored if items is None else items))

    def line(self, title: str, items: list[Scored] | None = None) -> str:
        c = self.counts(items)
        n = sum(c.values()) or 1
        right = c["understood"] + c["confirmed"]
        return (f"{title:<14} {sum(c.values()):>4} items  right {100 * right / n:5.1f} %  (understood "
                f"{c['understood']}, confirmed {c['confirmed']})  refused {c['refused']}  wrong {c['wrong']} "
                f"({100 * c['wrong'] / n:.1f} %)")

    def text(self, show: set[str] = frozenset()) -> str:
        lines = []
        for file in sorted({s.item.file for s in self.scored}):
            lines.append(self.line(file, [s for s in self.scored if s.item.file == file]))
        lines.append(self.line("all"))
        times = sorted(s.seconds for s in self.scored)
        if times:
            lines.append(f"per utterance: median {1000 * times[len(times) // 2]:.2f} ms, "
                         f"max {1000 * times[-1]:.1f} ms")
        for s in self.scored:
            if s.outcome in show:
                exp = "refuse" if s.item.expect is None else " ; ".join(s.item.expect[0])
                lines.append(f"\n[{s.outcome}] {s.item.id}: {s.item.say}\n   got:  {s.output}\n   want: {exp}")
        return "\n".join(lines)


def outcome(item: Item, output: str) -> str:
    if output.startswith("error:"):
        return "refused"
    asked = output.startswith("confirm:")
    produced = split_goals(output.removeprefix("confirm:"))
    if item.expect is None:                       # nothing could be read: a question back is right
        return "refused" if asked else "wrong"
    right = any(same(produced, exp, item.robot) for exp in item.expect)
    if right:
        return "confirmed" if asked else "understood"
    return "wrong"


def default_parse() -> Parse:
    from minidiarc.components.nl import parse_dialogue
    return lambda lines, robot, speaker: parse_dialogue(lines, robot=robot, speaker=speaker)


def score(items: Iterable[Item], parse: Parse | None = None) -> Report:
    parse = parse or default_parse()
    report = Report()
    for item in items:
        t0 = time.perf_counter()
        out = parse([*item.before, item.say], item.robot, item.speaker)[-1]
        dt = time.perf_counter() - t0
        report.scored.append(Scored(item, out, outcome(item, out), dt))
    return report


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m minidiarc.bench.corpus", description=__doc__.split("\n")[0])
    p.add_argument("dirs", nargs="*", type=Path, help="corpus folders (default: the frozen test set)")
    p.add_argument("--show", default="", help="outcomes to list item by item, e.g. wrong,refused")
    p.add_argument("--file", default=None, help="only the items of this file (knife, squat, ...)")
    args = p.parse_args(argv)
    dirs = args.dirs or [corpus_root()]
    for d in dirs:
        items = load_items(d)
        if args.file:
            items = [i for i in items if i.file == args.file]
        print(f"== {d}")
        print(score(items).text(set(filter(None, args.show.split(",")))))
    return 0


if __name__ == "__main__":
    sys.exit(main())


# --- minidiarc bench -------------------------------------------------------------------------------

def _specs():
    from .figures import Spec, at_least, at_most
    return (
        Spec("nl.corpus.right", "%", "the frozen test corpus (tests/nl/corpus): understood at once, or asked "
             "about and what was asked is right", None, (at_least(90.0),), higher_is_better=True),
        Spec("nl.corpus.wrong", "%", "the frozen test corpus: done at once and not what was meant, or asked "
             "about a reading that is not what was meant", None, (at_most(2.0),)),
        Spec("nl.pipeline.ms", "ms", "one participant's sentence normalized through composed (the frozen "
             "corpus, in dialogue, after a warm-up)", "the grammar alone on the paper's exact sentences",
             (at_most(2.0),)),
    )


def _measure(ctx) -> dict:
    from minidiarc.components.nl.pipeline import default_pipeline, robot_scripts
    from minidiarc.components.nl.understanding import DialogueContext, default_understander
    from minidiarc.agent.errors import NotUnderstoodError
    from .figures import Measurement
    from .stats import Summary
    root = corpus_root()
    if root is None:
        return {s.name: "no tests/nl/corpus beside the package" for s in SPECS}
    items = load_items(root)
    if ctx.smoke:
        items = items[::10]
    report = score(items)
    c = report.counts()
    n = sum(c.values())
    p, u = default_pipeline(), default_understander()
    times, formal = [], []
    exact = ["When you pass me the knife replace move the knife forward with move the knife toward me.",
             "When you do a squat make sure you lower your arms after you stand up.",
             "When you set the table put the second fork left of the plate instead of on the fork."]
    for _ in range(ctx.reps(3, 1)):
        for item in items:
            dctx = DialogueContext(scripts=robot_scripts(item.robot))
            for line in item.before:
                try:
                    p.read(line, item.speaker, dctx)
                except NotUnderstoodError:
                    pass
            t0 = time.perf_counter()
            try:
                p.read(item.say, item.speaker, dctx)
            except NotUnderstoodError:
                pass
            times.append(time.perf_counter() - t0)
        for text in exact:
            t0 = time.perf_counter()
            u.understand(text, "brad", DialogueContext())
            formal.append(time.perf_counter() - t0)
    note = (f"{n} items: understood {c['understood']}, confirmed {c['confirmed']}, refused {c['refused']}, "
            f"wrong {c['wrong']}")
    return {"nl.corpus.right": Measurement(100 * (c["understood"] + c["confirmed"]) / n, n=n, note=note),
            "nl.corpus.wrong": Measurement(100 * c["wrong"] / n, n=n, note=note),
            "nl.pipeline.ms": Measurement.of(Summary.of(times), Summary.of(formal), scale=1e3,
                                             note=f"{len(items)} sentences")}


def _family():
    from .runner import Family
    return Family("corpus", "Corpora of what people write", SPECS, _measure)


SPECS = _specs()
FAMILY = _family()
