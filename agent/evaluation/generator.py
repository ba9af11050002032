"""The paper's random evaluation, seeded and deterministic.

Paper, "Evaluation of the Framework...": 50 randomly generated action scripts, each with
1 to 4 typed parameters, 1 to 4 conditions put into randomly selected sets of {Π,Ω,Σ,Φ} and
steps drawn from the initial actions and the previously generated scripts; then nine random
modifications per script -- on a step or on one of the four condition sets; inserted and
replacing steps are random actions, inserted and replacing conditions random conditions,
removals take what the script has -- 450 modified scripts compared.

Each :class:`Case` carries the base script, the pool of scripts known at that point and the
modification predicates, applied cumulatively (modification i applies to the result of
i-1); the expected result after each one is computed with the independent
:mod:`reference` and recorded in the case, so a driver only has to compare.

Everything is plain dicts and canonical strings (docs/scripts.md "The script file").
"""

from __future__ import annotations

import copy
import random
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

from minidiarc.agent.evaluation import reference

__all__ = [
    "AGENTS",
    "OBJECTS",
    "DIRECTIONS",
    "CONSTANTS",
    "CONDITIONS",
    "INITIAL_ACTIONS",
    "Case",
    "initial_actions",
    "pool_signatures",
    "fits",
    "iter_cases",
    "generate",
]

# --- the paper's vocabulary -------------------------------------------------------------------

AGENTS = ("andy", "tyler", "dempster", "laura")
OBJECTS = ("ball", "mug", "table", "cup")
DIRECTIONS = ("right", "left", "up", "down")
CONSTANTS = {"agent": AGENTS, "object": OBJECTS, "direction": DIRECTIONS}

# Thing = {Agent, Object}: a slot of type thing accepts agents and objects
_ACCEPTS = {
    "thing": ("agent", "object"),
    "agent": ("agent",),
    "object": ("object",),
    "direction": ("direction",),
}

CONDITIONS = {
    "touching": ("thing", "thing"),
    "on": ("object", "object"),
    "holding": ("agent", "object"),
    "see": ("agent", "object"),
}

INITIAL_ACTIONS = {
    "graspObj": ("agent", "object"),
    "moveObj": ("agent", "object", "direction"),
    "pickUp": ("agent", "object"),
    "placeOn": ("agent", "object", "object"),
    "releaseObj": ("agent", "object"),
}

PARAM_TYPES = ("agent", "object", "direction")
CONDITION_KEYS = ("pre", "operating", "post", "failure")
_LOCATION_OF = {key: loc for loc, key in reference.CONDITION_SETS.items()}

CONSTANT_TARGET_RATE = 0.25  # "sometimes (say 1 in 4)" the target names constants
PARAM_ARG_RATE = 0.6  # a slot takes a fitting parameter (when there is one) this often


def fits(slot_type: str, value_type: str) -> bool:
    """May a value of value_type fill a slot of slot_type?"""
    return value_type in _ACCEPTS[slot_type]


def constant_type(constant: str) -> str | None:
    for t, values in CONSTANTS.items():
        if constant in values:
            return t
    return None


# --- cases ------------------------------------------------------------------------------------


class _PoolView(Sequence):
    """The first n scripts of a shared, growing pool (so 5000 cases do not hold 5000 copies).

    Read-only by convention: do not mutate the dicts."""

    def __init__(self, pool: list[dict], n: int):
        self._pool, self._n = pool, n

    def __len__(self) -> int:
        return self._n

    def __getitem__(self, i):
        if isinstance(i, slice):
            return [self._pool[j] for j in range(*i.indices(self._n))]
        if i < 0:
            i += self._n
        if not 0 <= i < self._n:
            raise IndexError(i)
        return self._pool[i]

    def __repr__(self) -> str:
        return f"<pool of {self._n} scripts>"


@dataclass(frozen=True)
class Case:
    """One generated script and its modifications.

    index          -- 0-based number of the script (its name is ``action_<index>``)
    script         -- the base script dict, as generated
    pool           -- the scripts known at that point: the five initial actions (primitive)
                      then the previously generated scripts (base versions); not this one
    modifications  -- the modification predicates, to be applied cumulatively
    expected       -- expected[i] is the script after modifications[0..i] (by the reference)
    """

    index: int
    script: dict
    pool: Sequence[dict]
    modifications: list[str]
    expected: list[dict]

    @property
    def name(self) -> str:
        return self.script["name"]

    @property
    def final(self) -> dict:
        """The script after all its modifications."""
        return self.expected[-1] if self.expected else self.script


