"""The script store at scale: 100,000 generated scripts on disk (--quick: 20,000) against 100.

The store directories are built untimed, the way a store that has lived long looks: one YAML file per
script and the journal (``.minidiarc/journal.jsonl``, one sorted-key JSON record per line, the
format :mod:`minidiarc.agent.store` writes), written directly rather than through 100,000 fsynced
commits. The scripts are the evaluation generator's (random typed parameters, conditions drawn from
the paper's vocabulary, steps calling the initial actions and earlier scripts) plus the five initial
actions as primitives.

Everything is measured in a child process (``python -m minidiarc.bench.store_scale``), so its peak
memory is the store's and nothing else's: ``ScriptStore.open(dir, writable=False)`` against the plain
``json.loads`` of the same journal; lookup by name cold (the first lookup of a name decodes its
version) and warm; ``by_effect(goal, limit=1)``; and one modification until it is durable (the journal
fsync; the script file is written behind it by the store's thread, and flushed untimed between
samples), interleaved on the large and the 100-script store so disk noise falls on both alike. The 100-script store is every figure's baseline except open's and memory's.

"Cold" is the store's state, not the interpreter's: the child first runs every timed path on a
throwaway store of its own, so no first-call cost of a fresh Python (imports, empty interning
tables, code never run) is timed; then each cold round opens the store anew and empties the formula
parse cache (``parse_term``), which a process that has not read this store would not have filled.
The interning tables of names and typed parameters stay as the warm-up left them: they hold the
vocabulary, which any process that has done anything knows. A cold ``by_effect`` sample is a goal
whose returned script no earlier call of that round decoded (a goal whose script was decoded already
is counted and left out); a cold ``lookup`` is the first of that name.
"""

from __future__ import annotations

import argparse
import json
import random
import resource
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

from minidiarc.agent import codec
from minidiarc.agent.store import CLEAN
from minidiarc.agent.evaluation import generator

from .figures import Measurement, Spec, at_most, ratio_at_most
from .runner import PYTHON, Context, Family, child_env
from .stats import Summary

SPECS = (
    Spec("store.open.s", "s", "ScriptStore.open(dir, writable=False) of the large store (100,000 scripts; "
         "--quick: 20,000)", "json.loads of the same journal", (at_most(2.0),)),
    Spec("store.lookup.cold.us", "µs", "lookup(name), first time for that name (decodes the version)",
         "the same on a 100-script store", (at_most(20.0),)),
    Spec("store.lookup.warm.us", "µs", "lookup(name) again", "the same on a 100-script store", (at_most(20.0),)),
    Spec("store.by_effect.cold.us", "µs", "by_effect(goal, limit=1) on a store just opened, returning a script "
         "not decoded before (every ground goal of the generator's vocabulary, shuffled; a warm process, "
         "its formula cache emptied)", "the same on a 100-script store", (at_most(20.0),)),
    Spec("store.by_effect.us", "µs", "by_effect(goal, limit=1), warm", "the same on a 100-script store",
         (at_most(20.0),)),
    Spec("store.modify.ms", "ms", "one modification of a writable large store, until it is durable and "
         "acknowledged (journal fsync; the store's thread writes the script file behind it, flushed "
         "untimed between samples)", "the same modification on a 100-script store", (ratio_at_most(1.5),)),
    Spec("store.modify.memory.us", "µs", "the same modification not written (dry run: operators + "
         "retain-or-overwrite decision)", "the same on a 100-script store", (ratio_at_most(1.5),)),
    Spec("store.memory.MiB", "MiB", "peak memory (peak RSS, VmHWM) the loaded large store adds to its process",
         "the journal's size on disk", (ratio_at_most(3.0),)),
)

SMALL = 100
WARM_UP = 40          # scripts in the throwaway store the child warms up on
SMALL_ROUNDS = 10     # cold rounds on the 100-script store (opening it is cheap; the large one is
                      # opened --open-reps times anyway, and each of those opens is a cold round)


