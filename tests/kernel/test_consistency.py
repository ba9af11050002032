from minidiarc.agent import codec
from minidiarc.agent.consistency import check_change, dry_run, ground_problem
from minidiarc.agent.modification import parse_modification
from minidiarc.agent.operators import apply_modification
from minidiarc.agent.store import MemoryCatalog, ScriptStore, shipped_db_path
from minidiarc.agent.terms import Const, Var
from zoo import EXERCISE, PAPER_MODS



def catalog(*extra):
    with ScriptStore.open(shipped_db_path(), writable=False) as s:
        return MemoryCatalog(s.types, [s.lookup(n) for n in s.names()] + [codec.loads(t) for t in extra])


def test_lowering_the_arms_in_squat_is_flagged_inside_exercise():
    before = catalog(EXERCISE)
    assert dry_run(before.lookup("exercise"), before.lookup).problems == ()
    result = apply_modification(parse_modification(PAPER_MODS["squat"]), before)
    after = catalog(EXERCISE)
    after.put(result.script)
    report = check_change(result.original, result.script, before.lookup, after.lookup, ["exercise"])
    assert not report.consistent and report.checked == ("squat", "exercise")
    (p,) = report.problems
    assert (p.kind, p.script, str(p.condition), str(p.breaker)) == ("operating", "exercise", "raised(?act,arms)",
                                                                   "squat(?act)")
    g = ground_problem(p, {Var("act"): Const("self")})
    assert str(g.condition) == "raised(self,arms)"


def test_a_change_that_breaks_nothing_is_consistent():
    before = catalog(EXERCISE)
    result = apply_modification(parse_modification(PAPER_MODS["pass"]), before)
    after = catalog(EXERCISE)
    after.put(result.script)
    assert check_change(result.original, result.script, before.lookup, after.lookup, []).consistent


def test_a_step_whose_pre_condition_earlier_steps_contradict():
    c = catalog("name: needsup\nprimitive: true\nparams: [{act: agent}]\npre:\n  - raised(?act,arms)\n",
                "name: routine\nparams: [{act: agent}]\nsteps:\n  - raise(?act,arms)\n  - needsup(?act)\n")
    assert dry_run(c.lookup("routine"), c.lookup).problems == ()
    r = apply_modification(parse_modification(
        "modifyAction(routine(self),insert(lower(self,arms)),step(before(needsup(self))))"), c)
    after = MemoryCatalog(c.types, [c.lookup(n) for n in c.names()])
    after.put(r.script)
    (p,) = check_change(r.original, r.script, c.lookup, after.lookup, []).problems
    assert (p.kind, p.step_index, str(p.condition), p.broken_by) == ("pre", 2, "raised(?act,arms)", 1)


def test_handover_ends_its_own_operating_condition_without_a_problem():
    c = catalog("name: release2\nprimitive: true\nparams: [{a: agent}, {o: object}]\npost:\n  - not(holding(?a,?o))\n",
                "name: give\nparams: [{a1: agent}, {a2: agent}, {o1: object}]\npre:\n  - holding(?a1,?o1)\n"
                "operating:\n  - holding(?a1,?o1)\npost:\n  - not(holding(?a1,?o1))\nsteps:\n"
                "  - locate(?a1,?a2)\n  - release2(?a1,?o1)\n")
    assert dry_run(c.lookup("give"), c.lookup).problems == ()
    r = apply_modification(parse_modification(
        "modifyAction(give(self,brad,knife),insert(locate(self,brad)),step())"), c)
    after = MemoryCatalog(c.types, [c.lookup(n) for n in c.names()])
    after.put(r.script)
    (p,) = check_change(r.original, r.script, c.lookup, after.lookup, []).problems
    assert p.kind == "operating" and str(p.condition) == "holding(?a1,?o1)"   # released before its last step now


def test_every_break_is_found_though_the_validator_stops_at_the_first():
    c = catalog("name: needsup\nprimitive: true\nparams: [{act: agent}]\npre:\n  - raised(?act,arms)\n",
                "name: needsdown\nprimitive: true\nparams: [{act: agent}]\npre:\n  - not(raised(?act,arms))\n",
                "name: routine\nparams: [{act: agent}]\noperating:\n  - standing(?act)\npost:\n  - raised(?act,arms)\n"
                "steps:\n  - raise(?act,arms)\n  - needsup(?act)\n  - needsdown(?act)\n  - crouch(?act)\n"
                "  - needsup(?act)\n  - lower(?act,arms)\n")
    problems = {(p.kind, p.step_index, str(p.condition), p.broken_by)
                for p in dry_run(c.lookup("routine"), c.lookup).problems}
    assert problems == {("pre", 2, "not(raised(?act,arms))", 0),      # raised by step 0
                        ("operating", None, "standing(?act)", 3),    # crouching ends standing
                        ("post", None, "raised(?act,arms)", 5)}      # lowered at the end
