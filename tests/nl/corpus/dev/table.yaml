# Written by writer B (a helper who did not read the project's code): development corpus, frozen - do not edit.
scenario: table
robot: kinova
speaker: brad
before: ["Set the table."]
items:
  - id: table-001
    say: "Don't put the second fork on top of the first one, put it next to it."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [dont-x-y]
  - id: table-002
    say: "Place the second fork beside the first fork instead of on top of it."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [instead-of, synonym]
  - id: table-003
    say: "the forks ended up stacked. second fork should go left of the plate too"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [description-first, multi-sentence, third-person]
  - id: table-004
    say: "When setting the table, put the second fork to the left of the plate, not on the other fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [names-task]
  - id: table-005
    say: "The robot should lay the second fork next to the first fork rather than stacking it."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [third-person, rather-than, synonym]
  - id: table-006
    say: "u put 1 fork on the other fork lol. put it next to it"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [textspeak, informal, description-first, multi-sentence]
  - id: table-007
    say: "2nd fork goes next to the 1st fork, not on it"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [terse, textspeak]
  - id: table-008
    say: "Forks should not be on top of each other."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [described-failure]
  - id: table-009
    say: "pls dont stack the forks, put the secnd one next to the plate"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [typo, textspeak]
  - id: table-010
    say: "You placed the second fork on the first fork. It should be placed left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [description-first, multi-sentence]
  - id: table-011
    say: "Instead of placing fork two on fork one, place it left of fork one."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [instead-of]
  - id: table-012
    say: "When you set the table next time, put the other fork beside the first one."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [names-task, next-time, synonym]
  - id: table-013
    say: "I wanted the two forks side by side, not one on top of the other. Put the second one next to the first."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [description-first, multi-sentence]
  - id: table-014
    say: "The second fork must lie next to the plate, not over the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [non-native]
  - id: table-015
    say: "It stacked the forks. It needs to put the second one next to the first, on the left side of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [third-person, description-first, multi-sentence]
  - id: table-016
    say: "fork on fork = bad. put it beside"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [terse, informal, multi-sentence]
  - id: table-017
    say: "Please put the second fork to the left of the plate as well, instead of on the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [polite, instead-of]
  - id: table-018
    say: "So when it gets to the second fork, it puts it right on top of the first one, which isn't how you set a table, you'd put the two forks next to each other on the left of the plate, so it should do that."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [rambling, third-person, description-first]
  - id: table-019
    say: "Place 2nd fork left of plate"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [terse, textspeak]
  - id: table-020
    say: "Rather than on the fork, put the second fork next to the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [rather-than]
  - id: table-021
    say: "You should have put the second fork beside the first one."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [you-should-have]
  - id: table-022
    say: "The second fork is on the fork. Wrong. Put left from the fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [non-native, multi-sentence, description-first]
  - id: table-023
    say: "dont put the forks on top of eachother, next to each other pls"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [typo, textspeak]
  - id: table-024
    say: "The part where you put the second fork on the first fork - put it to the left of the first fork instead."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [relative-clause, instead-of]
  - id: table-025
    say: "Make sure the second fork goes next to the first fork, not on top."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [make-sure]
  - id: table-026
    say: "Fork number two: left of the plate, not on fork number one."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [terse]
  - id: table-027
    say: "The robot put a fork on another fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [described-failure, third-person]
  - id: table-028
    say: "No no no, the forks shouldn't be stacked! Put the second one next to the other."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [annoyed, multi-sentence]
  - id: table-029
    say: "Next time place the second fork on the left side of the plate rather than on the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [next-time, rather-than]
  - id: table-030
    say: "Second fork beside the plate plz, not on the other one"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [textspeak]
  - id: table-031
    say: "The two forks were put on top of each other next to the plate. The second fork should be put next to the plate instead of on the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [third-person, description-first, multi-sentence, passive]
  - id: table-032
    say: "Replace putting the second fork on the first fork with putting it left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [script-like]
  - id: table-033
    say: "Set the secound fork down next to the first, not on it."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [synonym, typo]
  - id: table-034
    say: "I think the robot should have placed the forks side by side."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [third-person, hedged, you-should-have]
  - id: table-035
    say: "please lay the extra fork to the left of the plate too"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [synonym, polite]
  - id: table-036
    say: "That's not right."
    expect: refuse
    alternatives: []
    tags: [refuse, vague]
  - id: table-037
    say: "Redo it properly."
    expect: refuse
    alternatives: []
    tags: [refuse, vague]
  - id: table-038
    say: "Put the second fork left of the first fork instead of stacking it on top."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [instead-of]
  - id: table-039
    say: "While setting the table, place the second fork next to the first one."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [names-task]
  - id: table-040
    say: "the second fork should not be placed on the first fork but beside it"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [third-person, passive]
  - id: table-041
    say: "It looks messy with the forks piled up. Put the second fork next to the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [description-first, multi-sentence, synonym]
  - id: table-042
    say: "Forks are not put on each other. Both go on left side of plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [non-native, multi-sentence]
  - id: table-043
    say: "put the other fork by the plate, not on the fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [synonym]
  - id: table-044
    say: "Dont stack the 2nd fork, lay it beside the 1st."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [typo, textspeak]
  - id: table-045
    say: "you put the second fork in the wrong place"
    expect: refuse
    alternatives: []
    tags: [refuse, vague, described-failure]
  - id: table-046
    say: "The second fork needs its own spot to the left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [synonym, third-person]
  - id: table-047
    say: "Put fork2 left of plate instead of on fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [script-like, terse]
  - id: table-048
    say: "Hey, could you put the second fork next to the first fork next time? Not on it. Thank you!"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [polite, multi-sentence, next-time]
  - id: table-049
    say: "instead of stacking the forks put them side by side"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [instead-of]
  - id: table-050
    say: "After picking up the second fork, put it to the left of the plate, not on the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [after]
  - id: table-051
    say: "I don't need the forks on top of each other. Put the second one beside the first."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [description-first, multi-sentence]
  - id: table-052
    say: "The second fork shoud be placed nex to the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [typo, third-person, passive]
  - id: table-053
    say: "Its wrong to put the fork on the other fork, place it left of it."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [non-native, typo]
  - id: table-054
    say: "Place the second fork near the plate on the left instead of on the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [instead-of, synonym]
  - id: table-055
    say: "put the 2nd fork on the table next to the 1st one not on top of it"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [textspeak]
  - id: table-056
    say: "The forks got stacked, I would prefer them next to each other."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [description-first, hedged]
  - id: table-057
    say: "Lay the second fork allongside the first one."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [synonym, typo]
  - id: table-058
    say: "When it sets the table, it has to put the second fork beside the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [third-person, names-task]
  - id: table-059
    say: "Second fork: NOT on the first fork. Next to it."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [terse, multi-sentence]
  - id: table-060
    say: "both forks left of the plate, side by side, pls"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [terse, textspeak]
