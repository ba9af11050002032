# Written by helper writer A (a helper that did not read the project's code); frozen test data, do not edit.
scenario: knife
robot: pr2
speaker: brad
before: ["Pass me the knife."]
items:
  - id: knife-001
    say: "You pushed the knife away from me and I couldn't reach it. Move it toward me next time."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [description-first, multi-sentence, next-time]
  - id: knife-002
    say: "move the knife towards me not forward"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [lowercase, synonym]
  - id: knife-003
    say: "Instead of moving the knife forward, move it toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [instead-of]
  - id: knife-004
    say: "pls bring the knife to me, not straight ahead lol i cant reach that far"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [typo, phone, synonym]
  - id: knife-005
    say: "The robot should move the knife towards Brad rather than forwards."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, rather-than, person-by-name]
  - id: knife-006
    say: "When you pass me the knife, replace moving it forward with moving it toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [names-task]
  - id: knife-007
    say: "I'm standing next to you, on your right. Hand it over to me, don't just push it out in front of you."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [description-first, multi-sentence, dont, synonym]
  - id: knife-008
    say: "It put the knife too far away from me. It needs to move it in my direction."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, description-first, multi-sentence, synonym]
  - id: knife-009
    say: "Hey, the knife ended up way out of my reach. Could you move it toward me instead of forward from now on?"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [polite, description-first, multi-sentence, from-now-on, instead-of]
  - id: knife-010
    say: "you shoud have moved it twoards me"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [typo, you-should-have]
  - id: knife-011
    say: "Dont move the knife foward, move it toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [typo, dont]
  - id: knife-012
    say: "Please, when you give me a knife, move it in my direction and not forward. Thank you!"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [polite, names-task, multi-sentence, synonym]
  - id: knife-013
    say: "Brad is standing to your right, not in front of you. Move the knife toward Brad."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [description-first, multi-sentence, person-by-name]
  - id: knife-014
    say: "The part where you move the knife forward, change it so you move it toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [relative-clause]
  - id: knife-015
    say: "Move knife toward person, not forwad."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [terse, typo]
  - id: knife-016
    say: "i couldnt reach it!! bring it closer to me"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [typo, annoyed, description-first]
  - id: knife-017
    say: "Robot should pass the knife to the human who asked for it, by moving it toward him instead of forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, instead-of, relative-clause]
  - id: knife-018
    say: "First lift the knife up like you did, then move it toward me rather than forward, then let go."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [first-then, rather-than]
  - id: knife-019
    say: "That was wrong."
    expect: refuse
    alternatives: []
    tags: [refuse]
  - id: knife-020
    say: "The knife was dropped too far forward. Next time carry it over to me before you release it."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives:
      - ["modifyAction(pass(self,brad,knife),insert(moveObj(self,knife,toward(brad))),step(before(releaseObj(self,knife))))"]
    tags: [description-first, multi-sentence, next-time, before-you, synonym]
  - id: knife-021
    say: "Move the knife in my direction, I am beside you not infront."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [non-native, typo]
  - id: knife-022
    say: "u moved it forward, move it to me instead"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [typo, text-speak, description-first]
  - id: knife-023
    say: "When handing over the knife it should go toward the person receiving it, not forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, names-task, synonym]
  - id: knife-024
    say: "Rather than sliding the knife forward, slide it over to me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [rather-than, synonym]
  - id: knife-025
    say: "I'm to your right. Next time turn toward me and move the knife to me instead of forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [multi-sentence, next-time, instead-of]
  - id: knife-026
    say: "The knife went away from me. Move it torward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [description-first, multi-sentence, typo]
  - id: knife-027
    say: "Please move the knife closer to me next time instead of forward, I can't grab it from there."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [polite, next-time, instead-of]
  - id: knife-028
    say: "wrong direction. towards me pls"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [terse, phone, multi-sentence]
  - id: knife-029
    say: "It moved the knife forward when it should have moved it toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, should-have, description-first]
  - id: knife-030
    say: "Change the forward move to a move toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [synonym]
  - id: knife-031
    say: "Make sure you move the knife toward me when you pass it, not forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [make-sure, names-task]
  - id: knife-032
    say: "The robot doesnt know where i am. it has to move the knife towards me and not forwards"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, typo, multi-sentence, description-first]
  - id: knife-033
    say: "Bring the knife towards me insted of away from me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [instead-of, synonym, typo]
  - id: knife-034
    say: "Knife should be moved towards Brad."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, passive, person-by-name, terse]
  - id: knife-035
    say: "Good job picking it up, but then you need to move it toward me, not forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [description-first, polite]
  - id: knife-036
    say: "After lifting the knife, move it toward me instead of moving it forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [after, instead-of]
  - id: knife-037
    say: "Why did you push it away from me? I'm right here next to you."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [multi-sentence, question, annoyed, implied-fix, description-first]
  - id: knife-038
    say: "Hmm, no. I'm over here! Bring the knife this way."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [multi-sentence, deictic, synonym]
  - id: knife-039
    say: "moove the knif toward me"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [typo]
  - id: knife-040
    say: "In the pass action, replace 'move the knife forward' with 'move the knife toward me'."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [programmer-style, names-task]
  - id: knife-041
    say: "Hand the knife to me directly instead of pushing it forward on the table."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [instead-of, synonym]
  - id: knife-042
    say: "The robot dropped the knife out of my reach, it should carry it to me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, description-first, synonym]
  - id: knife-043
    say: "Next time you pass me something, move it toward me, not forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [next-time, names-task, generalizing]
  - id: knife-044
    say: "Do not move forward the knife. Move toward me, I am on your right side."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [non-native, dont, multi-sentence]
  - id: knife-045
    say: "Not like that, do it better next time."
    expect: refuse
    alternatives: []
    tags: [refuse]
  - id: knife-046
    say: "The knife should come to me, you put it to far. move towards me instead"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, typo, multi-sentence, description-first]
  - id: knife-047
    say: "Instead of forward, toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [instead-of, elliptical]
  - id: knife-048
    say: "you put it down way over there where i cant reach it"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [synonym, deictic, implied-fix, description-first, typo]
  - id: knife-049
    say: "When you hand me the knife, move it toward me. Don't move it forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [names-task, multi-sentence, dont]
  - id: knife-050
    say: "Excuse me robot, I would appreciate it if you moved the knife toward me rather than forward next time."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [polite, rather-than, next-time]
  - id: knife-051
    say: "It should reach out towards me with the knife, not straight ahead"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, synonym]
  - id: knife-052
    say: "The forward movement is the problem. Change it to toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [description-first, multi-sentence]
  - id: knife-053
    say: "towrd me not forward!!!"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [annoyed, typo, elliptical]
  - id: knife-054
    say: "I was not in front of you, I was at your side. So move the knife to my side."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [non-native, description-first, multi-sentence]
  - id: knife-055
    say: "Step 4 is wrong: move the knife toward me instead of forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [programmer-style, instead-of]
  - id: knife-056
    say: "You pushed the knife forward and it landed where I couldn't reach it."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [implied-fix, description-first]
  - id: knife-057
    say: "from now on move the knife toward the person your passing it to instead of forward"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [from-now-on, typo, relative-clause, instead-of]
  - id: knife-058
    say: "Plz move it to me, not 4ward"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [typo, text-speak]
  - id: knife-059
    say: "It kept going forward and let go of the knife in the middle of the table. The knife has to go to me, I'm on its right."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, description-first, multi-sentence]
  - id: knife-060
    say: "I couldn't take the knife because you moved it forward instead of toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [implied-fix, description-first, instead-of]
