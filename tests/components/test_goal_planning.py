"""State goals and repair offers planned with unified-planning, on the bus: a plan over two actions carried
out step by step, the unsolvable goal (nothing runs), modifications feeding the next plan at once, and bad
input — unknown names, a planner that is not installed, times out or crashes — refused with a clear error
that leaves beliefs and skills as they were."""

from __future__ import annotations

import time

import pytest

from minidiarc.app.launcher import GoalResult
from minidiarc.agent.terms import parse_term
from minidiarc.components.actiondb import ActionDB
from minidiarc.components.goals import GoalManager
from minidiarc.components.goals.planning import PlannerConfig
from minidiarc.components.modifier import Modifier
from minidiarc.components.sequencer import Sequencer

from minidiarc.sim.scripted import ScriptedBody

from helpers import ask, started

P = parse_term
ADD_EFFECT = "modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))"
REMOVE_EFFECT = "modifyAction(pickUp(self,knife),remove(holding(self,knife)),post-condition(success))"


class BadPlanners:
    """Real unified-planning engines, registered in its factory: one whose solve raises (a crash), one that
    takes far longer than the configured limit."""

    @staticmethod
    def make(name, solve):
        from unified_planning.engines import Engine
        from unified_planning.engines.mixins import OneshotPlannerMixin
        from unified_planning.model import ProblemKind

        class Bad(Engine, OneshotPlannerMixin):
            def __init__(self, **options):
                Engine.__init__(self)
                OneshotPlannerMixin.__init__(self)

            @property
            def name(self):
                return name

            @staticmethod
            def supported_kind():
                kind = ProblemKind(version=2)
                kind.set_problem_class("ACTION_BASED")
                kind.set_typing("FLAT_TYPING")
                kind.set_typing("HIERARCHICAL_TYPING")
                return kind

            @staticmethod
            def supports(problem_kind):
                return problem_kind <= Bad.supported_kind()

            def _solve(self, problem, heuristic=None, timeout=None, output_stream=None):
                return solve()

        return Bad


def _crash():
    raise RuntimeError("segment table exhausted")


def _slow():
    time.sleep(5.0)
    raise RuntimeError("woke up too late")


@pytest.fixture
def body():
    return ScriptedBody.of_robot("pr2", predicates=("holding", "see", "on"))


def parts(bus, db_dir, body, planner=None):
    return started(bus, ActionDB(db_dir), Modifier(), GoalManager(facts=["on(knife,table)"], planner=planner),
                   Sequencer(), body)


def ready(bus):
    for _ in range(300):
        if ask(bus, "actiondb", "primitives").body["performable"]:
            return
        time.sleep(0.01)


def submit(bus, goal) -> GoalResult:
    return GoalResult.from_body(ask(bus, "goals", "submit", {"goal": goal, "speaker": "brad"}, timeout=30).body)


def beliefs(bus):
    return sorted(ask(bus, "goals", "beliefs").body["facts"])


def current(bus, name):
    return ask(bus, "actiondb", "lookup", {"name": name}).body["script"]


def test_a_state_goal_is_planned_over_two_actions_and_carried_out(bus, db_dir, body):
    with parts(bus, db_dir, body):
        ready(bus)
        assert submit(bus, ADD_EFFECT).ok
        r = submit(bus, "holding(brad,knife)")
        assert r.ok and r.justification == P("succeeded(holding(brad,knife))")
        assert r.reply["plan"] == ["pickUp(self,knife)", "handOver(self,brad,knife)"] == r.reply["done"]
        assert "holding(brad,knife)" in beliefs(bus) and "holding(self,knife)" not in beliefs(bus)
        assert body.performed[:3] == ["findObj(self,knife)", "graspObj(self,knife)", "moveObj(self,knife,up)"]
        assert "releaseObj(self,knife)" in body.performed
        again = submit(bus, "holding(brad,knife)")
        assert again.ok and again.reply == {"already": True}


