"""What a benchmark reports: figure specifications, measurements and the figures made of both.

A :class:`Spec` is declared by a benchmark family ahead of any measurement: the figure's name, unit,
what it measures, what its baseline is, and the issue's targets (on the value or on the ratio to the
baseline). A family's ``measure`` returns :class:`Measurement` values by name; :func:`figure` joins the
two, computes the ratio to the baseline and whether every target is met. A figure that could not be
measured is a :class:`Figure` with ``value=None`` and the reason in ``note`` — never a guess.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from .stats import Summary


@dataclass(frozen=True)
class Target:
    """``value <= 0.3`` (``on="value"``) or ``ratio <= 1.5`` (``on="ratio"``)."""
    op: Literal["<=", ">="]
    value: float
    on: Literal["value", "ratio"] = "value"

    def met_by(self, x: float) -> bool:
        return x <= self.value if self.op == "<=" else x >= self.value

    def __str__(self) -> str:
        sign = "≤" if self.op == "<=" else "≥"
        return f"{'ratio ' if self.on == 'ratio' else ''}{sign} {self.value:g}"


def at_most(value: float) -> Target:
    return Target("<=", value)


def at_least(value: float) -> Target:
    return Target(">=", value)


def ratio_at_most(value: float) -> Target:
    return Target("<=", value, "ratio")


@dataclass(frozen=True)
class Spec:
    name: str
    unit: str
    what: str
    baseline: str | None = None          # what the baseline is ("the same on a 100-script store")
    targets: tuple[Target, ...] = ()
    higher_is_better: bool = False


@dataclass(frozen=True)
class Measurement:
    """A median (``value``) with its p90 and sample count, and the baseline measured beside it."""
    value: float
    p90: float | None = None
    n: int = 1
    baseline: float | None = None
    note: str = ""

    @classmethod
    def of(cls, summary: Summary, baseline: Summary | float | None = None, note: str = "",
           scale: float = 1.0) -> "Measurement":
        """From a :class:`Summary` (and the baseline's summary or value), multiplied by ``scale``
        (e.g. 1e6 to report seconds as µs)."""
        base = baseline.median if isinstance(baseline, Summary) else baseline
        return cls(summary.median * scale, summary.p90 * scale, summary.n,
                   None if base is None else base * scale, note)


@dataclass(frozen=True)
class Figure:
    name: str
    unit: str
    what: str
    value: float | None
    p90: float | None = None
    n: int = 0
    baseline: float | None = None
    baseline_what: str | None = None
    ratio: float | None = None
    targets: tuple[Target, ...] = ()
    met: bool | None = None
    note: str = ""
    family: str = ""
    higher_is_better: bool = False

    @property
    def available(self) -> bool:
        return self.value is not None

    def to_json(self) -> dict:
        return {
            "name": self.name, "family": self.family, "what": self.what, "unit": self.unit,
            "value": self.value, "p90": self.p90, "n": self.n,
            "baseline": self.baseline, "baseline_what": self.baseline_what, "ratio": self.ratio,
            "target": " and ".join(str(t) for t in self.targets) or None,
            "targets": [{"on": t.on, "op": t.op, "value": t.value} for t in self.targets],
            "met": self.met, "available": self.available, "note": self.note,
        }


def figure(spec: Spec, m: Measurement | None, family: str, missing: str = "") -> Figure:
    """The figure of ``spec`` from ``m``; without ``m``, a not-available figure saying ``missing``."""
    common = dict(name=spec.name, unit=spec.unit, what=spec.what, baseline_what=spec.baseline,
                  targets=spec.targets, family=family, higher_is_better=spec.higher_is_better)
    if m is None:
        return Figure(value=None, note=missing or "not measured", **common)
    ratio = m.value / m.baseline if m.baseline not in (None, 0) else None
    met = None
    if spec.targets:
        checks = []
        for t in spec.targets:
            x = m.value if t.on == "value" else ratio
            checks.append(None if x is None else t.met_by(x))
        met = None if None in checks else all(checks)
    return Figure(value=m.value, p90=m.p90, n=m.n, baseline=m.baseline, ratio=ratio, met=met,
                  note=m.note, **common)
