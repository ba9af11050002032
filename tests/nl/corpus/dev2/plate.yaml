# Written by helper C (a writer blind to the project's code) as a second development set; frozen test data: do not edit.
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
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [before]
  - id: plate-002
    say: "You threw away the cutlery! Remove the cutlery from the plate before emptyin it."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [description-first, multi-sentence, typo]
  - id: plate-003
    say: "The robot should take the silverware off the plate before tipping it into the bin."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, synonym]
  - id: plate-004
    say: "Before you dump the plate, take off the utensiles."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [before, synonym, typo]
  - id: plate-005
    say: "you threw the fork and knife in the trash. take them off first next time"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [description-first, multi-sentence, next-time]
  - id: plate-006
    say: "When you clear the plate, remove the knife and fork first, then empty it into the trash."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [names-task, first-then]
  - id: plate-007
    say: "Take off the cutlery befor emptying the plate into the trash bin."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [before, typo]
  - id: plate-008
    say: "dont throw away the silverwear!! take it off the plate first"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [typo, dont, annoyed]
  - id: plate-009
    say: "The knife and fork should be removed from the plate before the plate is emptied."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [formal, third-person]
  - id: plate-010
    say: "I only wanted the food thrown away, not the cutlery. Take the cutlery off first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [reason, multi-sentence]
  - id: plate-011
    say: "Insert a step before emptyInto: take the cutlery off the plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [technical]
  - id: plate-012
    say: "It needs to pick the fork and the knife off the plate before emptying it."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, synonym]
  - id: plate-013
    say: "Next time, take the utinsels off before you tip the plate into the trash."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [next-time, synonym, typo]
  - id: plate-014
    say: "Please remove the knife from the plate before you empty it."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives: []
    tags: [polite, knife-only]
  - id: plate-015
    say: "Oh no, my fork and knife are in the garbage now. Remove them from the plate first next time."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [description-first, multi-sentence, next-time]
  - id: plate-016
    say: "first take the fork and knife of the plate, then empty it"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [typo, first-then]
  - id: plate-017
    say: "The part where you empty the plate should come after you take the cutlery off."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [relative-clause, after]
  - id: plate-018
    say: "You dumped everything, including the cutlery, into the bin."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [implied-fix, description-first]
  - id: plate-019
    say: "Take the silverware off before throwing the left overs away."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [synonym, typo]
  - id: plate-020
    say: "Clearing the plate means throwing away the food, not the cutlery. Take the cutlery off the plate before emptying it."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [names-task, reason, multi-sentence]
  - id: plate-021
    say: "It should of took the knife and fork off first"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [typo, third-person]
  - id: plate-022
    say: "It has to make sure the cutlery is off the plate before it empties it into the trash."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [make-sure, third-person]
  - id: plate-023
    say: "Before emptying the plate, pls take off the fork and the knfie."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [before, polite, typo, text-speak]
  - id: plate-024
    say: "take the utensils of the plate b4 u dump it"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [text-speak, typo]
  - id: plate-025
    say: "Would you please remove the fork and knife from the plate prior to emptying it into the rubbish bin?"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [formal, polite, synonym]
  - id: plate-026
    say: "The robot threw out the cutlery along with the food. It must remove the cutlery from the plate first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, description-first, multi-sentence]
  - id: plate-027
    say: "Take the knife off the plate before emptying it, it's a good knife."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives: []
    tags: [knife-only, reason]
  - id: plate-028
    say: "Don't empty the plate with the fork and knife still on it. Take them off first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [dont, multi-sentence]
  - id: plate-029
    say: "Remove cutlery from plate, then empty plate into trash bin."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [technical, terse, first-then]
  - id: plate-030
    say: "The cutlery went in the bin with the leftovers."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [implied-fix, description-first]
  - id: plate-031
    say: "Pick up the fork and the knife form the plate before you tip it out."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [synonym, before, typo]
  - id: plate-032
    say: "the fork n knife shouldnt go in the trash, take them off the plate before u empty it"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [teen, text-speak, typo]
  - id: plate-033
    say: "I want the fork and knife saved, not thrown away: take them off before emptying the plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [outcome-only, reason]
  - id: plate-034
    say: "When clearing the plate, the utensils need to be taken off first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [names-task, third-person]
  - id: plate-035
    say: "Add a step before emptying into the trash: take off the fork and knife."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [technical]
  - id: plate-036
    say: "You threw the silverware away. You should have taken it off the plate first."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [description-first, you-should-have, multi-sentence]
  - id: plate-037
    say: "Pleas remove the forks and knifes from the plate before emptyng it"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [typo]
  - id: plate-038
    say: "It is tipping the cutlery into the trash. It has to take the cutlery off the plate before tipping."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [third-person, description-first, multi-sentence]
  - id: plate-039
    say: "Take the fork and knife off the plate and put them on the table, then empty it."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [first-then]
  - id: plate-040
    say: "the knife was thrown away. take it off before dumping the plate"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives: []
    tags: [knife-only, description-first, multi-sentence]
  - id: plate-041
    say: "Before you throw out the food, remove the cutlrey."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [before, typo]
  - id: plate-042
    say: "The robot should take the cutlery off first, otherwise it gets thrown away with the food."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [reason, third-person]
  - id: plate-043
    say: "Those were my good fork and knife! They went right into the trash with the food."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [implied-fix, description-first, multi-sentence, annoyed]
  - id: plate-044
    say: "Ugh, you just binned the cutlery. Take it off the plate before you empty it!"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [annoyed, description-first, multi-sentence]
  - id: plate-045
    say: "Why is the silverware in the bin? It was still on the plate when you tipped it."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [implied-fix, description-first, multi-sentence, question]
  - id: plate-046
    say: "The knife and fork must not end up in the trash bin; they should be taken off the plate before it is emptied."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [formal, reason]
  - id: plate-047
    say: "take the cutlery off b4 emptying, and put it back on the plate after so I can use it again"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(placeOn(self,cutlery,plate)),step(after(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(placeOn(self,cutlery,plate)),step(after(emptyInto(self,plate,trash_bin))))"]
    tags: [two-corrections, text-speak, reason]
  - id: plate-048
    say: "Prior to the emptyInto step, take the utensils off the plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [technical]
  - id: plate-049
    say: "It should remove the knife before it empties the plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives: []
    tags: [knife-only, third-person]
  - id: plate-050
    say: "You forgot to take the fork and the knife off the plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [implied-fix, description-first]
  - id: plate-051
    say: "The sequence should be: find the plate, take the cutlery off, empty it into the trash."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [technical]
  - id: plate-052
    say: "Take off the stuff that isn't food, the fork and knife, before emptying the plate."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [position-ref, synonym]
  - id: plate-053
    say: "That's not right."
    expect: refuse
    alternatives: []
    tags: [refuse]
  - id: plate-054
    say: "Do it properly this time."
    expect: refuse
    alternatives: []
    tags: [refuse]
  - id: plate-055
    say: "Hmm, no."
    expect: refuse
    alternatives: []
    tags: [refuse]
  - id: plate-056
    say: "Empty the plate only after you've taken the fork and knife off."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [after]
  - id: plate-057
    say: "The arm should take the cutlery off of the plate, then throw away the leftovers."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [polite, first-then, third-person]
  - id: plate-058
    say: "Before you clear the plate into the bin, take off the silverware so it doesn't get thrown out."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [names-task, reason, before]
  - id: plate-059
    say: "The knife and the fork on the plate need to come off before the plate gets emptied."
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"
      - "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [position-ref, third-person]
  - id: plate-060
    say: "take of the cutlary before u tip the plate into the bin"
    expect:
      - "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    alternatives:
      - ["modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
      - ["modifyAction(clearPlate(self),insert(takeOff(self,knife,plate)),step(before(emptyInto(self,plate,trash_bin))))", "modifyAction(clearPlate(self),insert(takeOff(self,fork,plate)),step(before(emptyInto(self,plate,trash_bin))))"]
    tags: [typo, text-speak]
