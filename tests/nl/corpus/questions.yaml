# Written by helper writer A (a helper that did not read the project's code); frozen test data, do not edit.
scenario: questions
robot: pr2
speaker: brad
before: []
items:
  - id: q-001
    say: "talk me thru how you pass me the knife"
    expect:
      - "describeAction(self,pass(self,brad,knife))"
    alternatives: []
    tags: [describe, typo]
  - id: q-002
    say: "What steps do you follow to pick up the mug?"
    expect:
      - "describeAction(self,pickUp(self,mug))"
    alternatives: []
    tags: [describe]
  - id: q-003
    robot: kinova
    say: "how do u set the table"
    expect:
      - "describeAction(self,setTable(self))"
    alternatives: []
    tags: [describe, text-speak]
  - id: q-004
    robot: nao
    say: "Describe how you do a squat."
    expect:
      - "describeAction(self,squat(self))"
    alternatives: []
    tags: [describe]
  - id: q-005
    robot: kinova
    say: "Can you explain to me how you clear the plate?"
    expect:
      - "describeAction(self,clearPlate(self))"
    alternatives: []
    tags: [describe, polite]
  - id: q-006
    before: ["Pick up the cup."]
    say: "Walk me through how you'd hand me the cup you're holding."
    expect:
      - "describeAction(self,handOver(self,brad,cup))"
    alternatives: []
    tags: [describe, relative-clause]
  - id: q-007
    robot: nao
    say: "Tell me what you do when you raise your arms."
    expect:
      - "describeAction(self,raise(self,arms))"
    alternatives: []
    tags: [describe]
  - id: q-008
    robot: nao
    say: "how do you stand up?"
    expect:
      - "describeAction(self,standUp(self))"
    alternatives: []
    tags: [describe]
  - id: q-009
    say: "Explain how you would put the cup on the plate"
    expect:
      - "describeAction(self,placeOn(self,cup,plate))"
    alternatives: []
    tags: [describe]
  - id: q-010
    say: "whats the procedure for passing me the spoon"
    expect:
      - "describeAction(self,pass(self,brad,spoon))"
    alternatives: []
    tags: [describe, typo, synonym]
  - id: q-011
    say: "Pas me the fork"
    expect:
      - "pass(self,brad,fork)"
    alternatives: []
    tags: [order, typo]
  - id: q-012
    say: "pick up the spoon please"
    expect:
      - "pickUp(self,spoon)"
    alternatives: []
    tags: [order, polite]
  - id: q-013
    say: "Would you please pass me the ball?"
    expect:
      - "pass(self,brad,ball)"
    alternatives: []
    tags: [order, polite, question-form]
  - id: q-014
    robot: nao
    say: "Do a squat!"
    expect:
      - "squat(self)"
    alternatives: []
    tags: [order]
  - id: q-015
    robot: kinova
    say: "set teh table"
    expect:
      - "setTable(self)"
    alternatives: []
    tags: [order, typo]
  - id: q-016
    robot: kinova
    say: "Clear the plate pls"
    expect:
      - "clearPlate(self)"
    alternatives: []
    tags: [order, text-speak]
  - id: q-017
    robot: nao
    say: "Raise your arms."
    expect:
      - "raise(self,arms)"
    alternatives: []
    tags: [order]
  - id: q-018
    robot: nao
    say: "crouch down"
    expect:
      - "crouch(self)"
    alternatives: []
    tags: [order]
  - id: q-019
    before: ["Pick up the knife."]
    say: "Now hand me the knife."
    expect:
      - "handOver(self,brad,knife)"
    alternatives: []
    tags: [order]
  - id: q-020
    say: "Put the mug on the plate."
    expect:
      - "placeOn(self,mug,plate)"
    alternatives: []
    tags: [order]
  - id: q-021
    robot: nao
    say: "lower ur arms"
    expect:
      - "lower(self,arms)"
    alternatives: []
    tags: [order, text-speak]
  - id: q-022
    say: "Do you know how to pass me a cup?"
    expect:
      - "knowsHow(self,pass(self,brad,cup))"
    alternatives: []
    tags: [knows-how]
  - id: q-023
    robot: nao
    say: "Are you able to do a squat?"
    expect:
      - "knowsHow(self,squat(self))"
    alternatives: []
    tags: [knows-how, synonym]
  - id: q-024
    robot: kinova
    say: "do you know how to set a table"
    expect:
      - "knowsHow(self,setTable(self))"
    alternatives: []
    tags: [knows-how]
  - id: q-025
    say: "Can you pick up a spoon?"
    expect:
      - "knowsHow(self,pickUp(self,spoon))"
    alternatives: []
    tags: [knows-how]
  - id: q-026
    say: "What can you do?"
    expect:
      - "listActions(self)"
    alternatives: []
    tags: [list]
  - id: q-027
    say: "wat r all the things u know how to do"
    expect:
      - "listActions(self)"
    alternatives: []
    tags: [list, text-speak, typo]
  - id: q-028
    before: ["Hand me the cup."]
    say: "Why did that fail?"
    expect:
      - "explainFailure(self)"
    alternatives: []
    tags: [explain-failure]
  - id: q-029
    before: ["Hand me the mug."]
    say: "what went wrong there?"
    expect:
      - "explainFailure(self)"
    alternatives: []
    tags: [explain-failure]
  - id: q-030
    before: ["Pass me the knife.", "Move the knife toward me instead of forward."]
    say: "Undo that."
    expect:
      - "undo(self)"
    alternatives: []
    tags: [undo]
  - id: q-031
    robot: nao
    before: ["Do a squat.", "Lower your arms after you stand up."]
    say: "actually forget that last change you made"
    expect:
      - "undo(self)"
    alternatives: []
    tags: [undo, synonym, chatty]
  - id: q-032
    say: "Stop!"
    expect:
      - "cancel(self)"
    alternatives: []
    tags: [cancel]
  - id: q-033
    before: ["Pass me the ball."]
    say: "wait wait stop what you're doing"
    expect:
      - "cancel(self)"
    alternatives: []
    tags: [cancel, chatty]
  - id: q-034
    say: "Hello robot"
    expect:
      - "greet(self)"
    alternatives: []
    tags: [greet]
  - id: q-035
    say: "thank u so much"
    expect:
      - "thank(self)"
    alternatives: []
    tags: [thank, text-speak]
  - id: q-036
    say: "Are you holding the knife?"
    expect:
      - "queryState(self,holding(self,knife))"
    alternatives: []
    tags: [query-state]
  - id: q-037
    say: "r u holding the fork"
    expect:
      - "queryState(self,holding(self,fork))"
    alternatives: []
    tags: [query-state, text-speak]
  - id: q-038
    say: "What are you holding?"
    expect:
      - "queryState(self,holding(self,?x))"
    alternatives: []
    tags: [query-state, wh]
  - id: q-039
    say: "what's in your hand right now"
    expect:
      - "queryState(self,holding(self,?x))"
    alternatives: []
    tags: [query-state, wh, synonym]
  - id: q-040
    say: "Where is the knife?"
    expect:
      - "whereIs(self,knife)"
    alternatives: []
    tags: [where]
  - id: q-041
    robot: nao
    say: "I'll teach you how to wave."
    expect:
      - "beginLearning(self,wave(self))"
    alternatives: []
    tags: [teach-begin]
  - id: q-042
    robot: nao
    say: "Let me show you how to nod"
    expect:
      - "beginLearning(self,nod(self))"
    alternatives: []
    tags: [teach-begin, synonym]
  - id: q-043
    robot: nao
    say: "Im going to teach you to bow."
    expect:
      - "beginLearning(self,bow(self))"
    alternatives: []
    tags: [teach-begin, typo]
  - id: q-044
    robot: nao
    say: "ok robot, here's how you stretch"
    expect:
      - "beginLearning(self,stretch(self))"
    alternatives: []
    tags: [teach-begin, chatty]
  - id: q-045
    robot: nao
    say: "That's how you wave."
    expect:
      - "endLearning(self,wave(self))"
    alternatives: []
    tags: [teach-end]
  - id: q-046
    robot: nao
    say: "and thats how u nod"
    expect:
      - "endLearning(self,nod(self))"
    alternatives: []
    tags: [teach-end, text-speak, typo]
  - id: q-047
    robot: nao
    say: "Done. That is how you bow."
    expect:
      - "endLearning(self,bow(self))"
    alternatives: []
    tags: [teach-end, multi-sentence]
  - id: q-048
    robot: nao
    say: "ok that's it, now you know how to stretch"
    expect:
      - "endLearning(self,stretch(self))"
    alternatives: []
    tags: [teach-end, chatty]
  - id: q-049
    robot: nao
    say: "Bending is like squatting."
    expect:
      - "likeAction(self,bend(self),squat(self))"
    alternatives: []
    tags: [like]
  - id: q-050
    robot: nao
    say: "ducking is kinda like crouching"
    expect:
      - "likeAction(self,duck(self),crouch(self))"
    alternatives: []
    tags: [like, text-speak]
  - id: q-051
    say: "Lifting the ball is the same as picking up the ball."
    expect:
      - "likeAction(self,lift(self,ball),pickUp(self,ball))"
    alternatives: []
    tags: [like, synonym]
  - id: q-052
    robot: nao
    say: "Bending is like squatting, just without standing up."
    expect:
      - "modifyAction(bend(self),squat(self),remove(standUp(self)),step())"
    alternatives: []
    tags: [like-with-difference]
  - id: q-053
    robot: nao
    say: "To kneel is like to squat but you dont stand up at the end"
    expect:
      - "modifyAction(kneel(self),squat(self),remove(standUp(self)),step())"
    alternatives: []
    tags: [like-with-difference, typo, non-native]
  - id: q-054
    say: "Showing me the knife is like passing me the knife without releasing it."
    expect:
      - "modifyAction(show(self,brad,knife),pass(self,brad,knife),remove(releaseObj(self,knife)),step())"
    alternatives: []
    tags: [like-with-difference]
  - id: q-055
    robot: nao
    say: "Sitting is just like a squat, except you don't stand back up."
    expect:
      - "modifyAction(sit(self),squat(self),remove(standUp(self)),step())"
    alternatives: []
    tags: [like-with-difference, chatty]
  - id: q-056
    say: "Offering me the mug is like passing it to me, only you don't let go of it."
    expect:
      - "modifyAction(offer(self,brad,mug),pass(self,brad,mug),remove(releaseObj(self,mug)),step())"
    alternatives: []
    tags: [like-with-difference, synonym]
  - id: q-057
    say: "grabbing the cup is like picking it up but without lifting it"
    expect:
      - "modifyAction(grab(self,cup),pickUp(self,cup),remove(moveObj(self,cup,up)),step())"
    alternatives: []
    tags: [like-with-difference, synonym]
  - id: q-058
    robot: nao
    say: "Stretching is like a squat but leave out the crouch."
    expect:
      - "modifyAction(stretch(self),squat(self),remove(crouch(self)),step())"
    alternatives: []
    tags: [like-with-difference, synonym]
  - id: q-059
    robot: nao
    say: "I want to teach you something new, it's called dancing."
    expect:
      - "beginLearning(self,dance(self))"
    alternatives: []
    tags: [teach-begin, multi-sentence, chatty]
  - id: q-060
    robot: nao
    say: "ok you've got it, thats the whole dance"
    expect:
      - "endLearning(self,dance(self))"
    alternatives: []
    tags: [teach-end, typo, chatty]
