# Written by writer B (a helper who did not read the project's code): development corpus, frozen - do not edit.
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
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [before]
  - id: plate-002
    say: "You threw away the cutlery! Remove it from the plate first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [description-first, multi-sentence]
  - id: plate-003
    say: "The robot should take the silverware off the plate before dumping the food in the trash."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, synonym, before]
  - id: plate-004
    say: "When clearing the plate, take off the utensils first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [names-task, synonym]
  - id: plate-005
    say: "u tossed the fork n knife in the bin lol. take them off the plate first"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [textspeak, informal, description-first, multi-sentence]
  - id: plate-006
    say: "Before emptying the plate, remove the knife and fork."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [before]
  - id: plate-007
    say: "Don't throw away the cutlery, take it off the plate before you empty it."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [dont-x-y]
  - id: plate-008
    say: "The fork and the knife went into the trash with the leftovers."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [described-failure, third-person]
  - id: plate-009
    say: "pls take the silverwear off the plate befor u dump it"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [typo, textspeak, synonym]
  - id: plate-010
    say: "You need to remove the knife from the plate before tipping it into the trash."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives: []
    tags: [knife-only, before]
  - id: plate-011
    say: "Take the cutlery off first, then empty the plate into the trash."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [first-then]
  - id: plate-012
    say: "Only the food should go in the trash, not the fork and knife. Take those off the plate first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [multi-sentence, description-first]
  - id: plate-013
    say: "The cutlery must be removed from the plate before it is emptied."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, passive]
  - id: plate-014
    say: "take utensils off plate first"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [terse, synonym]
  - id: plate-015
    say: "Ok so the robot picked up the plate and tipped everything into the bin, including the fork and the knife, which obviously we want to keep, so before it empties the plate it should take the fork and knife off and put them aside."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [rambling, third-person, description-first]
  - id: plate-016
    say: "Make sure you take the silverware of the plate before emptying it."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [make-sure, synonym, typo]
  - id: plate-017
    say: "First remove fork and knife, then throw the leftovers away."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [first-then, non-native]
  - id: plate-018
    say: "It threw away the utensils. It needs to take them off the plate before it tips the plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, description-first, multi-sentence]
  - id: plate-019
    say: "No!! Not the cutlery! Take it off before you dump the plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [annoyed, multi-sentence]
  - id: plate-020
    say: "Before you tip the plate into the bin, take the fork and knife off it."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [before, synonym]
  - id: plate-021
    say: "remove the cutlry frist"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [typo, terse]
  - id: plate-022
    say: "That was bad."
    expect: refuse
    alternatives: []
    tags: [refuse, vague]
  - id: plate-023
    say: "Please take the knife and the fork off the plate before throwing the food away."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [polite, before]
  - id: plate-024
    say: "You should have taken the fork and knife off the plate first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [you-should-have]
  - id: plate-025
    say: "The cutlery is not trash. Remove cutlery from plate before empty into trash."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [non-native, multi-sentence, description-first]
  - id: plate-026
    say: "Take off the utensils before emptying the plate in the garbge."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [synonym, before, typo]
  - id: plate-027
    say: "Next time you clear the plate, grab the silverware off it first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [names-task, next-time, synonym]
  - id: plate-028
    say: "The knife fell in the trash, take it off the plate first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives: []
    tags: [knife-only, description-first]
  - id: plate-029
    say: "the part where you dump the plate - before that, take the fork and knife off"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [relative-clause]
  - id: plate-030
    say: "Take the cutlery from the plate before you throw the rest away."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [before]
  - id: plate-031
    say: "it shouldnt throw the silverware out, it should take it off the plate first"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, typo, description-first]
  - id: plate-032
    say: "Instead of dumping everything, take the fork and the knife off first and then empty the plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [instead-of, first-then]
  - id: plate-033
    say: "Remove the fork and knife from the plate prior to emptying it into the trash bin."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [formal]
  - id: plate-034
    say: "Cutlery off first!"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [terse]
  - id: plate-035
    say: "Please, before you empty the plate, take away the fork and knife."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [non-native, polite, before]
  - id: plate-036
    say: "Wait, you threw out the fork and the knife. Those have to come off the plate before it goes in the trash."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [multi-sentence, description-first]
  - id: plate-037
    say: "From now on, always remove the cutlery before emptying a plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [from-now-on, generalizing]
  - id: plate-038
    say: "take the knife off the plate before u empty it"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives: []
    tags: [knife-only, textspeak]
  - id: plate-039
    say: "You emptied the plate with the cutlery still on it."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [described-failure]
  - id: plate-040
    say: "The fork and knife should be set aside before the plate is emptied."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, passive, synonym]
  - id: plate-041
    say: "Try again."
    expect: refuse
    alternatives: []
    tags: [refuse, vague, terse]
  - id: plate-042
    say: "Take the silverware off befroe you tip the plate out."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [synonym, typo]
  - id: plate-043
    say: "Separate the cutlery from the plate first, then dump the food."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [first-then, synonym]
  - id: plate-044
    say: "The utensils shouldn't go in the trash. Take them off the plate beforehand."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [multi-sentence, description-first]
  - id: plate-045
    say: "Before dumping, take off fork and knife, pls thx"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [textspeak, before]
  - id: plate-046
    say: "I don't want the fork and knife thrown away, please take them off before emptying the plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [description-first, polite]
  - id: plate-047
    say: "It should remove the silverware from the plate before emptying it into the bin."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, synonym]
  - id: plate-048
    say: "Clearing the plate means only the food goes in the bin. Take the cutlery off first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [names-task, multi-sentence]
  - id: plate-049
    say: "Take teh fork and knife off of the plate, then dump it."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [first-then, typo]
  - id: plate-050
    say: "remove the forks and knives before putting the scraps in the trash"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [synonym, generalizing]
  - id: plate-051
    say: "The robot dumped the cutlery with the food in the bin. Remove the cutlery before emptying."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, description-first, multi-sentence]
  - id: plate-052
    say: "before emptyng the plate into trash take off the utensills"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [typo, before]
  - id: plate-053
    say: "Lift the fork and knfie off the plate before tipping it."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [synonym, typo]
  - id: plate-054
    say: "you lost the cutlery in the bin. next time take it off the plate before you empty it."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [description-first, multi-sentence, next-time]
  - id: plate-055
    say: "The knife and fork are not garbage, robot, take them off first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [description-first, informal]
  - id: plate-056
    say: "I would like you to take of the cutlery before emptying the plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [polite, typo]
  - id: plate-057
    say: "Dont dump the fork and knife, remove them from the plate first"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [typo, dont-x-y]
  - id: plate-058
    say: "Hmm, the silverware got thrown out too. Take the silverware off the plate first next time."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [multi-sentence, description-first, next-time]
  - id: plate-059
    say: "Fork and knife go off the plate before you through the food out."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [synonym, typo]
  - id: plate-060
    say: "Put the knife and fork aside before the plate gets emptied."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [synonym, passive]
