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
version) and warm; ``by_effect(goal, limit=1)``; and one modification, with its durable write (journal
fsync, atomic file write, directory fsync), interleaved on the large and the 100-script store so disk
noise falls on both alike. The 100-script store is every figure's baseline except open's and memory's.
"""

from __future__ import annotations

import argparse
import json
import random
import resource
import subprocess
import sys
import time
from pathlib import Path

from minidiarc.agent import codec
from minidiarc.agent.store import CLEAN
from minidiarc.agent.evaluation import generator

from .figures import Measurement, Spec, at_most, ratio_at_most
from .runner import PYTHON, Context, Family, child_env
from .stats import Summary

SPECS = (
    Spec("store.open.s", "s", "ScriptStore.open(dir, writable=False) of the large store (100,000 scripts; "
         "--quick: 20,000)", "json.loads of the same journal", (at_most(3.0),)),
    Spec("store.lookup.cold.us", "µs", "lookup(name), first time for that name (decodes the version)",
         "the same on a 100-script store", (at_most(20.0),)),
    Spec("store.lookup.warm.us", "µs", "lookup(name) again", "the same on a 100-script store", (at_most(20.0),)),
    Spec("store.by_effect.cold.us", "µs", "by_effect(goal, limit=1) right after open (random ground goals)",
         "the same on a 100-script store", (at_most(20.0),)),
    Spec("store.by_effect.us", "µs", "by_effect(goal, limit=1), warm", "the same on a 100-script store",
         (at_most(20.0),)),
    Spec("store.modify.ms", "ms", "one modification of a writable large store, durable (journal fsync, "
         "file write, directory fsync)", "the same modification on a 100-script store", (ratio_at_most(1.5),)),
    Spec("store.modify.memory.us", "µs", "the same modification not written (dry run: operators + "
         "retain-or-overwrite decision)", "the same on a 100-script store", (ratio_at_most(1.5),)),
    Spec("store.memory.MiB", "MiB", "peak memory (peak RSS, VmHWM) the loaded large store adds to its process",
         "the journal's size on disk"),
)

SMALL = 100
GOAL_TEXTS = [f"{p}({a},{b})" for p, a, b in (
    ("holding", "andy", "ball"), ("holding", "laura", "mug"), ("on", "mug", "table"), ("on", "ball", "cup"),
    ("touching", "andy", "cup"), ("touching", "tyler", "dempster"), ("see", "laura", "mug"),
    ("see", "dempster", "ball"), ("holding", "tyler", "cup"), ("on", "cup", "mug"))]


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


def _reads(store, rng: random.Random, k: int, batches: int) -> dict:
    from minidiarc.agent.terms import parse_formula
    names = _names(store, k, rng)
    goals = [parse_formula(t) for t in GOAL_TEXTS]
    effect = lambda g: store.by_effect(g, limit=1)
    return {"effect_cold": _per_call(effect, goals),
            "lookup_cold": _per_call(store.lookup, names),
            "lookup_warm": _batches(store.lookup, names, batches),
            "effect_warm": _batches(effect, goals * 10, batches)}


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
    out = {"big": [], "small": [], "big_dry": [], "small_dry": []}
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
            store.modify(insert)
            out[label].append(clock() - t0)
            store.modify(remove)          # back as it was (untimed)
    return out


def child(big_dir: str, small_dir: str, reps: int, open_reps: int, seed: int) -> dict:
    from minidiarc.agent.store import CLEAN, ScriptStore
    rng = random.Random(seed)
    journal = Path(big_dir) / ".minidiarc" / "journal.jsonl"
    journal.read_bytes()                     # the page cache holds it for every timing alike
    res: dict = {"rss_before": _peak_rss_bytes()}
    t0 = time.perf_counter()
    big = ScriptStore.open(big_dir, writable=False)
    res["open"] = [time.perf_counter() - t0]
    res["rss_after"] = _peak_rss_bytes()
    res["scripts"] = len(big)
    res["big"] = _reads(big, rng, 5000, 20)
    big.close()
    del big
    for _ in range(open_reps - 1):
        t0 = time.perf_counter()
        ScriptStore.open(big_dir, writable=False).close()
        res["open"].append(time.perf_counter() - t0)
    res["json"] = []
    for _ in range(open_reps):
        t0 = time.perf_counter()
        data = journal.read_bytes()
        json.loads(b"[" + b",".join(data.splitlines()) + b"]")
        res["json"].append(time.perf_counter() - t0)
    with ScriptStore.open(small_dir, writable=False) as small:
        res["small"] = _reads(small, rng, 5000, 20)
    with ScriptStore.open(big_dir) as big, ScriptStore.open(small_dir) as small:
        res["modify"] = _modifications(big, small, reps)
    return res


# --- the family -----------------------------------------------------------------------------------

def measure(ctx: Context) -> dict:
    n = ctx.reps(100_000, 20_000)
    ctx.progress(f"  building a store of {n:,} scripts (untimed) ...")
    t0 = time.perf_counter()
    big_dir, small_dir = ctx.workdir / "large", ctx.workdir / "small"
    sizes = build_store(big_dir, n, ctx.seed)
    build_store(small_dir, SMALL - len(generator.INITIAL_ACTIONS), ctx.seed)
    built = time.perf_counter() - t0
    ctx.progress(f"  built in {built:.1f} s; measuring in a child process ...")
    proc = subprocess.run([PYTHON, "-m", "minidiarc.bench.store_scale", str(big_dir), str(small_dir),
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
        "store.by_effect.cold.us": Measurement.of(S(big["effect_cold"]), S(small["effect_cold"]), scale=us,
                                                  note=f"{len(GOAL_TEXTS)} goals, each timed once"),
        "store.by_effect.us": Measurement.of(S(big["effect_warm"]), S(small["effect_warm"]), scale=us),
        "store.modify.ms": Measurement.of(S(r["modify"]["big"]), S(r["modify"]["small"]), scale=1e3),
        "store.modify.memory.us": Measurement.of(S(r["modify"]["big_dry"]), S(r["modify"]["small_dry"]), scale=us),
        "store.memory.MiB": Measurement((r["rss_after"] - r["rss_before"]) / 2**20, None, 1,
                                        sizes["journal_bytes"] / 2**20,
                                        f"peak RSS {r['rss_after'] / 2**20:.0f} MiB after open, "
                                        f"{r['rss_before'] / 2**20:.0f} MiB before"),
    }
    return out


FAMILY = Family("store", "Store at scale", SPECS, measure)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m minidiarc.bench.store_scale",
                                description="The store benchmark's measuring child: prints JSON samples.")
    p.add_argument("large")
    p.add_argument("small")
    p.add_argument("--reps", type=int, default=40)
    p.add_argument("--open-reps", type=int, default=5)
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args(argv)
    json.dump(child(a.large, a.small, a.reps, a.open_reps, a.seed), sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
