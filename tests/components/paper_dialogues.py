"""The paper's four case studies as goal-level dialogues (canonical goals, no language).

Each case is a function of a running agent that submits the paper's goals, checks what the paper says
must come out, and returns a record of every turn -- (goal, status, justification, world and belief
checks, stored steps) -- so that one-process and multi-process runs can be compared for equality.
"""

from __future__ import annotations

from minidiarc.agent.terms import parse_term

from zoo import PAPER_MODS

P = parse_term


def turn(agent, goal, *, world=(), belief=(), script=None):
    r = agent.submit(goal, "brad")
    rec = {"goal": goal, "status": r.status, "justification": str(r.justification),
           "world": {f: agent.world(f) for f in world}, "belief": {f: agent.believes(f) for f in belief}}
    if script:
        s = agent.script(script)
        rec["script"] = {k: s.get(k) for k in ("params", "pre", "post", "steps")}
    return rec


def case1_pass(agent):
    t = [turn(agent, "pass(self,brad,knife)", world=["not(within_reach(knife,brad))", "on(knife,table)"]),
         turn(agent, PAPER_MODS["pass"], script="pass"),
         turn(agent, "pass(self,brad,knife)", world=["within_reach(knife,brad)", "on(knife,table)"])]
    assert [x["status"] for x in t] == ["succeeded"] * 3, t
    assert t[0]["world"] == {"not(within_reach(knife,brad))": True, "on(knife,table)": True}
    assert t[1]["script"]["steps"] == ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)",
                                       "moveObj(?act1,?obj,toward(?act2))", "releaseObj(?act1,?obj)"]
    assert t[2]["world"] == {"within_reach(knife,brad)": True, "on(knife,table)": True}
    return t


def case2_squat(agent):
    t = [turn(agent, "describeAction(self,squat)", script="squat"),
         turn(agent, "squat(self)", world=["raised(self,arms)", "standing(self)"]),
         turn(agent, PAPER_MODS["squat"], script="squat"),
         turn(agent, "squat(self)", world=["not(raised(self,arms))", "standing(self)"],
              belief=["not(raised(self,arms))", "standing(self)"])]
    assert [x["status"] for x in t] == ["succeeded"] * 4, t
    assert t[0]["script"]["steps"] == ["raise(?act,arms)", "crouch(?act)", "standUp(?act)"]
    assert t[1]["world"] == {"raised(self,arms)": True, "standing(self)": True}
    assert t[2]["script"]["steps"] == ["raise(?act,arms)", "crouch(?act)", "standUp(?act)", "lower(?act,arms)"]
    assert all(t[3]["world"].values()) and all(t[3]["belief"].values())
    return t


def case3_show(agent):
    t = [turn(agent, "show(self,brad,knife)"),
         turn(agent, PAPER_MODS["show"], script="show"),
         turn(agent, "show(self,brad,knife)", world=["on(knife,table)"]),
         turn(agent, "describeAction(self,show(knife))")]
    assert t[0]["justification"] == "cannot(show(self,brad,knife),because(not(knowHow(self,show))))"
    assert t[1]["status"] == "succeeded"
    assert t[1]["script"]["steps"] == ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)",
                                       "moveObj(?act1,?obj,forward)"]
    assert len(agent.script("pass")["steps"]) == 5   # pass unchanged beside the new show
    assert t[2]["justification"] == ("cannot(show(self,brad,knife),because(failed(findObj(self,knife),"
                                     "not(see(self,knife)))))")
    assert t[3]["status"] == "succeeded"
    return t


def case4_pickup_handover(agent):
    t = [turn(agent, "pickUp(self,knife)", world=["holding(self,knife)"], belief=["not(holding(self,knife))"]),
         turn(agent, "handOver(self,brad,knife)", world=["holding(self,knife)", "not(holding(brad,knife))"]),
         turn(agent, PAPER_MODS["pickUp"], script="pickUp"),
         turn(agent, "pickUp(self,knife)", belief=["holding(self,knife)"]),
         turn(agent, "handOver(self,brad,knife)", world=["holding(brad,knife)", "not(holding(self,knife))"],
              belief=["holding(brad,knife)", "not(holding(self,knife))"])]
    assert t[0]["status"] == "succeeded" and all(t[0]["world"].values()) and all(t[0]["belief"].values())
    assert t[1]["justification"] == "cannot(handOver(self,brad,knife),because(not(holding(self,knife))))"
    assert all(t[1]["world"].values())
    assert t[2]["script"]["post"] == ["holding(?act1,?obj)"]
    assert t[3]["status"] == "succeeded" and t[3]["belief"] == {"holding(self,knife)": True}
    assert t[4]["status"] == "succeeded" and all(t[4]["world"].values()) and all(t[4]["belief"].values())
    return t
