"""The modification operators on the paper's random evaluation, at its size (450) and at 100× (45,000).

The generator runs the independent reference to record each case's expectation, so an end-to-end
``evaluate`` mixes the reference's time with the operators'. Here the cases are generated first
(timed on their own), then only the project's side is timed: ``parse_modification`` +
``apply_modification`` over every predicate, cumulatively, exactly as the evaluation driver applies
them (the catalog grows by one base script per case). The parser's cache is cleared before each timed
run (each predicate is new to it, as in the evaluation) and the harness's own data is frozen out of the
cyclic collector. The reference applying the same predicates is the baseline of the rate; the 450-case
cost per modification is the baseline of the 45,000-case one, so the ratio says whether a modification
gets dearer as the pool of scripts grows.
"""

from __future__ import annotations

import time

from minidiarc.agent import codec
from minidiarc.agent.evaluation import generator, reference
from minidiarc.agent.evaluation.run import evaluate, paper_types
from minidiarc.agent.modification import parse_modification
from minidiarc.agent.operators import apply_modification
from minidiarc.agent.store import MemoryCatalog
from minidiarc.agent.terms import parse_term

from .figures import Measurement, Spec, at_most, ratio_at_most
from .runner import Context, Family
from .stats import Summary, frozen_heap, time_calls

SPECS = (
    Spec("ops.eval450.wall", "s", "the paper's evaluation end to end: evaluate(50, 9) — generation with the "
         "reference, the operators, the comparison", "generating the 450 cases alone", (at_most(0.3),)),
    Spec("ops.rate450", "mods/s", "operators from predicate text to new script (parse + apply), the 450 "
         "modifications, cases generated beforehand", "the independent reference on the same 450",
         higher_is_better=True),
    Spec("ops.rate.large", "mods/s", "the same at 100×: the 45,000 modifications of evaluate(5000, 9) "
         "(--quick: 9,000 of evaluate(1000, 9))", "the independent reference on the same modifications",
         higher_is_better=True),
    Spec("ops.apply.us", "µs", "apply_modification alone, per modification, at 100× (a pool of 5,000 "
         "scripts; --quick: 1,000)", "the same at 450 (a pool of 50)", (ratio_at_most(1.5),)),
    Spec("ops.parse.us", "µs", "parse_modification of a predicate new to the parser (cache cleared)",
         "the same predicate again (parser cache hit)"),
    Spec("ops.generate.large", "s", "generating the 100× cases (random scripts + the reference's "
         "expectations; --quick: 20×)", "as many times generating the 450"),
)


def _cases(n_scripts: int, seed: int) -> list[tuple[dict, list[str]]]:
    """(base script dict, modification texts) per case; the expectations are not kept."""
    return [(c.script, c.modifications) for c in generator.iter_cases(n_scripts, 9, seed)]


def _initial() -> list:
    return [codec.from_dict(d) for d in generator.initial_actions()]


def _apply_text(prepared, types) -> None:
    parse_term.cache_clear()
    catalog = MemoryCatalog(types, _initial())
    for base, mods in prepared:
        catalog.put(base)
        for text in mods:
            catalog.put(apply_modification(parse_modification(text), catalog).script)
        catalog.put(base)


def _apply_parsed(prepared, types) -> None:
    catalog = MemoryCatalog(types, _initial())
    for base, mods in prepared:
        catalog.put(base)
        for mod in mods:
            catalog.put(apply_modification(mod, catalog).script)
        catalog.put(base)


def _reference(cases) -> None:
    for script, mods in cases:
        current = script
        for text in mods:
            current = reference.apply(current, text)


def _rate(n: int, ours: Summary, ref: Summary) -> Measurement:
    """Modifications per second from run times; the "p90" is the rate at the p90 (slow) run time."""
    return Measurement(n / ours.median, n / ours.p90, ours.n, n / ref.median,
                       f"{n:,} modifications; {1e6 * ours.median / n:.1f} µs each")


def _operators(cases, types, reps: int, warmup: int) -> tuple[int, Summary, Summary, Summary]:
    """(count, text-to-script run times, reference run times, µs per apply alone)."""
    n = sum(len(m) for _, m in cases)
    text = [(codec.from_dict(s), mods) for s, mods in cases]
    parsed = [(b, [parse_modification(t) for t in mods]) for b, mods in text]
    with frozen_heap():
        ours = Summary.of(time_calls(lambda: _apply_text(text, types), reps, warmup=warmup))
        ref = Summary.of(time_calls(lambda: _reference(cases), reps, warmup=warmup))
        alone = Summary.of(time_calls(lambda: _apply_parsed(parsed, types), reps, warmup=warmup))
    return n, ours, ref, alone.scaled(1e6 / n)


def measure(ctx: Context) -> dict:
    out: dict = {}
    types, seed = paper_types(), ctx.seed
    reps = ctx.reps(15, 5)

    report = evaluate(50, 9, seed)
    wall = Summary.of(time_calls(lambda: evaluate(50, 9, seed), reps))
    gen = Summary.of(time_calls(lambda: generator.generate(50, 9, seed), reps))
    out["ops.eval450.wall"] = Measurement.of(
        wall, gen, f"{report.matched}/{report.total} matched; {report.total / wall.median:,.0f} mods/s end to end")

    small = _cases(50, seed)
    n, ours, ref, apply450 = _operators(small, types, reps, warmup=1)
    out["ops.rate450"] = _rate(n, ours, ref)

    texts = [t for _, mods in small for t in mods]

    def cold():
        parse_term.cache_clear()
        for t in texts:
            parse_modification(t)

    with frozen_heap():
        cold_t = Summary.of(time_calls(cold, reps)).scaled(1e6 / len(texts))
        warm_t = Summary.of(time_calls(lambda: [parse_modification(t) for t in texts], reps)).scaled(1e6 / len(texts))
    out["ops.parse.us"] = Measurement.of(cold_t, warm_t, f"{sum(map(len, texts)) / len(texts):.0f} characters "
                                                          f"per predicate on average")

    scripts = ctx.reps(5000, 1000)
    ctx.progress(f"  generating the {9 * scripts:,}-modification evaluation ...")
    t0 = time.perf_counter()
    big = _cases(scripts, seed)
    out["ops.generate.large"] = Measurement(time.perf_counter() - t0, None, 1, scripts / 50 * gen.median,
                                            f"{9 * scripts:,} modifications")
    nbig, ours_big, ref_big, apply_big = _operators(big, types, ctx.reps(3, 1), warmup=0)
    out["ops.rate.large"] = _rate(nbig, ours_big, ref_big)
    out["ops.apply.us"] = Measurement.of(apply_big, apply450)
    return out


FAMILY = Family("ops", "Operators", SPECS, measure)