def initial_actions() -> list[dict]:
    """The paper's five initial actions, as primitive script dicts."""
    out = []
    for name, types in INITIAL_ACTIONS.items():
        out.append(
            {
                "name": name,
                "params": _param_entries(types),
                "primitive": True,
                "pre": [],
                "operating": [],
                "post": [],
                "failure": [],
            }
        )
    return out


def pool_signatures(pool) -> dict[str, list[str]]:
    """{script name: [parameter types, in order]} of a pool of script dicts."""
    return {s["name"]: [t for entry in s["params"] for t in entry.values()] for s in pool}


def _param_entries(types) -> list[dict]:
    """Name parameters by type: actor, actor_1, ...; obj_0, obj_1, ...; dir_0, ..."""
    counts = {"agent": 0, "object": 0, "direction": 0}
    entries = []
    for t in types:
        n = counts[t]
        counts[t] += 1
        if t == "agent":
            name = "actor" if n == 0 else f"actor_{n}"
        elif t == "object":
            name = f"obj_{n}"
        else:
            name = f"dir_{n}"
        entries.append({name: t})
    return entries


# --- random formulas --------------------------------------------------------------------------


def _param_list(script: dict) -> list[tuple[str, str]]:
    return [(name, t) for entry in script["params"] for name, t in entry.items()]


def _pick_arg(rng: random.Random, slot_type: str, scope: list[tuple[str, str]]) -> str:
    """A parameter-like value of fitting type from scope (pairs of value and its type), or a
    random constant of fitting type."""
    fitting = [value for value, t in scope if fits(slot_type, t)]
    if fitting and rng.random() < PARAM_ARG_RATE:
        return rng.choice(fitting)
    value_type = rng.choice(_ACCEPTS[slot_type])
    return rng.choice(CONSTANTS[value_type])


def _formula(rng, name: str, types, scope) -> str:
    return name + "(" + ",".join(_pick_arg(rng, t, scope) for t in types) + ")"


def _random_condition(rng, scope) -> str:
    name = rng.choice(list(CONDITIONS))
    return _formula(rng, name, CONDITIONS[name], scope)


def _random_step(rng, signatures: list[tuple[str, list[str]]], scope) -> str:
    name, types = rng.choice(signatures)
    return _formula(rng, name, types, scope)


def _new_script(rng, index: int, signatures) -> dict:
    types = [rng.choice(PARAM_TYPES) for _ in range(rng.randint(1, 4))]
    script = {
        "name": f"action_{index}",
        "params": _param_entries(types),
        "pre": [],
        "operating": [],
        "post": [],
        "failure": [],
        "steps": [],
    }
    scope = [("?" + p, t) for p, t in _param_list(script)]
    n_conditions = rng.randint(1, 4)
    placed = 0
    while placed < n_conditions:
        key = rng.choice(CONDITION_KEYS)
        condition = _random_condition(rng, scope)
        if condition not in script[key]:
            script[key].append(condition)
            placed += 1
    script["steps"] = [_random_step(rng, signatures, scope) for _ in range(rng.randint(1, 4))]
    return script


# --- random modifications ---------------------------------------------------------------------


def _random_target(rng, script: dict):
    """The target predicate and its binding: mostly the script's own variables, sometimes
    constants of fitting types; plus the scope inserted formulas draw arguments from."""
    params = _param_list(script)
    if rng.random() < CONSTANT_TARGET_RATE:
        args = [rng.choice(CONSTANTS[t]) for _, t in params]
    else:
        args = ["?" + p for p, _ in params]
    target = script["name"] + "(" + ",".join(args) + ")"
    scope = [(a, t) for a, (_, t) in zip(args, params)]
    return target, reference.binding_of(script, target), scope


def _same_grounded(a: str, b: str, binding) -> bool:
    return reference.ground(a, binding) == reference.ground(b, binding)


