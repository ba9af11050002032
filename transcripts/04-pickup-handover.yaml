# The paper's fourth case, "Adding an Effect to an Action Script" (PR2).
robot: pr2
speaker: brad
turns:
  - say: "Pick up the knife."
    goal: "pickUp(self,knife)"
    reply: "(?i)^ok"
    world: ["holding(self,knife)"]
    belief: ["not(holding(self,knife))"]      # it holds the knife but does not know it
  - say: "Hand me the knife."
    goal: "handOver(self,brad,knife)"
    reply: "^Sorry, I cannot hand you the knife because I am not holding the knife\\.$"
    world: ["holding(self,knife)", "not(holding(brad,knife))"]
  - say: "After you pick up the object successfully you are holding the object."
    goal: "modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))"
    reply: "(?i)^ok"
    script:
      name: pickUp
      params: [{act1: agent}, {obj: object}]
      post: ["holding(?act1,?obj)"]
      steps: ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)"]
  - say: "Pick up the knife."
    goal: "pickUp(self,knife)"
    reply: "(?i)^ok"
    belief: ["holding(self,knife)"]
  - say: "Hand me the knife."
    goal: "handOver(self,brad,knife)"
    reply: "(?i)^ok"
    world: ["holding(brad,knife)", "not(holding(self,knife))"]
    belief: ["holding(brad,knife)", "not(holding(self,knife))"]
