"""by_effect against a plain reference: parse every candidate's post-conditions, unify, newest change first.

The store decides most candidates on their texts without parsing them (a goal of constants against
flat canonical texts), sifts the rest on the texts, and unifies decoded versions in one pass over their
arguments; none of that may change an answer. The reference here knows nothing of those paths: it reads
the journal records through ``history()`` and parses. Stores are real directories with a journal
written the way the store writes one, holding odd but valid texts (nesting, spaces, ``not(?x)``,
repeated variables) and malformed ones; a malformed candidate must raise where the reference does.
"""

from __future__ import annotations

import json
import random
from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st

from minidiarc.agent import codec
from minidiarc.agent.errors import FormulaSyntaxError, MinidiarcError
from minidiarc.agent.store import CLEAN, ScriptStore
from minidiarc.agent.store.effects import formula_key as _effect_key, read_text
from minidiarc.agent.terms import Compound, Const, Var, parse_formula, parse_term, unify


def _text_effect_key(text: str):
    """The key the index files a text under, read off the text."""
    return read_text(text)[0]


CONSTS = ["a", "b", "self"]
VARS = ["?x", "?y", "?z"]
ODD = ["not(?x)", "not(a)", "not(a,b)", "not(p(a),b)", "not()", " p(a,b)", "p( a,?x )", "p(a,b) ",
       "not( p(a) )", "not(not(p(a)))", "p()", "q()", "not(p(?x,?x))", "p(?x,f(?x))", "p(f(a),?y)"]
MALFORMED = ["p(a,", "p(a b)", "p((a)", "", "?x", "p", "p(a,)", "not(", "p(?)", "not(p(a)", 5, None, ["p(a)"]]

def random_text(rng: random.Random, malformed: bool):
    """A post-condition text: mostly flat canonical (the store's own form), some negated, nested or
    written oddly but validly; with ``malformed``, now and then one that does not parse."""
    r = rng.random()
    if malformed and r < 0.04:
        return rng.choice(MALFORMED)
    if r < 0.12:
        return rng.choice(ODD)
    args = [rng.choice(CONSTS + VARS) if rng.random() > 0.08 else f"f({rng.choice(CONSTS + VARS)})"
            for _ in range(rng.choice((0, 1, 2, 2, 2, 3)))]
    text = f"{rng.choice(PREDICATES)}({','.join(args)})"
    return f"not({text})" if rng.random() < 0.15 else text


def random_ops(rng: random.Random, malformed: bool) -> list[tuple]:
    """What happened to a store: scripts put (imported, retained, overwritten) and restores."""
    names = NAMES[:rng.randint(3, len(NAMES))]
    ops = []
    for _ in range(rng.randint(4, 30)):
        name = rng.choice(names)
        if rng.random() < 0.15:
            ops.append(("restore", name, rng.sample(range(1, 5), rng.randint(0, 2))))
            continue
        if malformed and rng.random() < 0.03:
            posts = rng.choice(["p(a,b)", {"p": 1}, 7])
        else:
            posts = [random_text(rng, malformed) for _ in range(rng.choice((0, 1, 1, 2, 2, 3, 4)))]
        ops.append(("put", name, posts, rng.choice(["import", "retain", "overwrite"]),
                    malformed and rng.random() < 0.05))
    return ops


def random_goals(rng: random.Random, ops) -> list[Compound]:
    """Goals likely to find something: the store's own post-conditions with their variables (all, or
    some) replaced by constants, sometimes negated or stripped of their ``not``; and random ones."""
    seeds = []
    for op in ops:
        if op[0] == "put" and type(op[2]) is list:
            for t in op[2]:
                try:
                    seeds.append(parse_formula(t))
                except (FormulaSyntaxError, TypeError):
                    pass
    out = []
    for _ in range(20):
        if not seeds or rng.random() < 0.3:
            args = [rng.choice(CONSTS + CONSTS + VARS + ["f(a)", "f(?x)"]) for _ in range(rng.choice((0, 1, 2, 2, 3)))]
            f = parse_formula(f"{rng.choice(PREDICATES + ['not', 'f'])}({','.join(args)})")
        else:
            f = rng.choice(seeds)
            if rng.random() < 0.8:
                f = _ground_copy(f, rng, everywhere=rng.random() < 0.85)
        shape = rng.random()
        if shape < 0.1:
            f = Compound("not", (f,))
        elif shape < 0.2 and f.functor == "not" and len(f.args) == 1 and type(f.args[0]) is Compound:
            f = f.args[0]
        out.append(f)
    return out


