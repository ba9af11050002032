# Written by helper writer A (a helper that did not read the project's code); frozen test data, do not edit.
scenario: squat
robot: nao
speaker: brad
before: ["Do a squat."]
items:
  - id: squat-001
    say: "Your arms stayed up at the end. Put them down after you stand up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [description-first, multi-sentence, synonym]
  - id: squat-002
    say: "lower your arms after standing up"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [lowercase]
  - id: squat-003
    say: "After you stand back up, bring you arms down."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [after, synonym, typo]
  - id: squat-004
    say: "The robot should lower it's arms once its standing again."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person, typo]
  - id: squat-005
    say: "you forgot to put your arms down"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [implied-fix, description-first]
  - id: squat-006
    say: "When you do a sqaut, remember to drop your arms at the end."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [names-task, synonym, typo]
  - id: squat-007
    say: "Arms down after standing pls"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [terse, phone]
  - id: squat-008
    say: "Next time lower ur arms when u stand up"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [next-time, typo, text-speak]
  - id: squat-009
    say: "It left its arms in the air. It needs to lower them after getting up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person, description-first, multi-sentence, synonym]
  - id: squat-010
    say: "Make sure your arms come down after youve stood up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [make-sure, synonym, typo]
  - id: squat-011
    say: "Don't keep your arms raised when you finish, lower them after you stand up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [dont]
  - id: squat-012
    say: "lowr your arms aftr you stand up"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [typo]
  - id: squat-013
    say: "The squat itself was fine, but you need to lower your arms at the end."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [description-first]
  - id: squat-014
    say: "Finish the squat by putting your arms back down."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [names-task, synonym]
  - id: squat-015
    say: "Please lower your arms after standing up. Thank you."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [polite, multi-sentence]
  - id: squat-016
    say: "Your hands are still up! Bring them down after you stand."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [description-first, multi-sentence, synonym]
  - id: squat-017
    say: "Squat is missing a step: lower arms after stand up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [programmer-style, names-task]
  - id: squat-018
    say: "The robot raised its arms, squatted and stood up, but never lowered the arms. Add that at the end."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person, description-first, multi-sentence]
  - id: squat-019
    say: "Once your up again, put your arms back by your sides."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [synonym, typo]
  - id: squat-020
    say: "arms should go down after standing"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person, terse]
  - id: squat-021
    say: "Good squat, but why are your arms still up? Lower them when you stand up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [multi-sentence, question, description-first]
  - id: squat-022
    say: "It must lower the arms after it stand."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [non-native, third-person]
  - id: squat-023
    say: "After the standing up part, lower your arms as well."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [after, relative-clause]
  - id: squat-024
    say: "insert lower arms after standUp"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [programmer-style]
  - id: squat-025
    say: "That's wrong."
    expect: refuse
    alternatives: []
    tags: [refuse]
  - id: squat-026
    say: "You didnt lower your arms when you got back up"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [implied-fix, typo, description-first]
  - id: squat-027
    say: "First raise your arms, then crouch, then stand up and then lower your arms."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [first-then, restates-script]
  - id: squat-028
    say: "From now on, when you have stood up, take your arms down."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [from-now-on, synonym]
  - id: squat-029
    say: "It should have lowered its arms after it stood up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person, should-have]
  - id: squat-030
    say: "your arms are supposed to come down at the end of the squat"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [names-task, synonym]
  - id: squat-031
    say: "Stand up and then lower your arms, you forgot the last part."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [first-then]
  - id: squat-032
    say: "Lower you're arms after you stand up, they stayed up the whole time."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [typo]
  - id: squat-033
    say: "the arms stay up at the end, that is not correct. put them down after standing"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [non-native, description-first, multi-sentence]
  - id: squat-034
    say: "Please remember to relax your arms back down once you're standing straight."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [polite, synonym]
  - id: squat-035
    say: "When you come up from the squat, let your arms drop."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [names-task, synonym]
  - id: squat-036
    say: "Add lowering the arms after you stand back up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [programmer-style, after]
  - id: squat-037
    say: "Nao, you should lower your arms after you stand up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [vocative]
  - id: squat-038
    say: "after standup -> lower arms"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [terse, programmer-style]
  - id: squat-039
    say: "Arms were left raised after the squat. Lower them at the end next time."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [description-first, passive, multi-sentence, next-time]
  - id: squat-040
    say: "I want you to bring your arms back dwon after you get up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [synonym, typo]
  - id: squat-041
    say: "When it's done standing up, the robot should lower both arms."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [synonym, third-person]
  - id: squat-042
    say: "You need one more step: after standing, lower the arms."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [programmer-style]
  - id: squat-043
    say: "Why are your arms still in the air?? Put them down after you stand up"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [annoyed, question, multi-sentence, description-first]
  - id: squat-044
    say: "Dont forget to lower your arms once you stand up agian."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [dont, typo]
  - id: squat-045
    say: "It is missing lowering the arms at the end of the squat"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person, implied-fix]
  - id: squat-046
    say: "stand up, THEN put arms down"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [first-then, caps]
  - id: squat-047
    say: "Nope."
    expect: refuse
    alternatives: []
    tags: [refuse]
  - id: squat-048
    say: "U forgot 2 lower ur arms after standing up"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [implied-fix, text-speak, typo]
  - id: squat-049
    say: "The robot needs to lower its arms after standing up, otherwise it looks like it's surrendering lol"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person, chatty]
  - id: squat-050
    say: "Your arms should not stay up. Lower them after standing up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [dont, multi-sentence]
  - id: squat-051
    say: "Bring arms down at end"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [terse]
  - id: squat-052
    say: "Nao has to lower its arms after it straightens up."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [synonym, third-person]
  - id: squat-053
    say: "When doing squats, lower your arms after you rise."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [names-task, synonym]
  - id: squat-054
    say: "In the squat, after you stand, add a step where you lower your arms."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [names-task, relative-clause]
  - id: squat-055
    say: "Everything was right except the arms stayed up. After you stand up lower them."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [description-first, multi-sentence]
  - id: squat-056
    say: "Hey, the arms! Put them down when you're back up please"
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [phone, polite, multi-sentence]
  - id: squat-057
    say: "Once it stands up the robot has to put its arms down again."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [third-person]
  - id: squat-058
    say: "The last thing you do should be lowering your arms."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [synonym]
  - id: squat-059
    say: "Lower the arms after getting up insted of leaving them raised."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [instead-of, typo]
  - id: squat-060
    say: "You stood up with your arms still raised. They should have gone down."
    expect:
      - "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"
    alternatives: []
    tags: [implied-fix, description-first, multi-sentence]
