"""Order statistics of timing samples, and the timers that collect them.

Medians and 90th percentiles (linear interpolation between closest ranks, numpy's default), because
timing distributions are skewed: a mean is pulled by the one run the scheduler interrupted. Timers use
:func:`time.perf_counter`; a call too quick to time alone is timed in batches and divided.
"""

from __future__ import annotations

import gc
import math
import time
from dataclasses import dataclass
from typing import Callable, Iterable, Sequence


def percentile(samples: Iterable[float], q: float) -> float:
    """The q-th percentile (0 ≤ q ≤ 100) of ``samples``, linearly interpolated between closest ranks."""
    xs = sorted(samples)
    if not xs:
        raise ValueError("percentile of no samples")
    if not 0 <= q <= 100 or math.isnan(q):
        raise ValueError(f"percentile must be within 0..100, got {q!r}")
    pos = (len(xs) - 1) * q / 100
    lo = math.floor(pos)
    hi = min(lo + 1, len(xs) - 1)
    return xs[lo] + (xs[hi] - xs[lo]) * (pos - lo)


def median(samples: Iterable[float]) -> float:
    return percentile(samples, 50)


def p90(samples: Iterable[float]) -> float:
    return percentile(samples, 90)


@dataclass(frozen=True)
class Summary:
    """Median, p90 and extremes of n samples (in the samples' unit)."""
    n: int
    median: float
    p90: float
    min: float
    max: float

    @classmethod
    def of(cls, samples: Sequence[float]) -> "Summary":
        xs = list(samples)
        if not xs:
            raise ValueError("summary of no samples")
        return cls(len(xs), median(xs), p90(xs), min(xs), max(xs))

    def scaled(self, factor: float) -> "Summary":
        return Summary(self.n, self.median * factor, self.p90 * factor, self.min * factor, self.max * factor)


def time_calls(fn: Callable[[], object], repeat: int, *, warmup: int = 1) -> list[float]:
    """Seconds taken by each of ``repeat`` calls of ``fn`` (after ``warmup`` untimed calls)."""
    for _ in range(warmup):
        fn()
    out = []
    clock = time.perf_counter
    for _ in range(repeat):
        t0 = clock()
        fn()
        out.append(clock() - t0)
    return out


def time_batches(fn: Callable[[int], object], batches: int, per_batch: int, *, warmup: int = 1) -> list[float]:
    """Seconds per call, one sample per batch: ``fn(i)`` is called ``per_batch`` times per batch
    (``i`` counts calls from 0 across batches) and the batch time divided by ``per_batch``."""
    i = 0
    for _ in range(warmup):
        fn(i)
    out = []
    clock = time.perf_counter
    for _ in range(batches):
        t0 = clock()
        for _ in range(per_batch):
            fn(i)
            i += 1
        out.append((clock() - t0) / per_batch)
    return out


class frozen_heap:
    """``with frozen_heap():`` — what is alive now is moved out of the cyclic collector's reach
    (:func:`gc.freeze`) for the duration, so a timing does not pay for the collector re-scanning the
    harness's own data (45,000 generated cases make every full collection several times dearer)."""

    def __enter__(self):
        gc.collect()
        gc.freeze()
        return self

    def __exit__(self, *exc):
        gc.unfreeze()
