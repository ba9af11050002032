# Written by helper C (a writer blind to the project's code) as a second development set; frozen test data: do not edit.
scenario: questions
robot: pr2
speaker: brad
before: []
items:
  - id: q-001
    say: "How do you pass me the mug?"
    expect:
      - "describeAction(self,pass(self,brad,mug))"
    alternatives: []
    tags: [describe]
  - id: q-002
    say: "Which steps do you go through to pick up the ball?"
    expect:
      - "describeAction(self,pickUp(self,ball))"
    alternatives: []
    tags: [describe]
  - id: q-003
    say: "describe how u pass the knife"
    expect:
      - "describeAction(self,pass(self,brad,knife))"
    alternatives: []
    tags: [describe, text-speak]
  - id: q-004
    say: "Could you explain what you do when you pick up a cup?"
    expect:
      - "describeAction(self,pickUp(self,cup))"
    alternatives: []
    tags: [describe, polite]
  - id: q-005
    robot: nao
    say: "Tell me how you do a squat."
    expect:
      - "describeAction(self,squat(self))"
    alternatives: []
    tags: [describe]
  - id: q-006
    robot: kinova
    say: "Walk me through setting the table, step by step."
    expect:
      - "describeAction(self,setTable(self))"
    alternatives: []
    tags: [describe]
  - id: q-007
    robot: kinova
    say: "what r the steps for clearing the plate"
    expect:
      - "describeAction(self,clearPlate(self))"
    alternatives: []
    tags: [describe, text-speak]
  - id: q-008
    robot: nao
    say: "How exactly do you raise your arms?"
    expect:
      - "describeAction(self,raise(self,arms))"
    alternatives: []
    tags: [describe]
  - id: q-009
    robot: nao
    say: "explain standing up to me"
    expect:
      - "describeAction(self,standUp(self))"
    alternatives: []
    tags: [describe]
  - id: q-010
    say: "What's your procedure for putting the mug on the plate?"
    expect:
      - "describeAction(self,placeOn(self,mug,plate))"
    alternatives: []
    tags: [describe, technical]
  - id: q-011
    say: "Describe how you would hand me the spoon if you were already holding it."
    expect:
      - "describeAction(self,handOver(self,brad,spoon))"
    alternatives: []
    tags: [describe]
  - id: q-012
    say: "pass me teh spoon pls"
    expect:
      - "pass(self,brad,spoon)"
    alternatives: []
    tags: [order, typo, text-speak]
  - id: q-013
    say: "Could you give me the mug, please?"
    expect:
      - "pass(self,brad,mug)"
    alternatives: []
    tags: [order, polite]
  - id: q-014
    say: "Pick up the ball."
    expect:
      - "pickUp(self,ball)"
    alternatives: []
    tags: [order]
  - id: q-015
    say: "grab the cup"
    expect:
      - "pickUp(self,cup)"
    alternatives: []
    tags: [order, synonym]
  - id: q-016
    robot: nao
    say: "Do a squat please."
    expect:
      - "squat(self)"
    alternatives: []
    tags: [order]
  - id: q-017
    robot: kinova
    say: "Would you set the table for me?"
    expect:
      - "setTable(self)"
    alternatives: []
    tags: [order, polite]
  - id: q-018
    robot: nao
    say: "raise ur arms"
    expect:
      - "raise(self,arms)"
    alternatives: []
    tags: [order, text-speak]
  - id: q-019
    robot: nao
    say: "Put your arms down."
    expect:
      - "lower(self,arms)"
    alternatives: []
    tags: [order, synonym]
  - id: q-020
    say: "Put the cup on the plate."
    expect:
      - "placeOn(self,cup,plate)"
    alternatives: []
    tags: [order]
  - id: q-021
    before: ["Pick up the knife."]
    say: "Now hand it to me."
    expect:
      - "handOver(self,brad,knife)"
    alternatives: []
    tags: [order, pronoun]
  - id: q-022
    say: "Do you know how to pass a knife?"
    expect:
      - "knowsHow(self,pass(self,brad,knife))"
    alternatives: []
    tags: [knows-how]
  - id: q-023
    say: "Can you pick up the spoon?"
    expect:
      - "knowsHow(self,pickUp(self,spoon))"
    alternatives: []
    tags: [knows-how]
  - id: q-024
    robot: nao
    say: "r u able to crouch"
    expect:
      - "knowsHow(self,crouch(self))"
    alternatives: []
    tags: [knows-how, text-speak]
  - id: q-025
    say: "what r ur skills?"
    expect:
      - "listActions(self)"
    alternatives: []
    tags: [list, text-speak]
  - id: q-026
    say: "Which actions do you know how to perform?"
    expect:
      - "listActions(self)"
    alternatives: []
    tags: [list, formal]
  - id: q-027
    before: ["Pass me the ball."]
    say: "Why didn't that work?"
    expect:
      - "explainFailure(self)"
    alternatives: []
    tags: [explain]
  - id: q-028
    before: ["Pass me the cup."]
    say: "what went wrong there"
    expect:
      - "explainFailure(self)"
    alternatives: []
    tags: [explain]
  - id: q-029
    before: ["When you pass me the knife, move it toward me instead of forward."]
    say: "Undo that last change."
    expect:
      - "undo(self)"
    alternatives: []
    tags: [undo]
  - id: q-030
    robot: nao
    before: ["When you do a squat, lower your arms after you stand up."]
    say: "scratch that, put it back the way it was"
    expect:
      - "undo(self)"
    alternatives: []
    tags: [undo, synonym]
  - id: q-031
    before: ["Pass me the knife."]
    say: "stop stop stop"
    expect:
      - "cancel(self)"
    alternatives: []
    tags: [cancel]
  - id: q-032
    robot: kinova
    before: ["Set the table."]
    say: "Never mind, cancel that."
    expect:
      - "cancel(self)"
    alternatives: []
    tags: [cancel]
  - id: q-033
    say: "Hi robot!"
    expect:
      - "greet(self)"
    alternatives: []
    tags: [greet]
  - id: q-034
    say: "good morning"
    expect:
      - "greet(self)"
    alternatives: []
    tags: [greet]
  - id: q-035
    say: "Thanks, that's great."
    expect:
      - "thank(self)"
    alternatives: []
    tags: [thank]
  - id: q-036
    say: "thx"
    expect:
      - "thank(self)"
    alternatives: []
    tags: [thank, text-speak]
  - id: q-037
    say: "Are you holding the knife?"
    expect:
      - "queryState(self,holding(self,knife))"
    alternatives: []
    tags: [query]
  - id: q-038
    say: "do u have the mug in your hand"
    expect:
      - "queryState(self,holding(self,mug))"
    alternatives: []
    tags: [query, text-speak]
  - id: q-039
    say: "What's in your gripper right now?"
    expect:
      - "queryState(self,holding(self,?x))"
    alternatives: []
    tags: [query, technical]
  - id: q-040
    say: "wheres the spoon"
    expect:
      - "whereIs(self,spoon)"
    alternatives: []
    tags: [where, typo]
  - id: q-041
    robot: nao
    say: "I'm going to teach you how to wave."
    expect:
      - "beginLearning(self,wave(self))"
    alternatives: []
    tags: [teach-begin]
  - id: q-042
    robot: nao
    before: ["I'm going to teach you how to wave.", "Raise your arms.", "Lower your arms."]
    say: "That's how you wave."
    expect:
      - "endLearning(self,wave(self))"
    alternatives: []
    tags: [teach-end]
  - id: q-043
    robot: nao
    say: "let me show u how to nod"
    expect:
      - "beginLearning(self,nod(self))"
    alternatives: []
    tags: [teach-begin, text-speak]
  - id: q-044
    robot: nao
    before: ["let me show you how to nod", "Lower your head.", "Raise your head."]
    say: "ok thats it, thats nodding"
    expect:
      - "endLearning(self,nod(self))"
    alternatives: []
    tags: [teach-end, typo]
  - id: q-045
    robot: nao
    say: "I will now teach you to bow."
    expect:
      - "beginLearning(self,bow(self))"
    alternatives: []
    tags: [teach-begin, formal]
  - id: q-046
    robot: nao
    before: ["I will now teach you to bow.", "Crouch.", "Stand up."]
    say: "And that is all there is to bowing."
    expect:
      - "endLearning(self,bow(self))"
    alternatives: []
    tags: [teach-end]
  - id: q-047
    robot: nao
    say: "Bending is like squatting."
    expect:
      - "likeAction(self,bend(self),squat(self))"
    alternatives: []
    tags: [like]
  - id: q-048
    robot: nao
    say: "kneeling is pretty much the same as a squat"
    expect:
      - "likeAction(self,kneel(self),squat(self))"
    alternatives: []
    tags: [like, synonym]
  - id: q-049
    robot: nao
    say: "Bending is like squatting, only you don't stand back up."
    expect:
      - "modifyAction(bend(self),squat(self),remove(standUp(self)),step())"
    alternatives: []
    tags: [like-with-difference]
  - id: q-050
    robot: nao
    say: "A bow is like a squat but without raising your arms."
    expect:
      - "modifyAction(bow(self),squat(self),remove(raise(self,arms)),step())"
    alternatives: []
    tags: [like-with-difference]
  - id: q-051
    robot: nao
    say: "Stretching is like squatting, except you lower your arms at the end."
    expect:
      - "modifyAction(stretch(self),squat(self),insert(lower(self,arms)),step())"
    alternatives: []
    tags: [like-with-difference]
  - id: q-052
    say: "Showing me the knife is like passing it to me, but don't let go of it."
    expect:
      - "modifyAction(show(self,brad,knife),pass(self,brad,knife),remove(releaseObj(self,knife)),step())"
    alternatives: []
    tags: [like-with-difference, dont]
  - id: q-053
    say: "Lifting the ball is the same as picking it up."
    expect:
      - "likeAction(self,lift(self,ball),pickUp(self,ball))"
    alternatives: []
    tags: [like]
  - id: q-054
    robot: nao
    say: "Teaching time: I'll show you how to clap."
    expect:
      - "beginLearning(self,clap(self))"
    alternatives: []
    tags: [teach-begin]
  - id: q-055
    robot: nao
    before: ["Teaching time: I'll show you how to clap.", "Raise your arms.", "Lower your arms."]
    say: "done, that was clapping"
    expect:
      - "endLearning(self,clap(self))"
    alternatives: []
    tags: [teach-end]
  - id: q-056
    robot: nao
    say: "A curtsy is basically a squat without raising the arms."
    expect:
      - "modifyAction(curtsy(self),squat(self),remove(raise(self,arms)),step())"
    alternatives: []
    tags: [like-with-difference]
  - id: q-057
    robot: nao
    say: "I want to teach you to stretch, ok?"
    expect:
      - "beginLearning(self,stretch(self))"
    alternatives: []
    tags: [teach-begin]
  - id: q-058
    robot: nao
    say: "Ducking is like squatting but you keep your arms down, no raising them."
    expect:
      - "modifyAction(duck(self),squat(self),remove(raise(self,arms)),step())"
    alternatives: []
    tags: [like-with-difference]
  - id: q-059
    say: "Presenting the cup is like passing it, except you keep holding it."
    expect:
      - "modifyAction(present(self,brad,cup),pass(self,brad,cup),remove(releaseObj(self,cup)),step())"
    alternatives: []
    tags: [like-with-difference]
  - id: q-060
    robot: nao
    say: "sitting down is kinda like a squat, just without the standing up part"
    expect:
      - "modifyAction(sit(self),squat(self),remove(standUp(self)),step())"
    alternatives: []
    tags: [like-with-difference, relative-clause]
