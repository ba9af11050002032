# The paper's open problem (Discussion and Future Work): squat is a step of a larger exercise that keeps
# the arms up through repeated squats. Brad's repair of squat (lower the arms at the end) would break
# exercise, so the robot says what would break and asks before it stores the change. Brad cancels once,
# then confirms; exercise now uses the new squat (an overwrite), and the confirmation says so.
robot: nao
speaker: brad
scripts:
  - name: exercise
    params: [{act: agent}]
    operating: ["raised(?act,arms)"]
    steps: ["raise(?act,arms)", "squat(?act)", "squat(?act)"]
turns:
  - say: "When you do a squat make sure you lower your arms after you stand up."
    goal: "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    reply: "^If I lower my arms at the end of squat, I will no longer have my arms raised while I do exercise\\. Keep the change\\?$"
    script:                                     # nothing stored yet
      name: squat
      steps: ["raise(?act,arms)", "crouch(?act)", "standUp(?act)"]
  - say: "No."
    goal: "answer(no)"
    reply: "^Ok, I left squat as it was\\.$"
    script:
      name: squat
      steps: ["raise(?act,arms)", "crouch(?act)", "standUp(?act)"]
  - say: "Yes."                                 # the question was answered: nothing is pending any more
    goal: "answer(yes)"
    reply: "^I have not asked you anything"
  - say: "When you do a squat make sure you lower your arms after you stand up."
    reply: "Keep the change\\?$"
  - say: "Yes."
    goal: "answer(yes)"
    reply: "^Ok\\. When I do a squat I will now also lower my arms after I stand up\\. The script exercise now uses the new version\\.$"
    script:
      name: squat
      steps: ["raise(?act,arms)", "crouch(?act)", "standUp(?act)", "lower(?act,arms)"]
  - say: "What did you change?"
    goal: "whatChanged(self)"
    reply: "^When I do a squat I will now also lower my arms after I stand up\\. The script exercise now uses the new version\\.$"
  - say: "Do a squat."
    goal: "squat(self)"
    reply: "(?i)^ok"
    world: ["not(raised(self,arms))", "standing(self)"]
