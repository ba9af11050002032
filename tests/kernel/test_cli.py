"""The command line, run as a user would: the console script in a subprocess."""

import subprocess
import sys

import yaml

from zoo import PAPER_MODS


def run(*args, check=True):
    p = subprocess.run([sys.executable, "-m", "minidiarc.app.cli", *args], capture_output=True, text=True,
                       timeout=120)
    if check:
        assert p.returncode == 0, p.stderr
    return p


def show(db, name):
    return yaml.safe_load(run("scripts", "show", name, "--format", "yaml", "--db", str(db)).stdout)


def test_modify_gives_the_papers_new_scripts(db_dir):
    p = run("modify", "--db", str(db_dir), *PAPER_MODS.values())
    assert "pass: replaced step moveObj(?act1,?obj,forward) with moveObj(?act1,?obj,toward(?act2))" in p.stdout
    assert show(db_dir, "pass")["steps"] == ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)",
                                             "moveObj(?act1,?obj,toward(?act2))", "releaseObj(?act1,?obj)"]
    assert show(db_dir, "squat")["steps"] == ["raise(?act,arms)", "crouch(?act)", "standUp(?act)", "lower(?act,arms)"]
    # show is made from pass as it is at that point: already toward the receiver (the paper's third table)
    assert show(db_dir, "show")["steps"] == ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)",
                                             "moveObj(?act1,?obj,toward(?act2))"]
    assert show(db_dir, "pass")["steps"][-1] == "releaseObj(?act1,?obj)"     # pass unchanged by "like"
    assert show(db_dir, "pickUp")["post"] == ["holding(?act1,?obj)"]
    docs = list(yaml.safe_load_all(run("scripts", "show", "pickUp", "--all-versions", "--format", "yaml",
                                       "--db", str(db_dir)).stdout))
    assert [d["post"] for d in docs] == [[], ["holding(?act1,?obj)"]]


def test_modify_failure_is_one_line_and_non_zero(db_dir):
    p = run("modify", "--db", str(db_dir), "modifyAction(pass(self,brad,knife),remove(locate(self,brad)),step())",
            check=False)
    assert p.returncode == 1
    assert p.stderr.startswith("error: ") and "no step of pass matches locate(self,brad)" in p.stderr
    assert "Traceback" not in p.stderr
    assert show(db_dir, "pass")["steps"][3] == "moveObj(?act1,?obj,forward)"


def test_modify_from_file(db_dir, tmp_path):
    f = tmp_path / "mods.txt"
    f.write_text("# the second case\n" + PAPER_MODS["squat"] + "\n")
    run("modify", "--db", str(db_dir), "--from", str(f))
    assert show(db_dir, "squat")["steps"][-1] == "lower(?act,arms)"


def test_eval_reproduces_the_papers_450():
    p = run("eval", "--scripts", "50", "--mods", "9", "--seed", "3")
    assert p.stdout.strip() == "450/450"


def test_scripts_list_and_unknown_name():
    p = run("scripts", "list")
    assert "handOver(?a1,?a2,?o1)  [4 step(s)]" in p.stdout
    p = run("scripts", "show", "pas", check=False)
    assert p.returncode == 1 and "did you mean pass?" in p.stderr
    p = run("scripts", "show", "handOver")
    assert "Pre-Conditions" in p.stdout and "holding(?a1,?o1)" in p.stdout


def test_eval_reports_a_mismatch_and_exits_non_zero(monkeypatch, capsys):
    """A broken operator (insert appends even with an anchor) must be caught by the comparison."""
    from dataclasses import replace as dc_replace

    from minidiarc.app import cli
    from minidiarc.agent.evaluation import run as eval_run
    from minidiarc.agent.modification import Insert, StepLocation

    real = eval_run.apply_modification

    def broken(mod, catalog, **kw):
        if isinstance(mod.op, Insert) and isinstance(mod.location, StepLocation) and mod.location.anchor is not None:
            mod = dc_replace(mod, location=StepLocation())
        return real(mod, catalog, **kw)

    monkeypatch.setattr(eval_run, "apply_modification", broken)
    assert cli.main(["eval", "--scripts", "20", "--mods", "9", "--seed", "1"]) == 1
    out = capsys.readouterr()
    matched, total = map(int, out.out.strip().split("/"))
    assert total == 180 and matched < total
    assert "mismatch in action_" in out.err


