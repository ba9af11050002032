# Written by helper C (a writer blind to the project's code) as a second development set; frozen test data: do not edit.
scenario: table
robot: kinova
speaker: brad
before: ["Set the table."]
items:
  - id: table-001
    say: "Dont put the second fork on top of the first one, put it next to the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [dont, typo]
  - id: table-002
    say: "When you set the table, place the second fork to the left of the plate instead of on the other fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [names-task, instead-of]
  - id: table-003
    say: "The forks ended up stacked. Put the 2nd fork beside the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [description-first, multi-sentence]
  - id: table-004
    say: "I want both forks next to each other on the left."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [outcome-only]
  - id: table-005
    say: "The robot should place fork2 left of the plate rather then on the fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [third-person, technical, rather-than, typo]
  - id: table-006
    say: "Replace the step where you place the second fork on the fork with placing it left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [technical, relative-clause]
  - id: table-007
    say: "the forks are on top of each other lol. put the other one next to it"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [teen, description-first, multi-sentence]
  - id: table-008
    say: "You stacked the forks. They should lie side by side."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [implied-fix, description-first, multi-sentence]
  - id: table-009
    say: "secnd fork goes left of the plate, not on top of the frist fork"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [typo]
  - id: table-010
    say: "The placement of the second fork is wrong: it belongs to the left of the plate, next to the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [technical, description-first]
  - id: table-011
    say: "Please lay the second fork down besides the first fork, not on it."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [polite, synonym, typo]
  - id: table-012
    say: "It should have put the second fork to the left of the first one."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [third-person, you-should-have]
  - id: table-013
    say: "Forks shouldnt be piled. Place the second one left of the plate aswell."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [multi-sentence, synonym, typo]
  - id: table-014
    say: "In the sequence, change placeOn(fork2, fork) to placeLeftOf(fork2, plate)."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [technical]
  - id: table-015
    say: "Next time put the othr fork on the table to the left of the plate, not on teh fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [next-time, typo]
  - id: table-016
    say: "The fork on top should go next to the plate instead."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [position-ref]
  - id: table-017
    say: "Why are the forks stacked? Put the second one beside the first."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [question, description-first, multi-sentence]
  - id: table-018
    say: "pls dont stack the forks, put the 2nd one left of the plate"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [text-speak, dont]
  - id: table-019
    say: "When setting the table, the second fork must be placed to the left of the plate, not on the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [formal, names-task]
  - id: table-020
    say: "It put one fork on the other. The second fork needs to go next to the first fork on the left side."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [third-person, description-first, multi-sentence]
  - id: table-021
    say: "Instead of puting the second fork onto the frist fork, put it left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [instead-of, typo]
  - id: table-022
    say: "2 forks on top of each other is wrong. each fork needs its own spot left of the plate"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [description-first, multi-sentence, text-speak]
  - id: table-023
    say: "The second fork is sitting on top of the first one, it doesn't have its own place next to it."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [implied-fix, description-first, position-ref]
  - id: table-024
    say: "The second fork isnt supposed to go on the fork, it goes to the left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [typo, third-person]
  - id: table-025
    say: "Put fork two left of the first fork instead of on top."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [instead-of]
  - id: table-026
    say: "One fork on top of the other looks messy. Lay the second fork beside the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [reason, multi-sentence, description-first]
  - id: table-027
    say: "The robot piled the forks up, it needs to put the second fork left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [third-person, description-first]
  - id: table-028
    say: "it should place the second fork to the left, not on the fork"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [terse, third-person]
  - id: table-029
    say: "I'd like the two forks laid out side by side, on the left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [outcome-only, polite]
  - id: table-030
    say: "the seccond fork shuold be next to the plate not on the other fork"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [typo]
  - id: table-031
    say: "Set the secnod fork down to the left of the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [synonym, typo]
  - id: table-032
    say: "Don't place the fork on the fork. The second fork goes left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [dont, multi-sentence]
  - id: table-033
    say: "Both forks belong on the left of the plate, but not stacked. Put the second one next to the first."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [multi-sentence, reason]
  - id: table-034
    say: "The step 'place fork2 on fork' should be 'place fork2 left of plate'."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [technical]
  - id: table-035
    say: "You put the fork on the other fork, you should have put it beside the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [description-first, you-should-have]
  - id: table-036
    say: "Putting the second fork on top of the first fork was a mistake; please put it to the left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [formal, description-first]
  - id: table-037
    say: "it shoud put the 2nd fork left of the 1st fork"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [typo, third-person]
  - id: table-038
    say: "Move the second fork's placement so it lands next to the plate, not on the fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [technical]
  - id: table-039
    say: "Forks next to each other, not on top!"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [terse, outcome-only]
  - id: table-040
    say: "The second fork should be laid to the left of the plate, like the first one."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [third-person, synonym]
  - id: table-041
    say: "you stacked the forks again... 2nd fork to the left of the plate pls"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [annoyed, text-speak, description-first]
  - id: table-042
    say: "plase fork number two next to fork number one."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [synonym, typo]
  - id: table-043
    say: "Next time you set the table, the other fork goes beside the plate rather than on the fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [names-task, next-time, rather-than]
  - id: table-044
    say: "The fork that you put on the other fork should be on the left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [relative-clause, position-ref]
  - id: table-045
    say: "The forks were placed on top of each other. The robot needs to place them next to each other."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [third-person, description-first, multi-sentence]
  - id: table-046
    say: "Lay the second fork flat on the table to the left of the plate, not ontop of the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [synonym, typo]
  - id: table-047
    say: "The robot has to put the second fork left of the first fork so the two aren't stacked."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [reason, third-person]
  - id: table-048
    say: "I can't pick up one fork without the other now, they're stacked like pancakes."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"]
    tags: [implied-fix, description-first, reason]
  - id: table-049
    say: "Second fork: left of plate. Not on fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [terse, technical, multi-sentence]
  - id: table-050
    say: "Please put teh second fork to the left of the plate instad."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [typo, polite]
  - id: table-051
    say: "You stacked the forks; a proper table setting has them side by side."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [implied-fix, description-first, reason]
  - id: table-052
    say: "The fork you placed on top of the fork should have gone to the left of the plate."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [position-ref, you-should-have, relative-clause]
  - id: table-053
    say: "Put the second fork to the left of the plate too, after you've put the first fork there."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [after]
  - id: table-054
    say: "That's wrong."
    expect: refuse
    alternatives: []
    tags: [refuse]
  - id: table-055
    say: "No no no, fix it."
    expect: refuse
    alternatives: []
    tags: [refuse, annoyed]
  - id: table-056
    say: "Not quite."
    expect: refuse
    alternatives: []
    tags: [refuse]
  - id: table-057
    say: "Put the second fork left of the first fork instead of on it. The knife on the right of the plate was fine, keep that."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives:
      - ["modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"]
    tags: [instead-of, multi-sentence, reason, keeps-rest]
  - id: table-058
    say: "Rather than stacking them, the arm should put the second fork to the left of the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,fork),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [rather-than, third-person]
  - id: table-059
    say: "The trajectory for the second fork should end left of the plate, not on the first fork."
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [technical, third-person]
  - id: table-060
    say: "when u set the table put the other fork left of the plate too, not on top of the fork"
    expect:
      - "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    alternatives: []
    tags: [names-task, text-speak]
