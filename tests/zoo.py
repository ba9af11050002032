"""The shared scenario zoo: the paper's four modifications as predicates, and the larger exercise of its
future-work section (repeated squats with the arms up) that a change to squat can break."""

PAPER_MODS = {
    "pass": "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())",
    "squat": "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))",
    "show": "modifyAction(show(self,brad,knife),pass(self,brad,knife),remove(releaseObj(self,knife)),step())",
    "pickUp": "modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))",
}

SERVE = """name: serve
params: [{act1: agent}, {act2: agent}, {obj: object}]
steps: ["pickUp(?act1,?obj)", "handOver(?act1,?act2,?obj)"]
"""

PICKUP_WITH_EFFECT = """name: pickUp
params: [{act1: agent}, {obj: object}]
post: ["holding(?act1,?obj)"]
steps: ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)"]
"""

EXERCISE = """name: exercise
params:
  - act: agent
operating:
  - raised(?act,arms)
steps:
  - raise(?act,arms)
  - squat(?act)
  - squat(?act)
"""
