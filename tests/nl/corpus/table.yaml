# Written by helper writer A (a helper that did not read the project's code); frozen test data, do not edit.
scenario: table
robot: kinova
speaker: brad
before: ["Set the table."]
items:
  - id: table-001
    say: "You stacked the second fork on top of the first one. Put it next to it instead."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [description-first, multi-sentence, instead-of]
  - id: table-002
    say: "Put the second fork next to the plate, not on the othr fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [synonym, typo]
  - id: table-003
    say: "the forks shouldnt be on top of each other"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [implied-fix, typo, third-person]
  - id: table-004
    say: "Place the 2nd fork to the left of the plate instead of on the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [text-speak, instead-of]
  - id: table-005
    say: "The robot should place the second fork beside the first fork rather than on top of it."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [third-person, rather-than, synonym]
  - id: table-006
    say: "When you set the table, put the seccond fork left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [names-task, typo]
  - id: table-007
    say: "Dont put the fork on the other fork, put it next to the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [dont, typo]
  - id: table-008
    say: "It put both forks in one pile. It should lay the second one next to the first."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [third-person, description-first, multi-sentence, synonym]
  - id: table-009
    say: "second fork goes beside the plate, not on top of fork one"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [terse, synonym]
  - id: table-010
    say: "Place the scond fork to the left of the frist fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [typo]
  - id: table-011
    say: "The part where you put the second fork on the first fork is wrong, put it to the left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [relative-clause, description-first]
  - id: table-012
    say: "Forks were stacked. Separate them next time: second fork next to the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [description-first, passive, multi-sentence, next-time]
  - id: table-013
    say: "Please put the other fork beside the plate as well instead of stacking it."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [polite, synonym, instead-of]
  - id: table-014
    say: "u put the fork on the fork lol. put it next 2 the plate"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [text-speak, typo, description-first, multi-sentence]
  - id: table-015
    say: "Instead of placing fork two on fork one, place it to the left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [instead-of]
  - id: table-016
    say: "Both forks need to be on the left side of the plate, side by side."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [synonym]
  - id: table-017
    say: "You should have put the second fork next to the first fork, not on it."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [you-should-have]
  - id: table-018
    say: "Why are the forks on top of each other? Lay the second one to the left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [question, multi-sentence, description-first]
  - id: table-019
    say: "That's not right."
    expect: refuse
    alternatives: []
    tags: [refuse]
  - id: table-020
    say: "Do not stack the forks. Put the second fork left of the plate too."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [dont, multi-sentence]
  - id: table-021
    say: "The second fork must be placed next to the plate and not over the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [non-native, passive]
  - id: table-022
    say: "place fork2 left of plate instead of on fork"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [programmer-style, instead-of]
  - id: table-023
    say: "Replace putting the second fork on the fork with putting it left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [programmer-style]
  - id: table-024
    say: "It's supposed to put the second fork beside the plate, the robot put it right on the first one."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [third-person]
  - id: table-025
    say: "when setting the table put each fork down separately next to the plate"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [names-task, synonym]
  - id: table-026
    say: "The two forks ended up stacked, which looks messy. The second one should be placed next to the first one."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [description-first, multi-sentence, passive, third-person]
  - id: table-027
    say: "Put the second fork to the left of the first fork so they are not on top of each other."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: []
  - id: table-028
    say: "Set the second fork down besides the plate, not onto the other fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [synonym, typo]
  - id: table-029
    say: "fork on fork = wrong. next to plate pls"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [phone, terse, multi-sentence, description-first]
  - id: table-030
    say: "Move the second fork over to the left of the plate, next to the first one."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [synonym]
  - id: table-031
    say: "Next time put the second fork on the table next to the plate, not on top of the fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [next-time]
  - id: table-032
    say: "The robot needs to put the fork beside the other fork instead of on top of it."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [third-person, instead-of]
  - id: table-033
    say: "From now on, put the second fork to the left of the plate rather than on the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [from-now-on, rather-than]
  - id: table-034
    say: "I dont want the forks stacked, place the second fork next too the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [typo]
  - id: table-035
    say: "After you pick up the second fork, put it left of the plate instead of on the fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [after, instead-of]
  - id: table-036
    say: "Fork two should lie next to fork one."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [third-person, terse]
  - id: table-037
    say: "You put the second fork on top of the first one."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [implied-fix, description-first]
  - id: table-038
    say: "The 2 forks are stacked on eachother, the 2nd one should go left of the plate"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [typo, text-speak, description-first, third-person]
  - id: table-039
    say: "Please lay the second fork on the table next to the plate rather than placing it on the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [polite, rather-than, synonym]
  - id: table-040
    say: "The second fork was placed on the first fork. It should have been placed to the left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [description-first, passive, multi-sentence, should-have]
  - id: table-041
    say: "Put the extra fork beside the plate to."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [synonym, typo]
  - id: table-042
    say: "Each fork needs it's own spot left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [third-person, synonym, typo]
  - id: table-043
    say: "Not on the fork! Next to the plate!"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [annoyed, elliptical, multi-sentence]
  - id: table-044
    say: "Plaec the second fork beside the plate"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [typo]
  - id: table-045
    say: "The robot messed up the forks - it should set the second fork next to the first instead of piling them."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [third-person, description-first, synonym, instead-of]
  - id: table-046
    say: "In the table setting, the second fork should be placed left of the plate, not on fork 1."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [names-task, passive]
  - id: table-047
    say: "Put the second fork to the left of the plate like the first one."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: []
  - id: table-048
    say: "Do better."
    expect: refuse
    alternatives: []
    tags: [refuse]
  - id: table-049
    say: "Ok the knife was fine but the forks were stacked. Put the second one next to the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [description-first, multi-sentence, chatty]
  - id: table-050
    say: "Placing the second fork on the first is the mistake, place it to the left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [description-first]
  - id: table-051
    say: "it should put fork 2 beside fork 1 not stack it"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [third-person, terse]
  - id: table-052
    say: "Second fork: left of plate. Not on the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [terse, multi-sentence]
  - id: table-053
    say: "While setting the table, make sure the second fork goes next to the plate and not on top of the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [names-task, make-sure]
  - id: table-054
    say: "You piled the forks. Lay them side by side."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [description-first, multi-sentence, synonym]
  - id: table-055
    say: "Can you put the second fork next to the plate instead of on the fork next time?"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [polite, question, instead-of, next-time]
  - id: table-056
    say: "The forks overlap, that's wrong. Put the second fork to the left of the first one."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [description-first, multi-sentence]
  - id: table-057
    say: "you put the secnd fork onto the first, it belongs beside the plate"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [typo, description-first]
  - id: table-058
    say: "Put the second fork by the plat, not on the other fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [synonym, typo]
  - id: table-059
    say: "The robot stacked the forks instead of placing them next to each other."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [implied-fix, third-person, description-first]
  - id: table-060
    say: "Thats not how a table is set, the forks go next to each other, not on top."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [implied-fix, typo, description-first]
