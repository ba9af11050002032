"""The planner's lean model (actors typed, parameters no condition names fixed) against the plain one that
is exported: on generated stores, a goal has a plan in one exactly when it has one in the other, and the
lean plan is valid in the plain model (checked by unified-planning's sequential plan validator)."""

from __future__ import annotations

import pytest

from minidiarc.agent import codec
from minidiarc.agent.evaluation import generator
from minidiarc.agent.planning import build, plan, solve
from minidiarc.agent.planning.model import up
from minidiarc.agent.store import ScriptStore, shipped_db_path
from minidiarc.agent.terms import parse_formula as F

GOALS = ["holding(self,ball)", "on(mug,cup)", "touching(self,table)", "see(self,cup)", "not(on(mug,table))",
         "holding(andy,mug)", "touching(ball,laura)"]


@pytest.mark.parametrize("seed", [0, 5])
def test_the_lean_model_plans_exactly_when_the_plain_one_does(seed):
    scripts = [codec.from_dict(d) for d in generator.initial_actions()
               + [c.final for c in generator.iter_cases(25, 3, seed)]]
    with ScriptStore.open(shipped_db_path(), writable=False) as s:
        types = s.types
    facts = [F("on(mug,table)"), F("holding(tyler,cup)")]
    u = up()
    from unified_planning.plans import ActionInstance, SequentialPlan
    found = 0
    for g in GOALS:
        plain = build(types, scripts, facts, [F(g)])
        lean = plan(types, scripts, facts, [F(g)], timeout=60)
        assert lean.found == solve(plain, timeout=60).found, g
        if lean.found:
            found += 1
            actions = {a.name: a for a in plain.problem.actions}
            steps = [ActionInstance(actions[step.functor], [plain.objects[a.name] for a in step.args])
                     for step in lean.steps]
            with u.PlanValidator(name="sequential_plan_validator") as v:
                assert v.validate(plain.problem, SequentialPlan(steps)).status.name == "VALID", (g, lean.steps)
    assert found >= 2