def _ground_copy(t, rng, everywhere: bool):
    """``t`` with its variables replaced by constants (each occurrence drawn anew: a repeated variable
    may get two); not ``everywhere``: some variables are kept."""
    if type(t) is Var:
        return Const(rng.choice(CONSTS)) if everywhere or rng.random() < 0.6 else t
    if type(t) is Compound:
        return Compound(t.functor, tuple(_ground_copy(a, rng, everywhere) for a in t.args))
    return t


NAMES = [f"s{i}" for i in range(8)]
PREDICATES = ["p", "q"]


def write_journal(directory: Path, ops) -> None:
    """The journal a writer would have left (sorted-key JSON records, a clean marker last)."""
    meta = directory / ".minidiarc"
    meta.mkdir(parents=True)
    versions: dict[str, int] = {}
    lines, seq = [], 0
    for kind, name, payload, *rest in ops:
        if kind == "restore":
            if name not in versions:
                continue
            rec = {"event": "restore", "name": name, "live": [[n, 1] for n in payload if n <= versions[name]],
                   "meta": {}}
        else:
            event, bad_steps = rest
            versions[name] = versions.get(name, 0) + 1
            script = {"name": name, "params": [], "pre": [], "operating": [], "post": payload, "failure": [],
                      "steps": ["bad((step"] if bad_steps else []}
            rec = {"event": event, "name": name, "script": script, "meta": {}}
        seq += 1
        rec["seq"] = seq
        lines.append(json.dumps(rec, separators=(",", ":"), sort_keys=True))
    lines.append(json.dumps({"event": CLEAN}))
    (meta / "journal.jsonl").write_text("\n".join(lines) + "\n")


class Malformed(Exception):
    """The reference met a candidate whose post-conditions do not parse, or whose script does not decode."""


def reference(store: ScriptStore, goal: Compound, limit: int | None) -> list[tuple]:
    """(script, unifier items) of every current script with a post-condition of the goal's predicate
    and sign, newest change first, parsing every text; Malformed where decoding would fail."""
    last, made = {}, {}
    for r in store.history():
        last[r["name"]] = r["seq"]
        if r["event"] != "restore":
            made.setdefault(r["name"], []).append(r["script"])
    key = _effect_key(goal)
    out = []
    for name in sorted(store.names(), key=last.get, reverse=True):
        data = made[name][store.current(name).number - 1]
        texts = data.get("post")
        if type(texts) is not list or key not in {_text_effect_key(t) for t in texts if type(t) is str}:
            continue
        try:
            formulas = [parse_formula(t) for t in texts]
        except (FormulaSyntaxError, TypeError):
            raise Malformed(name) from None
        theta = next((th for f in formulas if (th := unify(f, goal)) is not None), None)
        if theta is None:
            continue
        try:
            script = codec.from_dict(data)
        except MinidiarcError:
            raise Malformed(name) from None
        out.append((script, list(theta.items())))
        if limit is not None and len(out) >= limit:
            break
    return out


def observed(store: ScriptStore, goal: Compound, limit: int | None):
    try:
        return [(s, list(theta.items())) for s, theta in store.by_effect(goal, limit)]
    except MinidiarcError:
        return Malformed


def expected(store: ScriptStore, goal: Compound, limit: int | None):
    try:
        return reference(store, goal, limit)
    except Malformed:
        return Malformed


def agree(store: ScriptStore, goal_list, limits=(None, 1, 2)) -> None:
    for goal in goal_list:
        for limit in limits:
            assert observed(store, goal, limit) == expected(store, goal, limit), (str(goal), limit)


SEEDS = range(120)


@pytest.mark.parametrize("seed", SEEDS)
def test_by_effect_is_the_reference_on_any_store_even_a_malformed_one(tmp_path, seed):
    rng = random.Random(seed)
    ops = random_ops(rng, malformed=seed % 2 == 1)
    write_journal(tmp_path, ops)
    goal_list = random_goals(rng, ops)
    with ScriptStore.open(tmp_path, writable=False) as store:
        agree(store, goal_list)                  # nothing decoded yet (but what the answers decode)
        for name in rng.sample(NAMES, 3):        # some decoded by lookups, as a serving store has them
            try:
                store.lookup(name)
            except MinidiarcError:
                pass
        agree(store, goal_list)


