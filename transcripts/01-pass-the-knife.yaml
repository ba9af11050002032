# The paper's first case, "Generalizing an Action by Replacing a Step" (PR2).
# Brad stands beside the robot: passing "forward" drops the knife out of his reach; after the change
# the robot moves the knife toward him and it lands within his reach — decided by the physics.
robot: pr2
speaker: brad
turns:
  - say: "Pass me the knife."
    goal: "pass(self,brad,knife)"
    reply: "(?i)^ok"
    world: ["not(within_reach(knife,brad))", "on(knife,table)", "not(holding(self,knife))"]
    script:
      name: pass
      params: [{act1: agent}, {act2: agent}, {obj: object}]
      steps:
        - findObj(?act1,?obj)
        - graspObj(?act1,?obj)
        - moveObj(?act1,?obj,up)
        - moveObj(?act1,?obj,forward)
        - releaseObj(?act1,?obj)
  - say: "When you pass me the knife replace move the knife forward with move the knife toward me."
    goal: "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    reply: "(?i)^ok"
    script:
      name: pass
      params: [{act1: agent}, {act2: agent}, {obj: object}]
      steps:
        - findObj(?act1,?obj)
        - graspObj(?act1,?obj)
        - moveObj(?act1,?obj,up)
        - moveObj(?act1,?obj,toward(?act2))
        - releaseObj(?act1,?obj)
  - say: "Pass me the knife."
    goal: "pass(self,brad,knife)"
    reply: "(?i)^ok"
    world: ["within_reach(knife,brad)", "not(holding(self,knife))"]
  # asked again where it is done: the knife lies by Brad; it is lifted and let go where it already was
  - say: "Pass me the knife."
    goal: "pass(self,brad,knife)"
    reply: "(?i)^ok"
    world: ["within_reach(knife,brad)", "on(knife,table)", "not(holding(self,knife))"]