def ground_goals() -> list[str]:
    """Every well-typed ground goal of the generator's vocabulary (112: its four predicates over its
    constants), the goals a state goal of the evaluation's world can be."""
    out = []
    for pred, slots in generator.CONDITIONS.items():
        values = [[c for kind, consts in generator.CONSTANTS.items() if generator.fits(slot, kind) for c in consts]
                  for slot in slots]
        out += [f"{pred}({a},{b})" for a in values[0] for b in values[1]]
    return out


# --- building (untimed) ---------------------------------------------------------------------------

def build_store(directory: Path, n_scripts: int, seed: int) -> dict:
    """A store of the five initial actions and ``n_scripts`` generated scripts; returns sizes."""
    directory.mkdir(parents=True)
    meta = directory / ".minidiarc"
    meta.mkdir()
    dicts = generator.initial_actions() + [c.script for c in generator.iter_cases(n_scripts, 0, seed)]
    seq = 0
    with open(meta / "journal.jsonl", "wb") as journal:
        for d in dicts:
            script = codec.from_dict(d)
            seq += 1
            rec = {"event": "import", "name": script.name, "script": codec.to_dict(script),
                   "meta": {"file": f"{script.name}.yaml"}, "seq": seq}
            journal.write(json.dumps(rec, separators=(",", ":"), sort_keys=True).encode() + b"\n")
            (directory / f"{script.name}.yaml").write_text(codec.dumps(script), encoding="utf-8")
        # as a writer that closed cleanly leaves it: the files agree with the journal
        journal.write(json.dumps({"event": CLEAN}).encode() + b"\n")
    return {"scripts": len(dicts), "journal_bytes": (meta / "journal.jsonl").stat().st_size}


# --- the child process: every timing --------------------------------------------------------------

