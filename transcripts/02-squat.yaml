# The paper's second case, "Repairing an Action by Inserting a Missing Step" (Nao).
robot: nao
speaker: brad
turns:
  - say: "Do a squat."
    goal: "squat(self)"
    reply: "(?i)^ok"
    world: ["raised(self,arms)", "standing(self)"]     # the omission Brad notices: the arms stay up
  - say: "Describe how to do a squat."
    goal: "describeAction(self,squat(self))"
    reply: "^To do a squat I raise my arms, I crouch down, and I stand up\\.$"
    script:
      name: squat
      params: [{act: agent}]
      steps: ["raise(?act,arms)", "crouch(?act)", "standUp(?act)"]
  - say: "When you do a squat make sure you lower your arms after you stand up."
    goal: "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    reply: "(?i)^ok"
    script:
      name: squat
      params: [{act: agent}]
      steps: ["raise(?act,arms)", "crouch(?act)", "standUp(?act)", "lower(?act,arms)"]
  - say: "Do a squat."
    goal: "squat(self)"
    reply: "(?i)^ok"
    world: ["not(raised(self,arms))", "standing(self)"]
