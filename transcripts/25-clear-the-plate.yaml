# The paper's user-study task "clearing the plate" (Kinova Gen 3; the Panda arm stands in for it).
# The shipped script empties the plate into the trash with the fork and the knife still on it: they fall
# into the bin with the leftovers (in(fork,trash_bin), as the simulator's bodies say). Brad tells the robot
# to take them off first; with the table laid out again (`reset: true`), the robot takes the fork and
# the knife off, puts them down beside the plate, and only the leftovers go into the trash.
robot: kinova
speaker: brad
scene:
  objects:
    plate: [-0.15, 0.0]
    fork: [-0.15, 0.06]          # on the plate: built resting on it
    knife: [-0.15, -0.06]
    bread: [-0.09, 0.0]
    cheese: [-0.06, 0.032]
    carrot: [-0.065, -0.03]
    trash_bin: [-0.30, 0.36]
turns:
  - say: "Clear the plate."
    goal: "clearPlate(self)"
    reply: "(?i)^ok"
    world: ["in(fork,trash_bin)", "in(knife,trash_bin)", "in(bread,trash_bin)", "in(cheese,trash_bin)",
            "in(carrot,trash_bin)", "on(plate,table)", "not(holding(self,plate))"]
  - say: "When you clear the plate take the fork and the knife off the plate before you empty it into the trash."
    goal: "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    reply: "(?i)^ok"
    script:
      name: clearPlate
      steps:
        - findObj(?act,plate)
        - takeOff(?act,cutlery,plate)
        - emptyInto(?act,plate,trash_bin)
  - say: "Clear the plate."
    reset: true
    goal: "clearPlate(self)"
    reply: "(?i)^ok"
    world: ["not(in(fork,trash_bin))", "not(in(knife,trash_bin))", "on(fork,table)", "on(knife,table)",
            "in(bread,trash_bin)", "in(cheese,trash_bin)", "in(carrot,trash_bin)", "on(plate,table)"]