def _peak_rss_bytes() -> int:
    """This process's peak resident set (VmHWM). ``getrusage``'s maxrss is no use here: a child made
    by fork + exec can report its parent's peak."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) * 1024
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024   # KiB on Linux


def _names(store, k: int, rng: random.Random) -> list[str]:
    names = [n for n in store.names() if n.startswith("action_")]
    return rng.sample(names, min(k, len(names)))


def _per_call(fn, items) -> list[float]:
    clock = time.perf_counter
    out = []
    for x in items:
        t0 = clock()
        fn(x)
        out.append(clock() - t0)
    return out


def _batches(fn, items, batches: int) -> list[float]:
    clock = time.perf_counter
    out = []
    for _ in range(batches):
        t0 = clock()
        for x in items:
            fn(x)
        out.append((clock() - t0) / len(items))
    return out


def _forget_formulas() -> None:
    """Empty the formula parse cache: the state of a process that has not read this store."""
    from minidiarc.agent.terms import parse_term
    parse_term.cache_clear()


def _warm_up(directory: str, goals) -> None:
    """Run every timed path on a throwaway store first, so a fresh interpreter's first calls are not
    what "cold" measures."""
    from minidiarc.agent.store import ScriptStore
    with ScriptStore.open(directory, writable=False) as store:
        for _ in range(2):
            for g in goals:
                store.by_effect(g, limit=1)
            for n in store.names():
                store.lookup(n)


def _cold_effects(store, goals, rng: random.Random) -> tuple[list[float], dict, set[str]]:
    """One cold round on a store just opened: each goal (shuffled) timed once. A sample is a goal that
    returned a script no earlier goal of the round returned (and so decoded); the others are only
    counted (``decoded``: its script was; ``none``: nothing found, no decode to time). Returns the
    samples, those counts, and the names decoded."""
    _forget_formulas()
    order = list(goals)
    rng.shuffle(order)
    clock = time.perf_counter
    decoded: set[str] = set()
    out, left_out = [], {"decoded": 0, "none": 0}
    for g in order:
        t0 = clock()
        found = store.by_effect(g, limit=1)
        dt = clock() - t0
        if not found:
            left_out["none"] += 1
        elif found[0][0].name in decoded:
            left_out["decoded"] += 1
        else:
            out.append(dt)
            decoded.add(found[0][0].name)
    return out, left_out, decoded


def _reads(store, rng: random.Random, k: int, batches: int, goals, decoded: set[str]) -> dict:
    """The reads after a store's first cold round: lookups cold (of names that round did not decode)
    and warm, by_effect warm."""
    _forget_formulas()
    names = [n for n in _names(store, k, rng) if n not in decoded]
    effect = lambda g: store.by_effect(g, limit=1)
    return {"lookup_cold": _per_call(store.lookup, names),
            "lookup_warm": _batches(store.lookup, names, batches),
            "effect_warm": _batches(effect, goals, batches)}


def _modifications(big, small, reps: int) -> dict:
    from minidiarc.agent.modification import parse_modification
    target = "action_50"
    mods = {}
    for label, store in (("big", big), ("small", small)):
        s = store.lookup(target)
        head = f"{target}({','.join('?' + p.name for p in s.params)})"
        actor = next((p.name for p in s.params if p.type == "agent"), None)
        who = f"?{actor}" if actor else "andy"
        step = f"graspObj({who},ball)"
        mods[label] = (parse_modification(f"modifyAction({head},insert({step}),step())"),
                       parse_modification(f"modifyAction({head},remove({step}),step(after({s.steps[-1]})))"))
    out = {"big": [], "small": [], "big_dry": [], "small_dry": [], "big_file": [], "small_file": []}
    clock = time.perf_counter
    for label, store in (("big", big), ("small", small)):   # untimed warm-up of both
        store.modify(mods[label][0], dry_run=True)
    for i in range(reps):
        for label, store in (("big", big), ("small", small)):
            insert, remove = mods[label]
            t0 = clock()
            store.modify(insert, dry_run=True)
            out[label + "_dry"].append(clock() - t0)
            t0 = clock()
            store.modify(insert)          # returns once the journal record is fsynced
            t1 = clock()
            store.flush()                 # its file, written behind (not part of the figure)
            out[label].append(t1 - t0)
            out[label + "_file"].append(clock() - t1)
            store.modify(remove)          # back as it was (untimed)
            store.flush()                 # no file write left to overlap the next sample
    return out


def child(big_dir: str, small_dir: str, warm_dir: str, reps: int, open_reps: int, seed: int) -> dict:
    from minidiarc.agent.store import ScriptStore
    from minidiarc.agent.terms import parse_formula
    rng = random.Random(seed)
    goals = [parse_formula(t) for t in ground_goals()]
    _warm_up(warm_dir, goals)
    journal = Path(big_dir) / ".minidiarc" / "journal.jsonl"
    journal.read_bytes()                     # the page cache holds it for every timing alike
    res: dict = {"rss_before": _peak_rss_bytes(), "open": [], "goals": len(goals)}
    cold, left_out = [], Counter()
    for i in range(open_reps):               # every open of the large store is a cold round too
        t0 = time.perf_counter()
        big = ScriptStore.open(big_dir, writable=False)
        res["open"].append(time.perf_counter() - t0)
        if i == 0:
            res["rss_after"] = _peak_rss_bytes()
            res["scripts"] = len(big)
        samples, n, decoded = _cold_effects(big, goals, rng)
        cold += samples
        left_out.update(n)
        if i == 0:
            res["big"] = _reads(big, rng, 5000, 20, goals, decoded)
        big.close()
        del big
    res["big"].update(effect_cold=cold, effect_left_out=left_out, rounds=open_reps)
    res["json"] = []
    for _ in range(open_reps):
        t0 = time.perf_counter()
        data = journal.read_bytes()
        json.loads(b"[" + b",".join(data.splitlines()) + b"]")
        res["json"].append(time.perf_counter() - t0)
    cold, left_out = [], Counter()
    for i in range(SMALL_ROUNDS):
        with ScriptStore.open(small_dir, writable=False) as small:
            samples, n, decoded = _cold_effects(small, goals, rng)
            cold += samples
            left_out.update(n)
            if i == 0:
                res["small"] = _reads(small, rng, 5000, 20, goals, decoded)
    res["small"].update(effect_cold=cold, effect_left_out=left_out, rounds=SMALL_ROUNDS)
    with ScriptStore.open(big_dir) as big, ScriptStore.open(small_dir) as small:
        res["modify"] = _modifications(big, small, reps)
    return res


# --- the family -----------------------------------------------------------------------------------

def measure(ctx: Context) -> dict:
    n = ctx.reps(100_000, 20_000)
    ctx.progress(f"  building a store of {n:,} scripts (untimed) ...")
    t0 = time.perf_counter()
    big_dir, small_dir, warm_dir = ctx.workdir / "large", ctx.workdir / "small", ctx.workdir / "warm-up"
    sizes = build_store(big_dir, n, ctx.seed)
    build_store(small_dir, SMALL - len(generator.INITIAL_ACTIONS), ctx.seed)
    build_store(warm_dir, WARM_UP, ctx.seed + 1)
    built = time.perf_counter() - t0
    ctx.progress(f"  built in {built:.1f} s; measuring in a child process ...")
    proc = subprocess.run([PYTHON, "-m", "minidiarc.bench.store_scale", str(big_dir), str(small_dir), str(warm_dir),
                           "--reps", str(ctx.reps(40, 12)), "--open-reps", str(ctx.reps(5, 2)),
                           "--seed", str(ctx.seed)],
                          capture_output=True, text=True, env=child_env(), timeout=600)
    if proc.returncode != 0:
        raise RuntimeError(f"store benchmark child failed ({proc.returncode}): {proc.stderr.strip()[-2000:]}")
    r = json.loads(proc.stdout)
    us = 1e6
    big, small = r["big"], r["small"]
    S = Summary.of
    out = {
        "store.open.s": Measurement.of(S(r["open"]), S(r["json"]),
                                       f"{r['scripts']:,} scripts, journal {sizes['journal_bytes'] / 2**20:.1f} MiB; "
                                       f"building them took {built:.1f} s (untimed)"),
        "store.lookup.cold.us": Measurement.of(S(big["lookup_cold"]), S(small["lookup_cold"]), scale=us,
                                               note=f"{len(big['lookup_cold'])} names, each timed once"),
        "store.lookup.warm.us": Measurement.of(S(big["lookup_warm"]), S(small["lookup_warm"]), scale=us),
        "store.by_effect.cold.us": Measurement.of(
            S(big["effect_cold"]), S(small["effect_cold"]), scale=us,
            note=_cold_note(big, r["goals"]) + "; baseline: " + _cold_note(small, r["goals"])),
        "store.by_effect.us": Measurement.of(S(big["effect_warm"]), S(small["effect_warm"]), scale=us),
        "store.modify.ms": Measurement.of(S(r["modify"]["big"]), S(r["modify"]["small"]), scale=1e3,
                                          note=f"its file written behind in {S(r['modify']['big_file']).median * 1e3:.3f} ms "
                                               f"more (median flush right after)"),
        "store.modify.memory.us": Measurement.of(S(r["modify"]["big_dry"]), S(r["modify"]["small_dry"]), scale=us),
        "store.memory.MiB": Measurement((r["rss_after"] - r["rss_before"]) / 2**20, None, 1,
                                        sizes["journal_bytes"] / 2**20,
                                        f"peak RSS {r['rss_after'] / 2**20:.0f} MiB after open, "
                                        f"{r['rss_before'] / 2**20:.0f} MiB before"),
    }
    return out


def _cold_note(reads: dict, goals: int) -> str:
    left = reads["effect_left_out"]
    return (f"{len(reads['effect_cold'])} samples of {reads['rounds']} × {goals} goals, left out "
            f"{left.get('decoded', 0)} whose script was decoded, {left.get('none', 0)} finding nothing")


FAMILY = Family("store", "Store at scale", SPECS, measure)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m minidiarc.bench.store_scale",
                                description="The store benchmark's measuring child: prints JSON samples.")
    p.add_argument("large")
    p.add_argument("small")
    p.add_argument("warm", help="a throwaway store to warm the interpreter up on")
    p.add_argument("--reps", type=int, default=40)
    p.add_argument("--open-reps", type=int, default=5)
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args(argv)
    json.dump(child(a.large, a.small, a.warm, a.reps, a.open_reps, a.seed), sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
