# A state goal planned over two actions: nothing says how to "make Brad hold the knife", but picking the
# knife up (its effect declared here, as after the paper's fourth case) and handing it over get there.
# The robot says the plan back and carries it out in the simulator step by step, with the usual checks.
robot: pr2
speaker: brad
scripts:
  - name: pickUp
    params: [{act1: agent}, {obj: object}]
    post: ["holding(?act1,?obj)"]
    steps: ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)"]
turns:
  - say: "Make sure I am holding the knife."
    goal: "holding(brad,knife)"
    reply: "^I will pick up the knife and then hand it to you\\.$"
    world: ["holding(brad,knife)", "not(holding(self,knife))"]
    belief: ["holding(brad,knife)", "not(holding(self,knife))"]
  - say: "I want the knife."
    goal: "holding(brad,knife)"
    reply: "^Ok"
    world: ["holding(brad,knife)"]
