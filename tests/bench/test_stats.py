"""The benchmark's statistics and figure arithmetic (not any speed)."""

import math

import pytest

from minidiarc.bench.figures import Measurement, Spec, at_least, at_most, figure, ratio_at_most
from minidiarc.bench.stats import Summary, median, p90, percentile, time_batches, time_calls


def test_median_of_odd_and_even_counts():
    assert median([3, 1, 2]) == 2
    assert median([4, 1, 3, 2]) == 2.5
    assert median([7]) == 7


def test_median_ignores_order_and_is_not_the_mean():
    assert median([100, 1, 2, 3, 1000]) == 3


def test_p90_interpolates_between_closest_ranks():
    xs = list(range(1, 11))                # 1..10: rank 0.9 * 9 = 8.1 -> 9 + 0.1
    assert p90(xs) == pytest.approx(9.1)
    assert p90(list(range(101))) == pytest.approx(90)


def test_percentile_ends_and_single_sample():
    xs = [5, 1, 9]
    assert percentile(xs, 0) == 1
    assert percentile(xs, 100) == 9
    assert p90([42]) == 42


@pytest.mark.parametrize("q", [-1, 101, math.nan])
def test_percentile_out_of_range(q):
    with pytest.raises(ValueError):
        percentile([1, 2], q)


def test_no_samples_is_an_error():
    with pytest.raises(ValueError):
        median([])
    with pytest.raises(ValueError):
        Summary.of([])


def test_summary_and_scaling():
    s = Summary.of([0.002, 0.001, 0.003, 0.004])
    assert (s.n, s.min, s.max) == (4, 0.001, 0.004)
    assert s.median == pytest.approx(0.0025)
    us = s.scaled(1e6)
    assert us.median == pytest.approx(2500) and us.p90 == pytest.approx(s.p90 * 1e6)


def test_timers_count_calls():
    calls = []
    assert len(time_calls(lambda: calls.append(1), 5, warmup=2)) == 5
    assert len(calls) == 7
    seen = []
    samples = time_batches(seen.append, batches=3, per_batch=4, warmup=1)
    assert len(samples) == 3 and seen == [0] + list(range(12))
    assert all(x >= 0 for x in samples)


def test_figure_ratio_and_targets():
    spec = Spec("x", "ms", "a thing", "the same on a small store", (at_most(3.0), ratio_at_most(1.5)))
    ok = figure(spec, Measurement(2.0, 2.5, 10, baseline=1.6), "fam")
    assert ok.ratio == pytest.approx(1.25) and ok.met is True
    too_slow = figure(spec, Measurement(4.0, 5.0, 10, baseline=3.5), "fam")
    assert too_slow.met is False                       # the value target fails, the ratio one holds
    grows = figure(spec, Measurement(2.0, 2.5, 10, baseline=1.0), "fam")
    assert grows.ratio == 2.0 and grows.met is False   # the ratio target fails


def test_figure_without_baseline_cannot_meet_a_ratio_target():
    spec = Spec("x", "ms", "a thing", None, (ratio_at_most(1.5),))
    f = figure(spec, Measurement(1.0), "fam")
    assert f.ratio is None and f.met is None


def test_higher_is_better_target():
    spec = Spec("rtf", "×", "real-time factor", None, (at_least(20),))
    assert figure(spec, Measurement(25.0), "sim").met is True
    assert figure(spec, Measurement(19.9), "sim").met is False


def test_not_available_figure_keeps_its_reason():
    spec = Spec("x", "s", "start-up", None, (at_most(1.5),))
    f = figure(spec, None, "startup", "not available yet: no REPL")
    assert not f.available and f.value is None and f.met is None
    j = f.to_json()
    assert j["available"] is False and j["note"] == "not available yet: no REPL" and j["target"] == "≤ 1.5"