def test_an_unsolvable_goal_is_explained_and_nothing_runs(bus, db_dir, body):
    with parts(bus, db_dir, body):
        ready(bus)
        before = beliefs(bus)
        r = submit(bus, "holding(brad,knife)")
        assert not r.ok and r.justification == P("cannot(holding(brad,knife),because(noPlan))")
        assert r.reply["unsolvable"] and body.performed == [] and beliefs(bus) == before


def test_modifications_feed_the_next_plan_at_once(bus, db_dir, body):
    with parts(bus, db_dir, body):
        ready(bus)
        assert submit(bus, ADD_EFFECT).ok
        plan = submit(bus, "holding(self,mug)")
        assert plan.ok and plan.reply["plan"] == ["pickUp(self,mug)"]
        assert submit(bus, REMOVE_EFFECT).ok
        r = submit(bus, "holding(self,ball)")
        assert r.justification == P("cannot(holding(self,ball),because(noPlan))")


def test_the_repair_offer_is_the_planners_plan_for_the_missing_pre_condition(bus, db_dir, body):
    with parts(bus, db_dir, body):
        ready(bus)
        assert submit(bus, ADD_EFFECT).ok
        r = submit(bus, "handOver(self,brad,knife)")
        assert not r.ok and r.reply["missing"] == ["holding(self,knife)"] and r.reply["offer"] == ["pickUp(self,knife)"]
        assert body.performed == []
        assert submit(bus, "answer(yes)").ok and "holding(brad,knife)" in beliefs(bus)


def test_a_goal_over_unknown_names_is_refused_naming_the_name(bus, db_dir, body):
    with parts(bus, db_dir, body):
        ready(bus)
        before = beliefs(bus)
        r = submit(bus, "holding(brad,knfe)")
        assert not r.ok and r.reply["error"] == "UnknownNameError" and "'knfe'" in r.reply["message"]
        assert "did you mean knife" in r.reply["message"]
        r = submit(bus, "hodling(brad,knife)")      # neither a script nor a predicate: not known how
        assert not r.ok and r.reason == P("not(knowHow(self,hodling))")
        assert body.performed == [] and beliefs(bus) == before


@pytest.mark.parametrize("config,error,words", [      # enhsp: a planner unified-planning knows, not installed
    (PlannerConfig(engine="enhsp"), "PlannerUnavailableError", "'enhsp' is not installed"),
    (PlannerConfig(engine="slow", timeout=0.2), "PlannerTimeoutError", "'slow' found no answer within 0.2 s"),
    (PlannerConfig(engine="crashing"), "PlannerFailedError", "stopped with an error: RuntimeError: segment table"),
])
def test_a_planner_that_is_missing_times_out_or_crashes_changes_nothing(bus, db_dir, body, config, error, words):
    from minidiarc.agent.planning.model import up
    factory = up().get_environment().factory
    for name in ("crashing", "slow"):
        if name not in factory.engines:
            factory.add_engine(name, __name__, name.upper())
    with parts(bus, db_dir, body, planner=config):
        ready(bus)
        assert submit(bus, ADD_EFFECT).ok
        before, pick = beliefs(bus), current(bus, "pickUp")
        r = submit(bus, "holding(brad,knife)")
        assert not r.ok and r.reply["error"] == error and words in r.reply["message"]
        assert r.justification == P(f"cannot(holding(brad,knife),because(rejected({error})))")
        assert body.performed == [] and beliefs(bus) == before and current(bus, "pickUp") == pick


def __getattr__(name):
    """``CRASHING`` and ``SLOW``, the engines unified-planning's factory loads by name from this module, made
    when it first asks (importing unified-planning at collection would cost every test worker ~1.5 s)."""
    if name in ("CRASHING", "SLOW"):
        engine = globals()[name] = BadPlanners.make(name.lower(), _crash if name == "CRASHING" else _slow)
        return engine
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
