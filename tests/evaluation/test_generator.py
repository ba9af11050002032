"""The random evaluation's generator follows the paper's recipe, deterministically."""

import copy
from collections import Counter

import pytest

from minidiarc.agent.evaluation import generator, reference
from minidiarc.agent.evaluation.generator import CONDITIONS, generate, iter_cases, pool_signatures


@pytest.fixture(scope="module")
def cases():
    return generate(50, 9, seed=7)


def types_of(script):
    return {"?" + name: t for entry in script["params"] for name, t in entry.items()}


def value_fits(value, slot_type, param_types):
    """A parameter of fitting type, or a constant of fitting type."""
    if value.startswith("?"):
        return value in param_types and generator.fits(slot_type, param_types[value])
    t = generator.constant_type(value)
    return t is not None and generator.fits(slot_type, t)


def split(formula):
    term = reference.parse_term(formula)
    assert not isinstance(term, str), formula
    name, args = term
    assert all(isinstance(a, str) for a in args), formula  # the paper's vocabulary is flat
    return name, list(args)


def assert_well_typed_step(step, signatures, param_types):
    name, args = split(step)
    assert name in signatures, step
    assert len(args) == len(signatures[name]), step
    for a, t in zip(args, signatures[name]):
        assert value_fits(a, t, param_types), (step, a, t)


def assert_well_typed_condition(condition, param_types):
    name, args = split(condition)
    assert name in CONDITIONS, condition
    assert len(args) == len(CONDITIONS[name])
    for a, t in zip(args, CONDITIONS[name]):
        assert value_fits(a, t, param_types), (condition, a, t)


def test_deterministic_for_a_seed(cases):
    again = generate(50, 9, seed=7)
    assert [(c.script, c.modifications, c.expected) for c in again] == [
        (c.script, c.modifications, c.expected) for c in cases
    ]
    other = generate(50, 9, seed=8)
    assert [c.modifications for c in other] != [c.modifications for c in cases]


def test_iter_cases_yields_the_same_as_generate():
    assert [(c.script, c.modifications) for c in iter_cases(5, 3, 11)] == [
        (c.script, c.modifications) for c in generate(5, 3, 11)
    ]


def test_fifty_by_nine_gives_450_modifications(cases):
    assert len(cases) == 50
    assert sum(len(c.modifications) for c in cases) == 450
    assert all(len(c.modifications) == len(c.expected) == 9 for c in cases)
    assert [c.name for c in cases] == [f"action_{i}" for i in range(50)]


def test_recipe_bounds(cases):
    for c in cases:
        s = c.script
        assert 1 <= len(s["params"]) <= 4
        assert all(len(e) == 1 and set(e.values()) <= {"agent", "object", "direction"} for e in s["params"])
        names = [n for e in s["params"] for n in e]
        assert len(set(names)) == len(names)
        n_conditions = sum(len(s[k]) for k in ("pre", "operating", "post", "failure"))
        assert 1 <= n_conditions <= 4
        assert 1 <= len(s["steps"]) <= 4
        assert "primitive" not in s
    # the random choices do spread over the range
    assert {len(c.script["params"]) for c in cases} == {1, 2, 3, 4}
    assert {len(c.script["steps"]) for c in cases} == {1, 2, 3, 4}


def test_pool_is_initial_actions_then_earlier_scripts(cases):
    initial = [s["name"] for s in generator.initial_actions()]
    assert initial == ["graspObj", "moveObj", "pickUp", "placeOn", "releaseObj"]
    for c in cases:
        names = [s["name"] for s in c.pool]
        assert names == initial + [f"action_{i}" for i in range(c.index)]
        assert all(s.get("primitive") is True for s in c.pool[:5])
        assert not any(s.get("primitive") for s in c.pool[5:])
    # earlier scripts in the pool are their base versions
    assert cases[-1].pool[5 + 3] == cases[3].script
    assert pool_signatures(cases[0].pool)["moveObj"] == ["agent", "object", "direction"]


def test_steps_name_pool_actions_with_fitting_arguments(cases):
    for c in cases:
        signatures = pool_signatures(c.pool)
        params = types_of(c.script)
        for step in c.script["steps"]:
            assert_well_typed_step(step, signatures, params)
        for cond in (x for k in ("pre", "operating", "post", "failure") for x in c.script[k]):
            assert_well_typed_condition(cond, params)
    # later scripts do call earlier generated ones
    assert any(split(s)[0].startswith("action_") for c in cases for s in c.script["steps"])


