# Written by helper writer A (a helper that did not read the project's code); frozen test data, do not edit.
scenario: plate
robot: kinova
speaker: brad
before: ["Clear the plate."]
items:
  - id: plate-001
    say: "Take the fork and knife off the plate before you empty it into the trash."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [before-you]
  - id: plate-002
    say: "You threw away the cutlery! Remove it from the plate first next time."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [description-first, annoyed, multi-sentence, next-time]
  - id: plate-003
    say: "Before dumping the plate, take off the silverwear."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [synonym, before-first, typo]
  - id: plate-004
    say: "The robot should remove the utensils from the plate before tiping it into the bin."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, synonym, typo]
  - id: plate-005
    say: "you trashed the fork and the knife too"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [implied-fix, description-first]
  - id: plate-006
    say: "Take the utensils off first, then empty the plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [first-then, synonym]
  - id: plate-007
    say: "Please take the fork and the knife off the plate before emptying the leftovers in the trash. Thanks!"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [polite, multi-sentence]
  - id: plate-008
    say: "pls remove cutlery from plate b4 throwing out the food"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [text-speak, typo]
  - id: plate-009
    say: "When you clear the plate, take the knife and fork off it first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [names-task]
  - id: plate-010
    say: "It tipped everything into the trash including the fork and knife. It needs to take those off before emptying."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, description-first, multi-sentence]
  - id: plate-011
    say: "Dont throw away the silverware, take it off the plate first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [dont, typo, synonym]
  - id: plate-012
    say: "The knife and fork should not go in the trash. Remove them from the plate before you dump it."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [multi-sentence, third-person]
  - id: plate-013
    say: "remove the fork and knif from the plate befor emptying it"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [typo]
  - id: plate-014
    say: "Only the food goes in the trash, so take the cutlery off before emptyng the plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [typo]
  - id: plate-015
    say: "Take off the knife before you empty the plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives: []
    tags: [knife-only]
  - id: plate-016
    say: "You should of taken the fork and the knife off the plate first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [you-should-have, typo]
  - id: plate-017
    say: "The part where you empty the plate, before that take off the utensils."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [relative-clause, synonym]
  - id: plate-018
    say: "The robot needs to separate the cutlery from the food before it empties the plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, synonym]
  - id: plate-019
    say: "You are throwing away good cutlery!!"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [implied-fix, annoyed, description-first]
  - id: plate-020
    say: "That was bad."
    expect: refuse
    alternatives: []
    tags: [refuse]
  - id: plate-021
    say: "First take the fork and knife from the plate, after that empty it in the trash."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [non-native, first-then]
  - id: plate-022
    say: "insert take off cutlery before empty into trash"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [programmer-style]
  - id: plate-023
    say: "Forks and knives are not trash. Take them off the plate before you tip it."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [multi-sentence, description-first]
  - id: plate-024
    say: "Before emptying the plate into the trash bin, remove the fork and the knife from it."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [before-first]
  - id: plate-025
    say: "It should lift the utensils off the plate and then empty it."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, first-then, synonym]
  - id: plate-026
    say: "The silverware went in the garbage with the food. Take it off the plate first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [description-first, multi-sentence, synonym]
  - id: plate-027
    say: "Next time pick the fork and knife up off the plate before u dump it"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [next-time, text-speak, synonym]
  - id: plate-028
    say: "Clearing the plate means throwing away the food, not the cutlery. Take the cutlery off first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [names-task, description-first, multi-sentence]
  - id: plate-029
    say: "Please make sure the knife and fork are removed from the plate before it goes into the bin."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [polite, make-sure, passive]
  - id: plate-030
    say: "Take the knife off the plate first, it went in the trash."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives: []
    tags: [knife-only]
  - id: plate-031
    say: "u threw the utensils away, take them off 1st"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [text-speak, description-first]
  - id: plate-032
    say: "It has to take off the silverware from the plate and then throw the rest in the trash."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [first-then, synonym, third-person]
  - id: plate-033
    say: "From now on, remove the cutlery before you empty a plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [from-now-on]
  - id: plate-034
    say: "The robot must not throw out the fork and knife. It has to take them off the plate before emptying."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, multi-sentence, dont]
  - id: plate-035
    say: "The fork and knife were still on the plate when you dumped it. Take them off before that."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [description-first, multi-sentence]
  - id: plate-036
    say: "Remove the utencils before emptying the plate"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [typo, synonym]
  - id: plate-037
    say: "Before you tip the plate into the bin, take the fork and the knife off."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [before-first, synonym]
  - id: plate-038
    say: "Why did you throw away the fork and knife? Take them off the plate first!"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [annoyed, question, multi-sentence, description-first]
  - id: plate-039
    say: "Empty only the leftovers. Take the cutlery off the plate before."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [non-native, multi-sentence]
  - id: plate-040
    say: "Take the fork and knife off of the plate, than empty the food into the trash."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [first-then, typo]
  - id: plate-041
    say: "Nope, wrong."
    expect: refuse
    alternatives: []
    tags: [refuse]
  - id: plate-042
    say: "Cutlery off the plate before emptying pls"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [terse, phone]
  - id: plate-043
    say: "It should have taken off the silverware before tipping the plate into the trash."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, should-have, synonym]
  - id: plate-044
    say: "the knife and the fork need to come off the plate before it gets emptied"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [passive, third-person]
  - id: plate-045
    say: "Please take the utensils off of the plate before you throw the food away."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [polite, synonym]
  - id: plate-046
    say: "Take the fork off and take the knife off, then empty the plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [first-then]
  - id: plate-047
    say: "While clearing the plate, remove the cutlery before dumping the leftovers."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [names-task]
  - id: plate-048
    say: "The cutlery ended up in the bin. It should have been taken off first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [description-first, passive, multi-sentence]
  - id: plate-049
    say: "You dumped the knife and fork in the trash"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [implied-fix, description-first]
  - id: plate-050
    say: "take teh silverware of the plate first"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [typo, synonym]
  - id: plate-051
    say: "Rather than emptying everything into the trash, first take the fork and knife off the plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [rather-than]
  - id: plate-052
    say: "You need to take the fork and the knife off the plate and then empty it, otherwise you throw them away."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [first-then]
  - id: plate-053
    say: "Put the cuttlery aside before emptying the plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [synonym, typo]
  - id: plate-054
    say: "It needs to take off the knife and the fork before it tips the plate over the trash can."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, synonym]
  - id: plate-055
    say: "Hey robot, don't toss the utensils. Take them off first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [dont, synonym, multi-sentence, vocative]
  - id: plate-056
    say: "The utensils shouldn't be thrown out with the scraps."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, synonym, implied-fix]
  - id: plate-057
    say: "Grab the fork and the knife off the plate before you emtpy it."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [synonym, typo]
  - id: plate-058
    say: "The robot ought to remove the flatware from the plate first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [synonym, third-person]
  - id: plate-059
    say: "The fork and knife went into the trash along with the food. Next time remove them from the plate before throwing the food out."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [description-first, multi-sentence, next-time]
  - id: plate-060
    say: "Befor you empty the plate tkae off the cutlery"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [typo, before-first]
