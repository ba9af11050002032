# Written by helper C (a writer blind to the project's code) as a second development set; frozen test data: do not edit.
scenario: knife
robot: pr2
speaker: brad
before: ["Pass me the knife."]
items:
  - id: knife-001
    say: "When you pass me the knife, move it toward me instead of forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [names-task, instead-of]
  - id: knife-002
    say: "you pushed the knife way out of my reach. next time bring it over to me"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [description-first, next-time, multi-sentence]
  - id: knife-003
    say: "The robot shuold move the knife towards Brad, not strait ahead."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, synonym, typo]
  - id: knife-004
    say: "Please hand the knife in my direcion rather than pushing it forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [polite, rather-than, typo]
  - id: knife-005
    say: "I am standing to your right. Move the knife to me, not forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives:
      - ["modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,right),moveObj(self,knife,forward)),step())"]
    tags: [multi-sentence, reason, position-ref]
  - id: knife-006
    say: "dont push it forwad, bring it towards me"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [typo, dont]
  - id: knife-007
    say: "The step where you move the knife forward should be replaced with a step that moves it toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [technical, relative-clause]
  - id: knife-008
    say: "I couldn't reach the knife, you put it down way too far in front of you. I'm over here!"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [implied-fix, description-first, multi-sentence]
  - id: knife-009
    say: "u moved it forward but im next to u not in front lol. move it to me"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [teen, text-speak, typo, description-first]
  - id: knife-010
    say: "In the passing sequence, swap the forward movement for a movement toward the recipient."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [technical, synonym]
  - id: knife-011
    say: "It needs to carry the knife toward the person it is passing to, not forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, relative-clause]
  - id: knife-012
    say: "Would you kindly move the knife towards me when passing it, rather than away from me? Thank you."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [formal, polite, rather-than, multi-sentence]
  - id: knife-013
    say: "From now on, when you give me something like the knife, move it toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [from-now-on, synonym]
  - id: knife-014
    say: "Wrong diretion. Toward me, not forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [multi-sentence, typo, terse]
  - id: knife-015
    say: "knife went forward, I'm on ur right side. bring it my way next time pls"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [text-speak, description-first, position-ref, next-time]
  - id: knife-016
    say: "Instaed of moving the knife forward, move the knife toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [instead-of, typo]
  - id: knife-017
    say: "Replace move the knife forward with move the knife towards Brad."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [technical, third-person]
  - id: knife-018
    say: "That was not helpful, the knife is now out of reach for me. You should have moved it towards me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [description-first, you-should-have, multi-sentence]
  - id: knife-019
    say: "Robot needs to pass knife to the side where the human is standing, not forward"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, position-ref, relative-clause]
  - id: knife-020
    say: "next time move the knfie towards me insted of foward"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [typo, next-time, instead-of]
  - id: knife-021
    say: "The knife ended up on the far side of the table where I can't get it, and I'm the one who asked for it."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [implied-fix, description-first, relative-clause]
  - id: knife-022
    say: "When passing, the trajectory should end at my hand, not out in front of you."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [technical, outcome-only]
  - id: knife-023
    say: "Ugh, now I have to get up to reach it. Bring the knife to me, dont shove it forwrd!"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [annoyed, typo, description-first, multi-sentence]
  - id: knife-024
    say: "Make sure you move the knife in my direction when you pass it to me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [make-sure, names-task]
  - id: knife-025
    say: "the knife should go toward brad, he was standing right next to the robot"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, reason]
  - id: knife-026
    say: "Good try, but I'm here, on your right. Next time, move the knife over to me instead of forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives:
      - ["modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,right),moveObj(self,knife,forward)),step())"]
    tags: [polite, multi-sentence, next-time, instead-of]
  - id: knife-027
    say: "please not forward. to me. i am at your side"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [non-native, multi-sentence]
  - id: knife-028
    say: "Please move the knife toward me; forward is wrong because I am not in front of you."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [reason, polite]
  - id: knife-029
    say: "You released the knife out in front, where nobody is. The part where you move it forward should go toward me instead."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [description-first, relative-clause, multi-sentence]
  - id: knife-030
    say: "it should of moved the knife towards me not forwards"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [typo, third-person]
  - id: knife-031
    say: "Rather than extending the knife forward, extend it toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [synonym, rather-than]
  - id: knife-032
    say: "Pass it towrds where Im standing."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [typo, position-ref]
  - id: knife-033
    say: "When you hand me a knife, I want it brought over to me, not set down far away."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [names-task, outcome-only, synonym]
  - id: knife-034
    say: "It should move the knife toward the persn who asked for it."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, relative-clause, typo]
  - id: knife-035
    say: "the robot went forward but brad is to its right. it has to move the knife toward brad."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, description-first, multi-sentence]
  - id: knife-036
    say: "Hey, I'm over here! Point it my way next time."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [multi-sentence, next-time, synonym]
  - id: knife-037
    say: "Don't move the knife forward. Move it toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [dont, multi-sentence]
  - id: knife-038
    say: "Please adjust the passing motion so that the knife travels toward me instead of straight forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [formal, technical, instead-of]
  - id: knife-039
    say: "mov knife twards me"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [typo, terse, phone]
  - id: knife-040
    say: "I'd like the knife to end up within my reach, so move it toward me, not forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [outcome-only, reason]
  - id: knife-041
    say: "After you lift the knife, move it toward me, not forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [after]
  - id: knife-042
    say: "The forward step is the problem. The robot should move it toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [technical, third-person, multi-sentence]
  - id: knife-043
    say: "It dropped the knife too far away from Brad. Next time it should carry it to him."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, description-first, multi-sentence, next-time]
  - id: knife-044
    say: "Next time you pass me somethin, come towards me with it instead of going straight."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [next-time, typo, instead-of, synonym]
  - id: knife-045
    say: "I am sorry, but that was not correct. The knife must be moved towards me and not forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [formal, multi-sentence]
  - id: knife-046
    say: "pls hand it TO me, not away from me 🙄"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [teen, text-speak, annoyed]
  - id: knife-047
    say: "forward is wrong, brad is on the right. move toward brad."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives:
      - ["modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,right),moveObj(self,knife,forward)),step())"]
    tags: [third-person, multi-sentence, position-ref]
  - id: knife-048
    say: "Change the direction of the hand over from foward to towards me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [technical, synonym, typo]
  - id: knife-049
    say: "You gave it to no one. I was to your right, you should've brought the knife over to me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [description-first, you-should-have, multi-sentence, position-ref]
  - id: knife-050
    say: "Why did you push it away from me? Bring the knife toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [description-first, multi-sentence, question]
  - id: knife-051
    say: "When you pass the knife, dont go straight ahead, turn it towards me"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [names-task, dont, synonym]
  - id: knife-052
    say: "During the pass, the knife has to be moved toward the receiver rather than forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [technical, rather-than, third-person]
  - id: knife-053
    say: "It went forward. I can't reach that far."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [implied-fix, description-first, multi-sentence]
  - id: knife-054
    say: "Move the knife toward me instead of forward, and dont lift it up first, just slide it over to me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
      - "modifyAction(pass(self,brad,knife),remove(moveObj(self,knife,up)),step())"
    alternatives: []
    tags: [two-corrections, instead-of, dont, typo]
  - id: knife-055
    say: "that was wrong"
    expect: refuse
    alternatives: []
    tags: [refuse]
  - id: knife-056
    say: "No, not like that. Do it properly."
    expect: refuse
    alternatives: []
    tags: [refuse, multi-sentence]
  - id: knife-057
    say: "Move the knife in my direction, I'm the one you're giving it to!"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [reason]
  - id: knife-058
    say: "Bring the blade over to my side insted of putting it out in front of you."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [synonym, instead-of, typo]
  - id: knife-059
    say: "I was right beside you and you sent the knife off the other way."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [implied-fix, description-first, position-ref]
  - id: knife-060
    say: "Forward? I'm on your right, not in front of you. I can't reach it there."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [implied-fix, description-first, multi-sentence, position-ref, question]
