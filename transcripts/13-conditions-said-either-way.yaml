# DIARC's phrasing of conditions beside ours ("add pre condition sees the knife to pickup the knife"), with
# the state said either way; and changes that cannot be made, said as what was looked for and where.
robot: pr2
speaker: brad
turns:
  - say: "Add pre condition sees the knife to pickup the knife."
    goal: "modifyAction(pickUp(self,knife),insert(see(self,knife)),pre-condition())"
    reply: "^Ok\\. Now I know that before I pick up the knife, I must see it\\."
    script:
      name: pickUp
      pre: ["see(?act1,?obj)"]
  - say: "Add overall condition you are holding the knife to pass me the knife."
    goal: "modifyAction(pass(self,brad,knife),insert(holding(self,knife)),operating-condition())"
    reply: "^Ok\\."
  - say: "Add success effect holding the knife to pick up the knife."
    goal: "modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))"
    reply: "^Ok\\."
  - say: "Remove success effect holding the knife from pick up the knife."
    goal: "modifyAction(pickUp(self,knife),remove(holding(self,knife)),post-condition(success))"
    reply: "^Ok\\."
  - say: "Add failure effect you are not holding the knife to pick up the knife."
    goal: "modifyAction(pickUp(self,knife),insert(not(holding(self,knife))),post-condition(failure))"
    reply: "^Ok\\."
  - say: "When you pass me the knife, remove find the knife after you release it."
    reply: "^When I pass you the knife I never find it after I release it, so there was nothing to remove\\."
  - say: "When you pass me the knife, move it down after you lift it."
    reply: "^When I pass you the knife I never pick it up, so I do not know where that goes\\."
  - say: "When you pass me the knife, replace move it left with move it right."
    reply: "^When I pass you the knife I never move it left, so there was nothing to replace\\. Did you mean moving it up\\?$"
