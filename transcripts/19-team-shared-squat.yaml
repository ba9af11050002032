# DIARC's two-Nao demonstration: a change taught to one robot is used by the other at once (one shared
# action database, the default for a team).
robots: {dempster: nao, shafer: nao}
speaker: brad
turns:
  - say: "Hello dempster."
    reply: "^Dempster: Hello, Brad\\.$"
  - say: "Do a squat."
    goal: "squat(self)"
    reply: "^Dempster: (?i:ok)"
    world: ["raised(dempster,arms)", "standing(dempster)", "not(raised(shafer,arms))"]
  - say: "When you do a squat make sure you lower your arms after you stand up."
    goal: "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    reply: "^Dempster: (?i:ok)"
    script:
      name: squat
      steps: ["raise(?act,arms)", "crouch(?act)", "standUp(?act)", "lower(?act,arms)"]
  - say: "Do a squat shafer."
    goal: "squat(self)"
    reply: "^Shafer: (?i:ok)"
    world: ["not(raised(shafer,arms))", "standing(shafer)", "raised(dempster,arms)"]
    belief: ["standing(shafer)"]
  - say: "Describe how to do a squat."
    goal: "describeAction(self,squat(self))"
    reply: "^Shafer: To do a squat I raise my arms, I crouch down, I stand up, and I lower my arms\\.$"
    script:
      name: squat
      steps: ["raise(?act,arms)", "crouch(?act)", "standUp(?act)", "lower(?act,arms)"]
  - say: "dempster, do a squat"
    reply: "^Dempster: (?i:ok)"
    world: ["not(raised(dempster,arms))", "standing(dempster)"]
