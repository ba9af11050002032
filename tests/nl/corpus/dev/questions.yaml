# Written by writer B (a helper who did not read the project's code): development corpus, frozen - do not edit.
scenario: questions
robot: pr2
speaker: brad
before: []
items:
  - id: questions-001
    say: "talk me thru how u pass the knife"
    expect:
      - "describeAction(self,pass(self,brad,knife))"
    alternatives: []
    tags: [describe, textspeak]
  - id: questions-002
    say: "What steps do you go through to pick up the mug?"
    expect:
      - "describeAction(self,pickUp(self,mug))"
    alternatives: []
    tags: [describe]
  - id: questions-003
    robot: nao
    say: "Describe how you do a squat."
    expect:
      - "describeAction(self,squat(self))"
    alternatives: []
    tags: [describe]
  - id: questions-004
    robot: kinova
    say: "how do u set teh table?"
    expect:
      - "describeAction(self,setTable(self))"
    alternatives: []
    tags: [describe, typo, textspeak]
  - id: questions-005
    robot: kinova
    say: "Explain to me how you clear the plate."
    expect:
      - "describeAction(self,clearPlate(self))"
    alternatives: []
    tags: [describe]
  - id: questions-006
    say: "Walk me through handing over the cup you're holding."
    expect:
      - "describeAction(self,handOver(self,brad,cup))"
    alternatives: []
    tags: [describe, synonym]
  - id: questions-007
    robot: nao
    say: "How do you raise your arms?"
    expect:
      - "describeAction(self,raise(self,arms))"
    alternatives: []
    tags: [describe]
  - id: questions-008
    robot: nao
    say: "tell me what u do to stand up"
    expect:
      - "describeAction(self,standUp(self))"
    alternatives: []
    tags: [describe, textspeak]
  - id: questions-009
    say: "How would you go about putting the cup on the plate?"
    expect:
      - "describeAction(self,placeOn(self,cup,plate))"
    alternatives: []
    tags: [describe]
  - id: questions-010
    robot: nao
    say: "Could you tell me the steps for lowering your arms?"
    expect:
      - "describeAction(self,lower(self,arms))"
    alternatives: []
    tags: [describe, polite]
  - id: questions-011
    robot: nao
    say: "what does crouching involve for you"
    expect:
      - "describeAction(self,crouch(self))"
    alternatives: []
    tags: [describe, odd-phrasing]
  - id: questions-012
    say: "Pass me the fork."
    expect:
      - "pass(self,brad,fork)"
    alternatives: []
    tags: [order]
  - id: questions-013
    say: "pick up teh spoon pls"
    expect:
      - "pickUp(self,spoon)"
    alternatives: []
    tags: [order, typo, textspeak]
  - id: questions-014
    robot: nao
    say: "Do a squat"
    expect:
      - "squat(self)"
    alternatives: []
    tags: [order, terse]
  - id: questions-015
    robot: nao
    say: "Crouch down."
    expect:
      - "crouch(self)"
    alternatives: []
    tags: [order]
  - id: questions-016
    robot: nao
    say: "Put your arms up!"
    expect:
      - "raise(self,arms)"
    alternatives: []
    tags: [order, synonym]
  - id: questions-017
    before: ["Pick up the cup."]
    say: "Give me the cup you're holding."
    expect:
      - "handOver(self,brad,cup)"
    alternatives: []
    tags: [order]
  - id: questions-018
    say: "Put the ball on the plate."
    expect:
      - "placeOn(self,ball,plate)"
    alternatives: []
    tags: [order]
  - id: questions-019
    robot: kinova
    say: "Set the table please."
    expect:
      - "setTable(self)"
    alternatives: []
    tags: [order, polite]
  - id: questions-020
    robot: kinova
    say: "clear the plate now"
    expect:
      - "clearPlate(self)"
    alternatives: []
    tags: [order, terse]
  - id: questions-021
    robot: kinova
    say: "Do you know how to set the table?"
    expect:
      - "knowsHow(self,setTable(self))"
    alternatives: []
    tags: [knows-how]
  - id: questions-022
    say: "r u able to pass me the cup?"
    expect:
      - "knowsHow(self,pass(self,brad,cup))"
    alternatives: []
    tags: [knows-how, textspeak]
  - id: questions-023
    say: "Is picking up the knife something you know how to do?"
    expect:
      - "knowsHow(self,pickUp(self,knife))"
    alternatives: []
    tags: [knows-how, odd-phrasing]
  - id: questions-024
    say: "What can you do?"
    expect:
      - "listActions(self)"
    alternatives: []
    tags: [list]
  - id: questions-025
    say: "wat skills do u have"
    expect:
      - "listActions(self)"
    alternatives: []
    tags: [list, typo, textspeak]
  - id: questions-026
    before: ["Hand me the knife."]
    say: "Why did that fail?"
    expect:
      - "explainFailure(self)"
    alternatives: []
    tags: [explain-failure]
  - id: questions-027
    before: ["Hand me the knife."]
    say: "What went wrong there?"
    expect:
      - "explainFailure(self)"
    alternatives: []
    tags: [explain-failure]
  - id: questions-028
    before: ["Pass me the knife.", "Next time move the knife toward me instead of forward."]
    say: "Undo that."
    expect:
      - "undo(self)"
    alternatives: []
    tags: [undo, terse]
  - id: questions-029
    before: ["Pass me the knife.", "Next time move the knife toward me instead of forward."]
    say: "Take back the last change you made."
    expect:
      - "undo(self)"
    alternatives: []
    tags: [undo, synonym]
  - id: questions-030
    say: "Stop!"
    expect:
      - "cancel(self)"
    alternatives: []
    tags: [cancel, terse]
  - id: questions-031
    say: "nvm, cancel that"
    expect:
      - "cancel(self)"
    alternatives: []
    tags: [cancel, textspeak]
  - id: questions-032
    say: "Hi there robot"
    expect:
      - "greet(self)"
    alternatives: []
    tags: [greet]
  - id: questions-033
    say: "Thanks, that's great."
    expect:
      - "thank(self)"
    alternatives: []
    tags: [thank]
  - id: questions-034
    say: "thx"
    expect:
      - "thank(self)"
    alternatives: []
    tags: [thank, textspeak, terse]
  - id: questions-035
    say: "Are you holding the knife?"
    expect:
      - "queryState(self,holding(self,knife))"
    alternatives: []
    tags: [query-state]
  - id: questions-036
    say: "Do you have the mug in your hand right now?"
    expect:
      - "queryState(self,holding(self,mug))"
    alternatives: []
    tags: [query-state, synonym]
  - id: questions-037
    say: "What are you holding?"
    expect:
      - "queryState(self,holding(self,?x))"
    alternatives: []
    tags: [query-state]
  - id: questions-038
    say: "whats in ur gripper"
    expect:
      - "queryState(self,holding(self,?x))"
    alternatives: []
    tags: [query-state, textspeak, synonym]
  - id: questions-039
    say: "Where is the knife?"
    expect:
      - "whereIs(self,knife)"
    alternatives: []
    tags: [where-is]
  - id: questions-040
    say: "where did the spoon go"
    expect:
      - "whereIs(self,spoon)"
    alternatives: []
    tags: [where-is]
  - id: questions-041
    robot: nao
    say: "I'm going to teach you how to wave."
    expect:
      - "beginLearning(self,wave(self))"
    alternatives: []
    tags: [teaching, begin]
  - id: questions-042
    robot: nao
    say: "Let me teach u to nod"
    expect:
      - "beginLearning(self,nod(self))"
    alternatives: []
    tags: [teaching, begin, textspeak]
  - id: questions-043
    robot: nao
    say: "I'll show you how to bow now."
    expect:
      - "beginLearning(self,bow(self))"
    alternatives: []
    tags: [teaching, begin]
  - id: questions-044
    robot: nao
    say: "I want to teach you a new thing called jump"
    expect:
      - "beginLearning(self,jump(self))"
    alternatives: []
    tags: [teaching, begin]
  - id: questions-045
    robot: nao
    say: "Now im gonna show u how to dance"
    expect:
      - "beginLearning(self,dance(self))"
    alternatives: []
    tags: [teaching, begin, textspeak]
  - id: questions-046
    robot: nao
    before: ["I'm going to teach you how to wave.", "Raise your right arm.", "Lower your right arm."]
    say: "That's how you wave."
    expect:
      - "endLearning(self,wave(self))"
    alternatives: []
    tags: [teaching, end]
  - id: questions-047
    robot: nao
    before: ["Let me teach you to nod.", "Look down.", "Look up."]
    say: "ok thats nodding, done"
    expect:
      - "endLearning(self,nod(self))"
    alternatives: []
    tags: [teaching, end, textspeak]
  - id: questions-048
    robot: nao
    before: ["I'll show you how to bow.", "Crouch.", "Stand up."]
    say: "And that is how you bow."
    expect:
      - "endLearning(self,bow(self))"
    alternatives: []
    tags: [teaching, end]
  - id: questions-049
    robot: nao
    before: ["I'm going to show you how to dance.", "Raise your arms.", "Crouch.", "Stand up.", "Lower your arms."]
    say: "that's it, that's dancing"
    expect:
      - "endLearning(self,dance(self))"
    alternatives: []
    tags: [teaching, end, informal]
  - id: questions-050
    robot: nao
    say: "Bending is like squatting."
    expect:
      - "likeAction(self,bend(self),squat(self))"
    alternatives: []
    tags: [teaching, like]
  - id: questions-051
    robot: nao
    say: "To duck is the same as to crouch."
    expect:
      - "likeAction(self,duck(self),crouch(self))"
    alternatives: []
    tags: [teaching, like, non-native]
  - id: questions-052
    robot: nao
    say: "Bowing is similar to crouching."
    expect:
      - "likeAction(self,bow(self),crouch(self))"
    alternatives: []
    tags: [teaching, like]
  - id: questions-053
    say: "Lifting the cup is just like picking it up."
    expect:
      - "likeAction(self,lift(self,cup),pickUp(self,cup))"
    alternatives: []
    tags: [teaching, like]
  - id: questions-054
    robot: nao
    say: "bending is like a squat but without standing back up"
    expect:
      - "modifyAction(bend(self),squat(self),remove(standUp(self)),step())"
    alternatives: []
    tags: [teaching, like-with-difference]
  - id: questions-055
    robot: nao
    say: "Kneeling is basically squatting minus the standing up part."
    expect:
      - "modifyAction(kneel(self),squat(self),remove(standUp(self)),step())"
    alternatives: []
    tags: [teaching, like-with-difference, informal]
  - id: questions-056
    robot: nao
    say: "Stretching is like a squat without the crouch."
    expect:
      - "modifyAction(stretch(self),squat(self),remove(crouch(self)),step())"
    alternatives: []
    tags: [teaching, like-with-difference]
  - id: questions-057
    say: "Showing me the knife is like passing me the knife, except you don't let go of it."
    expect:
      - "modifyAction(show(self,brad,knife),pass(self,brad,knife),remove(releaseObj(self,knife)),step())"
    alternatives: []
    tags: [teaching, like-with-difference, synonym]
  - id: questions-058
    say: "offering me the mug is the same as passing it but u keep holding it"
    expect:
      - "modifyAction(offer(self,brad,mug),pass(self,brad,mug),remove(releaseObj(self,mug)),step())"
    alternatives: []
    tags: [teaching, like-with-difference, textspeak]
  - id: questions-059
    robot: nao
    say: "Exercising is like squatting but you lower your arms at the end."
    expect:
      - "modifyAction(exercise(self),squat(self),insert(lower(self,arms)),step())"
    alternatives: []
    tags: [teaching, like-with-difference, insert]
  - id: questions-060
    robot: nao
    before: ["I want to teach you a new thing called jump.", "Crouch.", "Stand up.", "Raise your arms."]
    say: "ok im done, that was jumping"
    expect:
      - "endLearning(self,jump(self))"
    alternatives: []
    tags: [teaching, end, textspeak]
