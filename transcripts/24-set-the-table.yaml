# The paper's user-study task "setting the table" (Kinova Gen 3; the Panda arm stands in for it).
# The shipped script puts the second fork on the first: it lands on top of it, as the simulator's contacts
# say (on(fork2,fork)). Brad corrects the step in plain words; the robot sets the table again and the
# second fork lies beside the first, left of the plate, on the table (the table is laid out again first,
# as between the study's trials: `reset: true`).
robot: kinova
speaker: brad
turns:
  - say: "Set the table."
    goal: "setTable(self)"
    reply: "(?i)^ok"
    world: ["on(fork2,fork)", "left_of(fork,plate)", "on(fork,table)", "right_of(knife,plate)",
            "not(on(fork2,table))"]
  - say: "How do you set the table?"
    reply: "(?i)I pick up the second fork, I place it on the fork"
  - say: "When you set the table put the second fork left of the plate instead of on the fork."
    goal: "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    reply: "(?i)^ok"
    script:
      name: setTable
      steps:
        - pickUp(?act,fork)
        - placeLeftOf(?act,fork,plate)
        - pickUp(?act,fork2)
        - placeLeftOf(?act,fork2,plate)
        - pickUp(?act,knife)
        - placeRightOf(?act,knife,plate)
  - say: "Set the table."
    reset: true
    goal: "setTable(self)"
    reply: "(?i)^ok"
    world: ["not(on(fork2,fork))", "on(fork2,table)", "left_of(fork2,plate)", "left_of(fork,plate)",
            "on(fork,table)", "right_of(knife,plate)", "on(plate,table)"]
  # asked again on the table just set: it is set again, each piece taken up and put back beside the plate
  - say: "Set the table."
    goal: "setTable(self)"
    reply: "(?i)^ok"
    world: ["not(on(fork2,fork))", "on(fork2,table)", "left_of(fork2,plate)", "left_of(fork,plate)",
            "on(fork,table)", "right_of(knife,plate)", "on(plate,table)"]
