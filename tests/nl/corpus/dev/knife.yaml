# Written by writer B (a helper who did not read the project's code): development corpus, frozen - do not edit.
scenario: knife
robot: pr2
speaker: brad
before: ["Pass me the knife."]
items:
  - id: knife-001
    say: "Next time you pass me the knife, move it towards me, not forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [next-time, names-task]
  - id: knife-002
    say: "u pushed it away from me lol. bring it to me"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [textspeak, informal, description-first, multi-sentence]
  - id: knife-003
    say: "The robot should move the knife toward the person it is handing it to instead of straight ahead."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, instead-of, synonym]
  - id: knife-004
    say: "I'm standing to your right, not in front of you. Move the knife over to me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [description-first, multi-sentence]
  - id: knife-005
    say: "Please move the knife in my diretion rather than forwards."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [polite, rather-than, typo]
  - id: knife-006
    say: "towards me!!"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [terse]
  - id: knife-007
    say: "When passing the knife, replace moving it forward with moving it toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [names-task, script-like]
  - id: knife-008
    say: "It dropped the knife way too far away and I could not reach it. It has to bring the knife over to where I am."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, description-first, multi-sentence]
  - id: knife-009
    say: "pls move the kinfe twords me next time"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [typo, textspeak, next-time]
  - id: knife-010
    say: "Hmm, so the problem was that after lifting the knife up you sent it forward, and I'm over here on your right side, so I couldn't grab it, so just move it toward me instead of forward from now on."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [rambling, description-first, from-now-on, instead-of]
  - id: knife-011
    say: "Don't move the knife forward, move it toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [dont-x-y]
  - id: knife-012
    say: "You must bring knife to me, not to the front."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [non-native]
  - id: knife-013
    say: "Instead of pushing the knife ahead, carry it over to me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [instead-of, synonym]
  - id: knife-014
    say: "you shouldve moved it towards me"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [you-should-have, typo]
  - id: knife-015
    say: "You left the knife out of my reach, I'm beside you and not in front of you."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [described-failure]
  - id: knife-016
    say: "hand it to me, not to the empty space in front of you"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [synonym, informal]
  - id: knife-017
    say: "Move knife toward me in stead of forward"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [typo, instead-of]
  - id: knife-018
    say: "When you hand me the knife, bring it towards me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [names-task, synonym]
  - id: knife-019
    say: "The knife ended up in front of the robot where nobody was standing. It needs to move it towards the person instead."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, description-first, multi-sentence]
  - id: knife-020
    say: "Forward is wrong. Toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [terse, multi-sentence]
  - id: knife-021
    say: "Could you pls, next time, move the knife over to me rather than out in front of you? Thanks!"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [polite, multi-sentence, next-time, textspeak]
  - id: knife-022
    say: "robot moved knife foward, should of moved it to me"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [typo, third-person, description-first]
  - id: knife-023
    say: "From now on, when you give someone the knife, move it toward them and not forward."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [from-now-on, names-task, generalizing]
  - id: knife-024
    say: "Wrong direction. I am on your right side, go there with the knife."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [non-native, multi-sentence, description-first]
  - id: knife-025
    say: "Please bring it closer to me before letting go of it."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives:
      - ["modifyAction(pass(self,brad,knife),insert(moveObj(self,knife,toward(brad))),step(before(releaseObj(self,knife))))"]
    tags: [polite, before, ambiguous]
  - id: knife-026
    say: "the part where you move the knife forward, change that to moving it toward me"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [relative-clause]
  - id: knife-027
    say: "after u lift it up, move it to me not forward"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [textspeak, after]
  - id: knife-028
    say: "Rather than moving forward with the knife, move it in my direction."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [rather-than]
  - id: knife-029
    say: "im right here!! not over there. move it to me"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [informal, multi-sentence, typo]
  - id: knife-030
    say: "It is a mistake to move the knife forward; the knife should be moved toward the receiver."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, formal, description-first]
  - id: knife-031
    say: "that was wrong"
    expect: refuse
    alternatives: []
    tags: [refuse, vague]
  - id: knife-032
    say: "Try again but better."
    expect: refuse
    alternatives: []
    tags: [refuse, vague]
  - id: knife-033
    say: "Knife to far. Bring to me next time please."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [terse, non-native, typo, multi-sentence]
  - id: knife-034
    say: "You always push things forward but people are not always in front of you. Move it toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [description-first, multi-sentence, generalizing]
  - id: knife-035
    say: "The robot has to hand the knife toward me instead of moving it forward, I'm on its right."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [instead-of, synonym, third-person]
  - id: knife-036
    say: "moveObj knife toward brad instead of forward"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [script-like, terse]
  - id: knife-037
    say: "ok so next tiem plz just move it twoards where i'm standing"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [typo, textspeak, next-time]
  - id: knife-038
    say: "The robot needs to bring the knife in Brad's direction, not straight out."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [third-person, names-person]
  - id: knife-039
    say: "Move it toward Brad, he is on your right, not in front."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [names-person, third-person]
  - id: knife-040
    say: "Don't go forward with it, bring it over here."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [dont-x-y, informal]
  - id: knife-041
    say: "When I ask for the knife, move it to my hand, not away from me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [names-task, synonym]
  - id: knife-042
    say: "Instead of the forward movement, it should move the knife toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [instead-of, third-person]
  - id: knife-043
    say: "Yo the knife went the wrong way, it's gotta come to me"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [informal, description-first]
  - id: knife-044
    say: "You dropped it out of my reach becuase you moved forward. Please move toward me instead."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [description-first, multi-sentence, typo]
  - id: knife-045
    say: "please move the knife toward me and not forward when passing it to me"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [names-task, polite]
  - id: knife-046
    say: "The knife must be moved neer to me, not in the front direction."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [non-native, typo]
  - id: knife-047
    say: "It should bring it my way."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [terse, synonym, third-person]
  - id: knife-048
    say: "Pass it toward me, not away."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [terse]
  - id: knife-049
    say: "whn u pass me stuff move it at me not fwd"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [typo, textspeak, generalizing]
  - id: knife-050
    say: "Hey robot, good try, but the knife has to come over to my side; replace the forward move with a move toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [polite, multi-sentence, script-like]
  - id: knife-051
    say: "So basically it lifted the knife and then moved it forward, which was the problem, since I'm not in front of it. It should move the knife toward me after lifting it."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [rambling, third-person, description-first, multi-sentence]
  - id: knife-052
    say: "Move the knife towards me instead of ahead of you."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [instead-of, synonym]
  - id: knife-053
    say: "I think it would be beter to move the knife to me than forwards."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [hedged, typo]
  - id: knife-054
    say: "you moved the knife in the wrong direction"
    expect: refuse
    alternatives: []
    tags: [refuse, vague, described-failure]
  - id: knife-055
    say: "Forward no good. Move it toward person."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [non-native, terse, multi-sentence]
  - id: knife-056
    say: "I wanted it in my hand, not on the far side of the table. Move it toward me next time."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [description-first, multi-sentence, next-time]
  - id: knife-057
    say: "Change forward to toward me."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [terse, script-like]
  - id: knife-058
    say: "when u hand the knife over, aim for me not straight forward"
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [textspeak, names-task, synonym]
  - id: knife-059
    say: "Moving the knife forward put it out of my reach."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [described-failure]
  - id: knife-060
    say: "Next time please direct the knife to me, and not forward, because I stand beside you."
    expect:
      - "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    alternatives: []
    tags: [non-native, polite, next-time]
