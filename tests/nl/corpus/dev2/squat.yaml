# Written by helper C (a writer blind to the project's code) as a second development set; frozen test data: do not edit.
scenario: squat
robot: nao
speaker: brad
before: ["Do a squat."]
items:
  - id: squat-001
    say: "When you do a squat, lower your arms after you stand up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [names-task]
  - id: squat-002
    say: "your arms stayd up at the end. put them down after standng."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [description-first, multi-sentence, typo]
  - id: squat-003
    say: "The robot should lower its arms once its standing agian."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person, typo]
  - id: squat-004
    say: "you forgot to put your arms down"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [implied-fix, description-first]
  - id: squat-005
    say: "After you stand back up, bring your arms back down please."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [after, polite, synonym]
  - id: squat-006
    say: "Don't leave your arms in the air after the squat. Lower them when you stand up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [dont, multi-sentence]
  - id: squat-007
    say: "lowr ur arms aftr standing up"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [typo, text-speak]
  - id: squat-008
    say: "Add a step at the end of the squat: lower the arms."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [technical]
  - id: squat-009
    say: "Append a lower-arms step after the stand up step."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [technical]
  - id: squat-010
    say: "It should put its arms down at the end!"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [terse, third-person]
  - id: squat-011
    say: "It needs to drop its arms after geting up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person, synonym, typo]
  - id: squat-012
    say: "I'd like you to finish the squat with your arms by your sides."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [outcome-only, names-task]
  - id: squat-013
    say: "You raised your arms, crouched and stood up, but then your arms were still raised. Lower them after standing up next time."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [description-first, multi-sentence, next-time]
  - id: squat-014
    say: "Please make sure that you lower your arms after you have stood up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [formal, make-sure, polite]
  - id: squat-015
    say: "a squat ends with arms down, not up. so put them down once u stand"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [teen, text-speak, multi-sentence]
  - id: squat-016
    say: "Once you are upright again, lowre your arms."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [synonym, typo]
  - id: squat-017
    say: "The sequence is missing a final step: lowering the arms after standing."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [technical, description-first]
  - id: squat-018
    say: "Next time, when you're done standing up, put your hands down."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [next-time, synonym]
  - id: squat-019
    say: "why are your arms still up? put them down after you stand"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [question, description-first, multi-sentence]
  - id: squat-020
    say: "It shoud lower it's arms after it stands up"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [typo, third-person]
  - id: squat-021
    say: "You look like you're surrendering lol. arms down after the squat"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [teen, description-first, multi-sentence]
  - id: squat-022
    say: "Stand up and than lower your arms."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [first-then, typo]
  - id: squat-023
    say: "Lower your arms at the end of the squat, after you stand up, so you are back where you started."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [reason, names-task]
  - id: squat-024
    say: "The nao kept its arms raised. It has to lower them after standing up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person, description-first, multi-sentence]
  - id: squat-025
    say: "from now on lower teh arms after u get up"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [from-now-on, synonym, typo, text-speak]
  - id: squat-026
    say: "After the standing-up part, your arms need to come down."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [after, relative-clause]
  - id: squat-027
    say: "Good squat, but you did not lower your arms afterwards. Please do that after you stand."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [polite, description-first, multi-sentence]
  - id: squat-028
    say: "pls put ur arms down when u stand up"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [text-speak]
  - id: squat-029
    say: "Your arms shoud come down after you rise up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [synonym, typo]
  - id: squat-030
    say: "Forgot the arms. Down, after standing."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [terse, multi-sentence, description-first]
  - id: squat-031
    say: "The robot should add lowering the arms as the last step of its squat."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [technical, third-person]
  - id: squat-032
    say: "The arms were left up. They should be lowered after the robot stands."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person, description-first, multi-sentence]
  - id: squat-033
    say: "I want you to end up standing with your arms down."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [outcome-only]
  - id: squat-034
    say: "Make sure you bring your arms down after standing back up, otherwise you're not finished."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [make-sure, reason]
  - id: squat-035
    say: "Raising the arms is fine, but lower them again after you stand."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [after]
  - id: squat-036
    say: "ur arms r still up!!"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [implied-fix, text-speak, annoyed]
  - id: squat-037
    say: "Kindly lower your arms following the standing motion."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [formal, synonym, technical]
  - id: squat-038
    say: "after stand up, arms go down please"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [non-native, polite]
  - id: squat-039
    say: "The robot forgot to put its arms down when it got up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [implied-fix, third-person, description-first]
  - id: squat-040
    say: "Next time you squat, finsh by lowering your arms once you're up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [names-task, next-time, typo]
  - id: squat-041
    say: "Insert lower arms after standUp."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [technical, terse]
  - id: squat-042
    say: "Put your arms back down after you stand, don't keep them raised."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [dont]
  - id: squat-043
    say: "Your arms stayed raised after the squat; lowering them after you stand would complete it."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [description-first]
  - id: squat-044
    say: "Lowr your arms aftr you stnad up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [typo]
  - id: squat-045
    say: "when it's finished standing, it should relax its arms down to the sides"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [synonym, third-person]
  - id: squat-046
    say: "At the end of the squat, after standing, the arms must be lowered."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [formal, names-task]
  - id: squat-047
    say: "I think it should lower its arms after it's back up. That would look more natural."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person, reason, multi-sentence]
  - id: squat-048
    say: "u never put ur arms down after getting up"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [implied-fix, description-first, text-speak]
  - id: squat-049
    say: "Lower your arms after you stand up, and actually don't bother raising them at the start either."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
      - "modifyAction(squat(self),remove(raise(self,arms)),step())"
    alternatives: []
    tags: [two-corrections, dont]
  - id: squat-050
    say: "hands down when you're back up, ok?"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [synonym]
  - id: squat-051
    say: "You stood up with your arms still in the air. Next time lower them."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [description-first, multi-sentence, next-time]
  - id: squat-052
    say: "It needs one more move after standing: arms down."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person, technical]
  - id: squat-053
    say: "Dont forget to lower you're arms after you stand up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [typo, dont]
  - id: squat-054
    say: "Bring the arms down after u come up from the couch."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [synonym, typo, text-speak]
  - id: squat-055
    say: "That wasn't right."
    expect: refuse
    alternatives: []
    tags: [refuse]
  - id: squat-056
    say: "Something looked off with that."
    expect: refuse
    alternatives: []
    tags: [refuse]
  - id: squat-057
    say: "When you stood up your arms were still in the air, like you were cheering."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [implied-fix, description-first]
  - id: squat-058
    say: "After you straighten up your arms should go down too, they shouldnt stay up the whole time."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [typo, after]
  - id: squat-059
    say: "You should have lowered your arms after standing up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [you-should-have]
  - id: squat-060
    say: "The squat was ok but the arms have to come down again after it stands up, it looks weird otherwise."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person, reason, names-task]
