"""The action database as PDDL: written by unified-planning's PDDLWriter, read back by its PDDLReader to the
same actions, types, objects, initial state and goal — for every shipped robot and for generated stores of
the paper's evaluation — and accepted by a standard planner (pyperplan)."""

from __future__ import annotations

import pytest

from minidiarc.agent import codec
from minidiarc.agent.evaluation import generator
from minidiarc.agent.planning import build, pddl, solve
from minidiarc.agent.planning.model import up
from minidiarc.agent.store import ScriptStore, shipped_db_path
from minidiarc.agent.terms import parse_formula as F
from minidiarc.agent.types import TypeSystem
from minidiarc.sim.config import available_robots, load_robot


def _flat(e):
    return [x for a in e.args for x in _flat(a)] if e.is_and() else [e]


def _text(e, name, params):
    if e.is_fluent_exp():
        return f"{name(e.fluent())}({','.join(_text(a, name, params) for a in e.args)})"
    if e.is_parameter_exp():
        return f"#{params.index(e.parameter().name)}"
    if e.is_object_exp():
        return name(e.object())
    if e.is_not():
        return f"not({_text(e.arg(0), name, params)})"
    raise AssertionError(f"not a STRIPS expression: {e}")


def summary(problem, name):
    """Everything PDDL says, with ``name`` giving each item's PDDL name (parameters by position)."""
    actions = {}
    for a in problem.actions:
        ps = [p.name for p in a.parameters]
        actions[name(a)] = ([name(p.type) for p in a.parameters],
                            sorted(_text(c, name, ps) for pre in a.preconditions for c in _flat(pre)),
                            sorted((_text(ef.fluent, name, ps), ef.value.bool_constant_value()) for ef in a.effects))
    return {
        "types": sorted((name(t), name(t.father) if t.father else None) for t in problem.user_types),
        "fluents": sorted((name(f), tuple(name(p.type) for p in f.signature)) for f in problem.fluents),
        "objects": sorted((name(o), name(o.type)) for o in problem.all_objects),
        "actions": actions,
        "init": sorted(_text(k, name, []) for k, v in problem.explicit_initial_values.items()
                       if v.bool_constant_value()),
        "goal": sorted(_text(c, name, []) for g in problem.goals for c in _flat(g)),
    }


def round_trip(model, tmp_path):
    up()
    from unified_planning.io import PDDLWriter
    writer = PDDLWriter(model.problem)
    writer.get_domain(), writer.get_problem()        # the writer names each item as it writes it
    domain, problem = pddl.write(model, tmp_path)
    back = pddl.read(domain, problem)
    assert summary(back, lambda x: x.name) == summary(model.problem, writer.get_pddl_name)
    return back


def shipped(robot: str):
    config = load_robot(robot)
    with ScriptStore.open(shipped_db_path(), writable=False) as s:
        scripts = [s.lookup(n) for n in s.names()]
        types = s.types
    return types, [x for x in scripts if not x.primitive or x.name in config.primitives]


PICK_UP = codec.loads("name: pickUp\nparams: [{act1: agent}, {obj: object}]\npost: ['holding(?act1,?obj)']\n"
                      "steps: ['findObj(?act1,?obj)', 'graspObj(?act1,?obj)', 'moveObj(?act1,?obj,up)']\n")


@pytest.mark.parametrize("robot", available_robots())
def test_every_shipped_robot_round_trips(robot, tmp_path):
    types, scripts = shipped(robot)
    assert {"pr2", "nao"} <= set(available_robots())
    goal = [F("holding(brad,knife)")] if robot == "pr2" else [F("crouching(self)")]
    model = build(types, scripts, [F("on(knife,table)"), F("standing(self)")], goal)
    back = round_trip(model, tmp_path)
    assert {a.name for a in back.actions} == {s.name.lower() for s in scripts}
    assert model.unsaid == ["handOver: the operating condition holding(?a1,?o1) (must hold while it runs)"]
    assert ";;   " + model.unsaid[0] in (tmp_path / "domain.pddl").read_text()
    with up().OneshotPlanner(name="pyperplan") as planner:      # a standard planner reads it
        assert planner.solve(back).status.name in ("SOLVED_SATISFICING", "UNSOLVABLE_INCOMPLETELY")


def test_the_written_plan_is_the_planners_plan_of_the_read_problem(tmp_path):
    types, scripts = shipped("pr2")
    scripts = [PICK_UP if s.name == "pickUp" else s for s in scripts]
    model = build(types, scripts, [F("on(knife,table)")], [F("holding(brad,knife)")])
    back = round_trip(model, tmp_path)
    with up().OneshotPlanner(name="pyperplan") as planner:
        read_plan = [str(a) for a in planner.solve(back).plan.actions]
    ours = solve(model).steps
    assert [str(a) for a in ours] == ["pickUp(self,knife)", "handOver(self,brad,knife)"]
    assert read_plan == ["pickup(self, knife)", "handover(self, brad, knife)"]


@pytest.mark.parametrize("n,seed", [(50, 0), (200, 7)])
def test_generated_stores_of_the_evaluation_round_trip(n, seed, tmp_path):
    dicts = generator.initial_actions() + [c.final for c in generator.iter_cases(n, 2, seed)]
    scripts = [codec.from_dict(d) for d in dicts]
    with ScriptStore.open(shipped_db_path(), writable=False) as s:
        types = s.types
    goal = [F("holding(andy,ball)"), F("not(on(mug,table))")]
    model = build(types, scripts, [F("on(mug,table)"), F("touching(andy,cup)")], goal, actors=("andy", "tyler"))
    back = round_trip(model, tmp_path)
    assert len(back.actions) == len(scripts)
    unsaid = " ".join(model.unsaid)
    assert all(f"{s.name}: the operating condition {f} " in unsaid for s in scripts for f in s.operating)
    assert all(f"{s.name}: the failure post-condition {f} " in unsaid for s in scripts for f in s.failure)


def test_a_root_type_named_object_does_not_collide_with_pddls_object(tmp_path):
    types = TypeSystem({"agent": None, "object": None}, {"self": "agent", "brad": "agent", "knife": "object"},
                       predicates={"holding": ("agent", "object")})
    give = codec.loads("name: give\nparams: [{a: agent}, {b: agent}, {o: object}]\npre: ['holding(?a,?o)']\n"
                       "post: ['holding(?b,?o)', 'not(holding(?a,?o))']\nsteps: []\n")
    model = build(types, [give], [F("holding(self,knife)")], [F("holding(brad,knife)")])
    round_trip(model, tmp_path)
    text = (tmp_path / "domain.pddl").read_text()
    assert "object - object" not in text and " - object_" in text