def test_parse_prints_one_predicate_per_utterance_and_errors_in_place(tmp_path):
    f = tmp_path / "dialogue.txt"
    f.write_text("Pick up the knife.\nAfter you pick up the object successfully you are holding the object.\n"
                 "blorp the knife\nHand me the knife.\n")
    p = run("parse", "--from", str(f), check=False)
    lines = p.stdout.strip().splitlines()
    assert lines == ["pickUp(self,knife)",
                     "modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))",
                     lines[2], "handOver(self,brad,knife)"]
    assert lines[2].startswith("error: Sorry, I don't understand the word 'blorp'")
    assert p.returncode == 1
    p = run("parse", "--speaker", "andy", "Pass me the knife.")
    assert p.stdout.strip() == "pass(self,andy,knife)"


def test_scripts_export_writes_pddl_a_planner_reads_and_refuses_unknown_names(db_dir, tmp_path):
    run("modify", "--db", str(db_dir), "modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))")
    p = run("scripts", "export", "--pddl", str(tmp_path / "out"), "--db", str(db_dir), "--goal", "holding(brad,knife)",
            "--fact", "on(knife,table)")
    assert "not in STRIPS, named in the domain's comment: handOver: the operating condition" in p.stdout
    domain, problem = (tmp_path / "out" / "domain.pddl").read_text(), (tmp_path / "out" / "problem.pddl").read_text()
    assert domain.startswith(";; The action scripts") and "(:action pickup" in domain
    assert "(holding brad knife)" in problem and "(on knife table)" in problem
    from minidiarc.agent.planning import pddl
    from minidiarc.agent.planning.model import up
    with up().OneshotPlanner(name="pyperplan") as planner:
        plan = planner.solve(pddl.read(tmp_path / "out" / "domain.pddl", tmp_path / "out" / "problem.pddl")).plan
    assert [a.action.name for a in plan.actions] == ["pickup", "handover"]
    bad = run("scripts", "export", "--pddl", str(tmp_path / "bad"), "--goal", "holding(brad,knfe)", check=False)
    assert bad.returncode == 1 and "unknown constant 'knfe'" in bad.stderr and not (tmp_path / "bad").exists()
    assert "needs --pddl DIR" in run("scripts", "export", check=False).stderr


def test_scripts_export_takes_the_initial_state_from_the_simulator_on_request(tmp_path):
    p = run("scripts", "export", "--pddl", str(tmp_path / "out"), "--world", "pr2", "--goal", "holding(brad,knife)")
    assert "wrote" in p.stdout and "pybullet build time" not in p.stdout + p.stderr
    problem = (tmp_path / "out" / "problem.pddl").read_text()
    init = problem.split("(:init", 1)[1].split("(:goal", 1)[0]
    # what the pr2's scene really has: the robot sees the knife, the knife lies on the table; nothing is held
    assert "(see self knife)" in init and "(on knife table)" in init and "(holding " not in init
    from minidiarc.agent.planning import pddl
    assert pddl.read(tmp_path / "out" / "domain.pddl", tmp_path / "out" / "problem.pddl").initial_values
    bad = run("scripts", "list", "--world", "pr2", check=False)
    assert bad.returncode == 1 and "go with 'scripts export'" in bad.stderr


def test_every_command_that_takes_a_robot_names_every_shipped_one():
    from minidiarc.sim.config import available_robots
    assert {"pr2", "nao", "kinova"} <= set(available_robots())
    for command in ("up", "repl", "web"):
        text = " ".join(run(command, "--help").stdout.split())
        assert f"the robot configuration ({', '.join(available_robots())})" in text, (command, text)