def _condition_clash(conditions: list[str], formula: str, binding) -> bool:
    """Would adding formula meet an element equal to it only once grounded?  (Set membership
    and matching-by-grounding would then disagree; the generator stays clear of that.)"""
    stored = reference.lift(formula, binding)
    return any(_same_grounded(c, formula, binding) and c != stored for c in conditions)


def _single_match(conditions: list[str], formula: str, binding) -> bool:
    return sum(_same_grounded(c, formula, binding) for c in conditions) == 1


def _try_modification(rng, script: dict, signatures) -> str | None:
    """One attempt at a random modification that applies; None when the drawn kind does not
    fit the script as it is (the caller draws again)."""
    target, binding, scope = _random_target(rng, script)
    op = rng.choice(("insert", "remove", "replace"))

    def g(formula):  # how the modification names a step/condition the script has
        return reference.ground(formula, binding)

    if rng.random() < 0.5:  # on the steps
        steps = script["steps"]
        where = rng.choice((None, "before", "after"))
        if where is not None and not steps:
            return None
        location = "step()"
        candidates = list(range(len(steps)))
        if where is not None:
            s = rng.choice(steps)
            k = next(i for i, step in enumerate(steps) if _same_grounded(step, s, binding))
            location = f"step({where}({g(s)}))"
            candidates = list(range(k)) if where == "before" else list(range(k + 1, len(steps)))
        if op == "insert":
            return f"modifyAction({target},insert({_random_step(rng, signatures, scope)}),{location})"
        if not candidates or (op == "remove" and len(steps) < 2):
            return None  # nothing to act on (and a script keeps at least one step)
        old = steps[rng.choice(candidates)]
        if op == "remove":
            return f"modifyAction({target},remove({g(old)}),{location})"
        new = _random_step(rng, signatures, scope)
        if _same_grounded(new, old, binding):
            return None
        return f"modifyAction({target},replace({new},{g(old)}),{location})"

    key = rng.choice(CONDITION_KEYS)  # on one of the four condition sets
    conditions = script[key]
    location = _LOCATION_OF[key]
    if op == "insert":
        new = _random_condition(rng, scope)
        if _condition_clash(conditions, new, binding):
            return None
        return f"modifyAction({target},insert({new}),{location})"
    if not conditions:
        return None
    old = rng.choice(conditions)
    if not _single_match(conditions, old, binding):
        return None
    if op == "remove":
        return f"modifyAction({target},remove({g(old)}),{location})"
    new = _random_condition(rng, scope)
    rest = [c for c in conditions if c != old]
    if _same_grounded(new, old, binding) or _condition_clash(rest, new, binding):
        return None
    return f"modifyAction({target},replace({new},{g(old)}),{location})"


def _random_modification(rng, script: dict, signatures) -> str:
    while True:
        modification = _try_modification(rng, script, signatures)
        if modification is not None:
            return modification


# --- the recipe -------------------------------------------------------------------------------


def iter_cases(n_scripts: int, mods_per_script: int, seed: int) -> Iterator[Case]:
    """Yield the cases one by one (for scaling to thousands of scripts)."""
    rng = random.Random(seed)
    pool: list[dict] = initial_actions()
    signatures = [(s["name"], [t for e in s["params"] for t in e.values()]) for s in pool]
    for index in range(n_scripts):
        script = _new_script(rng, index, signatures)
        current, modifications, expected = script, [], []
        for _ in range(mods_per_script):
            modification = _random_modification(rng, current, signatures)
            current = reference.apply(current, modification)
            modifications.append(modification)
            expected.append(current)
        yield Case(
            index=index,
            script=copy.deepcopy(script),
            pool=_PoolView(pool, len(pool)),
            modifications=modifications,
            expected=expected,
        )
        pool.append(script)  # later scripts may call this one (its base version)
        signatures.append((script["name"], [t for e in script["params"] for t in e.values()]))


def generate(n_scripts: int = 50, mods_per_script: int = 9, seed: int = 0) -> list[Case]:
    """The paper's evaluation set: n_scripts scripts with mods_per_script modifications each."""
    return list(iter_cases(n_scripts, mods_per_script, seed))