@pytest.mark.parametrize("seed", SEEDS)
def test_by_effect_stays_the_reference_when_decoded_versions_change(tmp_path, seed):
    """A decoded version is unindexed by its parsed post-conditions' keys, an undecoded one by its
    texts': the two must agree, or a later change leaves a stale candidate behind."""
    rng = random.Random(seed)
    ops = random_ops(rng, malformed=False)
    write_journal(tmp_path, ops)
    goal_list = random_goals(rng, ops)
    with ScriptStore.open(tmp_path) as store:
        for name in rng.sample(NAMES, 4):
            store.lookup(name)
        for name in rng.sample(NAMES, 3):
            if store.known(name):
                numbers = rng.sample(range(1, len(store.all_versions(name)) + 1), 1)
                store.restore(name, [(n, store.seq) for n in numbers] if rng.random() < 0.8 else [])
        agree(store, goal_list)
        for name in store.names():               # and once everything is decoded
            store.lookup(name)
        agree(store, goal_list)


names = st.from_regex(r"[A-Za-z0-9_]{1,4}(-[A-Za-z0-9_]{1,3})?", fullmatch=True)
terms = st.recursive(st.one_of(names.map(Const), names.map(Var)),
                     lambda inner: st.builds(Compound, names, st.lists(inner, max_size=3).map(tuple)), max_leaves=8)
formulas = st.one_of(st.builds(Compound, names, st.lists(terms, max_size=3).map(tuple)),
                     st.builds(lambda args: Compound("not", tuple(args)), st.lists(terms, max_size=2)))


@given(formulas, st.sampled_from(["", " "]))
@settings(max_examples=400)
def test_the_key_read_off_a_text_is_the_parsed_formulas(f, space):
    text = str(f) if not space else str(f).replace(",", " , ").replace("(", "( ", 1)
    assert parse_term(text) == f
    assert _text_effect_key(text) == _effect_key(f)


CASES = [   # (post texts of one script, goal): the corners the random stores reach only now and then
    (["p(?x,?x)"], "p(a,b)"), (["p(?x,?x)"], "p(a,a)"), (["p(?x,?y,?x)"], "p(a,b,a)"), (["p(?y,?x)"], "p(a,b)"),
    (["q(a)", "not(?x)", "not(p(a))"], "not(p(a))"), (["not(p(?x))", "not(?x)"], "not(p(a))"),
    (["not(a)", "not(p(?x))"], "not(a)"), (["not(?x)"], "not(a)"), (["p(a)", "not(p(a))"], "p(a)"),
    (["p(a)", "p(a b)"], "p(a)"), (["p(a)", "not(p(a)"], "p(a)"), (["not(p(a))", "p((a)"], "not(p(a))"),
    (["p(a)", 5], "p(a)"), (["p(f(a))", "p(?x)"], "p(a)"), (["p(?x)", "p(f(a))"], "p(a)"), (["p(a, b)"], "p(a,b)"),
    (["p()"], "p()"), (["p(?x)"], "p()"), (["p()"], "p(a)"), (["not(p())"], "not(p())"),
    (["p(?x,b)"], "p(?y,b)"), (["p(?x,?x)"], "p(?y,b)"), (["p(a,?x)"], "p(?y,?y)"), (["p(c,?x)"], "p(?y,b)"),
]


@pytest.mark.parametrize("texts, goal", CASES)
def test_corner_cases_are_the_reference(tmp_path, texts, goal):
    write_journal(tmp_path, [("put", "s0", ["q(b)"], "import", False), ("put", "s1", texts, "import", False),
                             ("put", "s2", ["p(?z,?z,?z)", "q(?z)"], "import", False)])
    with ScriptStore.open(tmp_path, writable=False) as store:
        agree(store, [parse_formula(goal)])
        for name in store.names():
            try:
                store.lookup(name)
            except MinidiarcError:
                pass
        agree(store, [parse_formula(goal)])


def test_ground_goals_on_a_shipped_store_find_what_the_reference_finds(db_dir):
    with ScriptStore.open(db_dir, writable=False) as store:
        goal_list = [parse_formula(t) for t in ("holding(self,knife)", "holding(brad,knife)", "not(holding(self,knife))",
                                                "holding(?a,knife)", "holding(self,?o)", "on(knife,table)")]
        agree(store, goal_list)
        assert [s.name for s, _ in store.by_effect(parse_formula("holding(self,knife)"))] == ["handOver"]


def test_a_limit_of_zero_finds_nothing(db_dir):
    with ScriptStore.open(db_dir, writable=False) as store:
        assert store.by_effect(parse_formula("holding(self,knife)")) != []
        assert store.by_effect(parse_formula("holding(self,knife)"), limit=0) == []
