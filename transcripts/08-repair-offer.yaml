# Repair suggestions: handing over needs the robot to be holding the knife; picking it up would make that
# true (pickUp declares the effect here, as after the paper's fourth case), so the robot offers it and,
# on "yes", picks the knife up and then hands it over. Asked again, with the knife in Brad's hand, the
# offer comes again and "no" drops it.
robot: pr2
speaker: brad
scripts:
  - name: pickUp
    params: [{act1: agent}, {obj: object}]
    post: ["holding(?act1,?obj)"]
    steps: ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)"]
turns:
  - say: "Hand me the knife."
    goal: "handOver(self,brad,knife)"
    reply: "^Sorry, I cannot hand you the knife because I am not holding the knife\\. Shall I pick it up first\\?$"
    world: ["on(knife,table)", "not(holding(self,knife))"]
  - say: "Yes."
    goal: "answer(yes)"
    reply: "^Ok\\.$"
    world: ["holding(brad,knife)", "not(holding(self,knife))"]
    belief: ["holding(brad,knife)", "not(holding(self,knife))"]
  - say: "Hand me the knife."
    reply: "Shall I pick it up first\\?$"
  - say: "No."
    goal: "answer(no)"
    reply: "^Ok, I will not\\.$"
    world: ["holding(brad,knife)"]