def test_modified_scripts_stay_well_typed(cases):
    for c in cases:
        signatures = pool_signatures(c.pool)
        params = types_of(c.script)
        for result in c.expected:
            assert result["name"] == c.name and result["params"] == c.script["params"]
            assert len(result["steps"]) >= 1
            for step in result["steps"]:
                assert_well_typed_step(step, signatures, params)
            for k in ("pre", "operating", "post", "failure"):
                assert len(set(result[k])) == len(result[k])
                for cond in result[k]:
                    assert_well_typed_condition(cond, params)


def test_expected_results_are_the_cumulative_reference_results(cases):
    for c in cases:
        current = copy.deepcopy(c.script)
        for mod, want in zip(c.modifications, c.expected):
            current = reference.apply(current, mod)
            assert current == want
        assert c.final == c.expected[-1]


LOCATIONS = {"pre-condition()", "operating-condition()", "post-condition(success)", "post-condition(failure)"}


def test_modifications_cover_every_kind_and_target_style(cases):
    kinds, locations, target_styles = Counter(), Counter(), Counter()
    for c in cases:
        for mod in c.modifications:
            head, (target, operation, where) = reference.parse_term(mod)
            assert head == "modifyAction"
            name, args = target
            op = operation[0]
            assert op in ("insert", "remove", "replace")
            assert len(operation[1]) == (2 if op == "replace" else 1)
            location = reference.format_term(where)
            assert location.startswith("step(") or location in LOCATIONS, mod
            assert name == c.name
            assert all(isinstance(a, str) for a in args)
            assert len(args) == len(c.script["params"])
            target_styles["variables" if all(a.startswith("?") for a in args) else "constants"] += 1
            if not all(a.startswith("?") for a in args):
                assert not any(a.startswith("?") for a in args)  # all constants, of fitting type
                for a, entry in zip(args, c.script["params"]):
                    assert generator.constant_type(a) == next(iter(entry.values()))
            kind = "step" if location.startswith("step(") else "condition"
            kinds[(op, kind)] += 1
            if location.startswith("step(before("):
                location = "before"
            elif location.startswith("step(after("):
                location = "after"
            locations[location] += 1
    assert set(kinds) == {(o, k) for o in ("insert", "remove", "replace") for k in ("step", "condition")}
    assert set(locations) == {
        "step()", "before", "after",
        "pre-condition()", "operating-condition()", "post-condition(success)", "post-condition(failure)",
    }
    total = sum(target_styles.values())
    assert 0.1 * total <= target_styles["constants"] <= 0.4 * total


def test_replace_never_swaps_a_formula_for_itself():
    n = 0
    for c in iter_cases(400, 9, seed=5):  # many, so an unguarded draw would show
        current = c.script
        for mod, result in zip(c.modifications, c.expected):
            term = reference.parse_term(mod)
            target, op, _ = term[1]
            if op[0] == "replace":
                n += 1
                new, old = (reference.format_term(x) for x in op[1])
                binding = reference.binding_of(current, target)
                assert reference.ground(new, binding) != reference.ground(old, binding), mod
            current = result
    assert n > 0


def test_constant_targets_exercise_lifting(cases):
    """Some modification with a constant target stores a formula in which a target constant
    was turned back into a parameter."""
    lifted = 0
    for c in cases:
        for mod in c.modifications:
            term = reference.parse_term(mod)
            target, op, _ = term[1]
            if any(a.startswith("?") for a in target[1]) or op[0] == "remove":
                continue
            stored = reference.format_term(op[1][0])
            binding = reference.binding_of(c.script, target)
            if reference.lift(stored, binding) != stored:
                lifted += 1
    assert lifted > 0


def test_scales():
    # a longer run stays consistent: each pool holds every earlier script
    last = None
    for last in iter_cases(300, 9, seed=3):
        pass
    assert last.index == 299 and len(last.pool) == 5 + 299
    assert len(last.pool[5:7]) == 2 and last.pool[-1]["name"] == "action_298"
