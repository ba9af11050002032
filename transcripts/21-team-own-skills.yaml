# skills: own -- each robot has its own action database: a change taught to dempster stays dempster's.
robots: {dempster: nao, shafer: nao}
skills: own
speaker: brad
turns:
  - say: "Dempster, when you do a squat make sure you lower your arms after you stand up."
    goal: "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    reply: "^Dempster: (?i:ok)"
    script:
      name: squat
      steps: ["raise(?act,arms)", "crouch(?act)", "standUp(?act)", "lower(?act,arms)"]
  - say: "Shafer, do a squat."
    goal: "squat(self)"
    reply: "^Shafer: (?i:ok)"
    world: ["raised(shafer,arms)", "standing(shafer)"]
    script:
      name: squat
      steps: ["raise(?act,arms)", "crouch(?act)", "standUp(?act)"]
  - say: "Do a squat dempster."
    reply: "^Dempster: (?i:ok)"
    world: ["not(raised(dempster,arms))", "raised(shafer,arms)"]
