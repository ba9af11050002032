# Written by writer B (a helper who did not read the project's code): development corpus, frozen - do not edit.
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
    tags: [names-task, after]
  - id: squat-002
    say: "ur arms are still up lol. put them down at the end"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [textspeak, informal, description-first, multi-sentence]
  - id: squat-003
    say: "The robot should lower its arms once it stands back up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person]
  - id: squat-004
    say: "Arms down after standing up please."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [terse, polite]
  - id: squat-005
    say: "You forgot to lower your arms."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [described-failure]
  - id: squat-006
    say: "After you stand up, put your arms back down by your sides."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [after, synonym]
  - id: squat-007
    say: "Next time u squat, drop ur arms when ur done standing"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [textspeak, next-time, names-task, synonym]
  - id: squat-008
    say: "It left its arms in the air after the squat, it needs to bring them down at the end."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person, description-first]
  - id: squat-009
    say: "Don't keep your arms raised after standing, lower them."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [dont-x-y]
  - id: squat-010
    say: "lowr ur arms aftr u stand"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [typo, textspeak, terse]
  - id: squat-011
    say: "Good squat! But then your arms stayed up, so finish by lowering them."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [multi-sentence, description-first, polite]
  - id: squat-012
    say: "Please put down the arms after standing up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [non-native, polite]
  - id: squat-013
    say: "Make sure you lower you're arms after standing up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [make-sure, typo]
  - id: squat-014
    say: "The final step is missing: lowering the arms after getting up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [description-first, formal, synonym]
  - id: squat-015
    say: "arms. down. after. standing."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [terse]
  - id: squat-016
    say: "So it raised its arms, crouched, stood up, and then just... stayed like that with its arms up, which looks weird. After the standing up part it should lower the arms."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [rambling, third-person, description-first, multi-sentence]
  - id: squat-017
    say: "Your arms should come down when you are standing again."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [synonym]
  - id: squat-018
    say: "Once your back up, lower your amrs."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [synonym, typo]
  - id: squat-019
    say: "From now on, when squatting, bring your arms down after you've stood up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [from-now-on, names-task]
  - id: squat-020
    say: "Why are your arms still up? Lower them after you stand up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [multi-sentence, description-first, question-first]
  - id: squat-021
    say: "No. Wrong."
    expect: refuse
    alternatives: []
    tags: [refuse, vague, terse]
  - id: squat-022
    say: "Do it right this time."
    expect: refuse
    alternatives: []
    tags: [refuse, vague]
  - id: squat-023
    say: "you should have lowered your arms when you got up"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [you-should-have, synonym]
  - id: squat-024
    say: "Arms stay up at end, this is not correct. Must lower arms after stand up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [non-native, multi-sentence, description-first]
  - id: squat-025
    say: "Add lowering the arms at the very end of the squat."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [names-task, script-like]
  - id: squat-026
    say: "hey the squat is fine but add a step to lower arms after standup"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [informal, names-task, script-like]
  - id: squat-027
    say: "It forgot to put its arms down after it stood."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person, described-failure]
  - id: squat-028
    say: "After standing up, you need to relax your arms down."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [synonym]
  - id: squat-029
    say: "Finish the squat with your arms down, not up in the air."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [names-task]
  - id: squat-030
    say: "The part where you stand up - after that, lower your arms."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [relative-clause]
  - id: squat-031
    say: "Plz lower ur arms after u stand up thx"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [textspeak]
  - id: squat-032
    say: "Squat was okay, but the arms never came down again. Lower them after you stand."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [multi-sentence, description-first, names-task]
  - id: squat-033
    say: "Lower your hands after you stand up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [synonym]
  - id: squat-034
    say: "Bring your arms back down to your sides once you are uprigth again."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [synonym, typo]
  - id: squat-035
    say: "The robot needs to lower both arms at the end, after standig up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person, typo]
  - id: squat-036
    say: "you stood up with your arms still raised; next time lower them afterwards"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [description-first, next-time]
  - id: squat-037
    say: "Please remeber to lower your arms after standing up from the sqaut."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [polite, names-task, typo]
  - id: squat-038
    say: "Arms stayed up. Fix that."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [described-failure, terse, multi-sentence]
  - id: squat-039
    say: "Lower arms after standUp."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [script-like, terse]
  - id: squat-040
    say: "After getting up, take your arms down."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [non-native, synonym]
  - id: squat-041
    say: "Insert lower arms after stand up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [script-like]
  - id: squat-042
    say: "When done standing, arms down pls"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [textspeak, terse]
  - id: squat-043
    say: "i think the robot is supposed to put its arms down after it gets back up?"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [hedged, third-person]
  - id: squat-044
    say: "Your arms must go down after you stand up, they can't stay raised."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [multi-clause]
  - id: squat-045
    say: "Lowr your arms affter standing up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [typo]
  - id: squat-046
    say: "Once standing again, the arms should be lowered."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [passive, third-person]
  - id: squat-047
    say: "At the end of the squat, drop your arms."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [names-task, synonym]
  - id: squat-048
    say: "You didnt put your arms down after getting up from the crouch."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [described-failure, typo]
  - id: squat-049
    say: "Standing up is not the last thing - after it you lower the arms."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [non-native]
  - id: squat-050
    say: "I'd like you to lower your arms after you stand back up, plesae."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [polite, typo]
  - id: squat-051
    say: "Don't just stand there with your arms up! Put them down after standing."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [annoyed, multi-sentence]
  - id: squat-052
    say: "Next time, once u've stood up, lower ur arms too"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [textspeak, next-time]
  - id: squat-053
    say: "okay, so the robot did raise arms, crouch, stand, which is mostly right, except that after the stand it never lowers them again, so I guess add lowering the arms after standing up and that should fix it."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [rambling, third-person, description-first]
  - id: squat-054
    say: "lower the arms after stand up, it look strange with arms in air"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [non-native]
  - id: squat-055
    say: "Finish by lowering your arms."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [terse]
  - id: squat-056
    say: "Arms should be down at the end, after it stands."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person]
  - id: squat-057
    say: "U forgot the arms down part after standing up"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [described-failure, textspeak]
  - id: squat-058
    say: "You need to lower your arms as soon as you've stood up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [synonym]
  - id: squat-059
    say: "When you squat, after standing up again also lower the arms."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [names-task, non-native]
  - id: squat-060
    say: "hmm not quite"
    expect: refuse
    alternatives: []
    tags: [refuse, vague]
