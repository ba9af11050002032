"""The paper's random evaluation: the project's operators against the independent reference.

For each generated case the driver keeps one catalog — the five initial actions and every earlier
generated script, as the paper's pool grows — applies the case's modifications cumulatively with
:func:`minidiarc.agent.operators.apply_modification`, and compares each result with the reference's
expectation recorded in the case (steps in order, condition sets as sets). Nothing is shared with the
reference but the plain-dict script format.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

from .. import codec
from ..modification import parse_modification
from ..operators import apply_modification
from ..script import CONDITION_KINDS
from ..store import MemoryCatalog
from ..types import TypeSystem
from . import generator


def paper_types() -> TypeSystem:
    """The evaluation's vocabulary (paper, Table 2 and the lists after it) as a type system."""
    constants = {c: t for t, cs in generator.CONSTANTS.items() for c in cs}
    return TypeSystem(
        parents={"thing": None, "agent": "thing", "object": "thing", "direction": None},
        constants=constants,
        predicates={p: tuple(ts) for p, ts in generator.CONDITIONS.items()},
    )


@dataclass
class Mismatch:
    script: str
    index: int
    modification: str
    expected: dict
    actual: dict | str


@dataclass
class Report:
    total: int = 0
    matched: int = 0
    mismatches: list[Mismatch] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return self.total > 0 and self.matched == self.total


def normalise(script: dict) -> dict:
    """Steps stay a list; condition sets become sets; params a tuple of pairs."""
    out = {"name": script["name"],
           "params": tuple(tuple(p.items())[0] for p in script.get("params") or ()),
           "steps": list(script.get("steps") or ())}
    for kind in CONDITION_KINDS:
        out[kind] = frozenset(script.get(kind) or ())
    return out


def evaluate(n_scripts: int, mods_per_script: int, seed: int,
             progress: Callable[[int], None] | None = None) -> Report:
    types = paper_types()
    catalog = MemoryCatalog(types, [codec.from_dict(d) for d in generator.initial_actions()])
    report = Report()
    for case in generator.iter_cases(n_scripts, mods_per_script, seed):
        base = codec.from_dict(case.script)
        catalog.put(base)
        for i, (text, expected) in enumerate(zip(case.modifications, case.expected)):
            report.total += 1
            try:
                result = apply_modification(parse_modification(text), catalog)
                actual = codec.to_dict(result.script)
                catalog.put(result.script)
            except Exception as e:  # a mismatch to report, whatever the operators raised
                report.mismatches.append(Mismatch(case.name, i, text, expected, f"{type(e).__name__}: {e}"))
                catalog.put(codec.from_dict(expected))
                continue
            if normalise(actual) == normalise(expected):
                report.matched += 1
            else:
                report.mismatches.append(Mismatch(case.name, i, text, expected, actual))
        catalog.put(base)  # later scripts draw on the pool of base versions, as the generator does
        if progress:
            progress(len(case.modifications))
    return report




