# A correction written the way the study's participants wrote theirs: what went wrong first, a typo, no
# "when you ..." (the task is the one just done). The robot says back what it understood and asks; nothing
# is stored until "yes"; then the task is done right in the physics.
robot: kinova
speaker: brad
turns:
  - say: "Set the table."
    goal: "setTable(self)"
    world: ["on(fork2,fork)"]
  - say: "u piled the forks up! the 2nd fork goes next to teh plate"
    reply: "^When I set the table, should I put the second fork left of the plate instead of .*\\?$"
    script:
      name: setTable
      steps: ["pickUp(?act,fork)", "placeLeftOf(?act,fork,plate)", "pickUp(?act,fork2)",
              "placeOn(?act,fork2,fork)", "pickUp(?act,knife)", "placeRightOf(?act,knife,plate)"]
  - say: "yes"
    reply: "^Ok\\."
    script:
      name: setTable
      steps: ["pickUp(?act,fork)", "placeLeftOf(?act,fork,plate)", "pickUp(?act,fork2)",
              "placeLeftOf(?act,fork2,plate)", "pickUp(?act,knife)", "placeRightOf(?act,knife,plate)"]
  - say: "Set the table."
    reset: true
    goal: "setTable(self)"
    world: ["not(on(fork2,fork))", "left_of(fork2,plate)", "right_of(knife,plate)"]
  - say: "Put everything back, please."      # the scene laid out again, by voice as by /reset
    reply: "^Ok\\. Everything is back where it was at the start\\.$"
    world: ["not(left_of(fork2,plate))", "not(left_of(fork,plate))"]
  - say: "Clear the plate."
    reset: true
    goal: "clearPlate(self)"
  - say: "no no, take the silverware off the plate first, then dump it into the trash"
    reply: "^When I clear the plate, should I take the cutlery off the plate before I empty it into the trash bin\\?$"
  - say: "no"
    reply: "^Ok, I will leave it as it is\\.$"
    script:
      name: clearPlate
      steps: ["findObj(?act,plate)", "emptyInto(?act,plate,trash_bin)"]
