# Clearing the plate: other ways a study participant might put the correction ("the fork and the knife",
# "the silverware", "the cutlery" all name the cutlery on the plate), each understood as the same change;
# "undo that" goes back to the shipped script in between. The last is then carried out: the fork and the
# knife stay on the table, the leftovers go into the trash.
robot: kinova
speaker: brad
scene:
  objects:
    plate: [-0.15, 0.0]
    fork: [-0.15, 0.06]
    knife: [-0.15, -0.06]
    bread: [-0.09, 0.0]
    cheese: [-0.06, 0.032]
    carrot: [-0.065, -0.03]
    trash_bin: [-0.30, 0.36]
turns:
  - say: "When you clear the plate make sure you take the silverware off the plate before you tip it into the trash can."
    goal: "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    reply: "(?i)^ok"
    script: {name: clearPlate, steps: ["findObj(?act,plate)", "takeOff(?act,cutlery,plate)", "emptyInto(?act,plate,trash_bin)"]}
  - say: "Undo that."
    goal: "undo(self)"
    reply: "(?i)^ok\\. I undid the last change"
    script: {name: clearPlate, steps: ["findObj(?act,plate)", "emptyInto(?act,plate,trash_bin)"]}
  - say: "Take the cutlery off the plate before you dump the plate in the garbage when you clear the plate."
    goal: "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    reply: "(?i)^ok"
    script: {name: clearPlate, steps: ["findObj(?act,plate)", "takeOff(?act,cutlery,plate)", "emptyInto(?act,plate,trash_bin)"]}
  - say: "Undo that."
    goal: "undo(self)"
    reply: "(?i)^ok\\. I undid the last change"
    script: {name: clearPlate, steps: ["findObj(?act,plate)", "emptyInto(?act,plate,trash_bin)"]}
  - say: "When you clear the plate, before you empty the plate into the bin, take the knife and fork off the plate."
    goal: "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    reply: "(?i)^ok"
    script: {name: clearPlate, steps: ["findObj(?act,plate)", "takeOff(?act,cutlery,plate)", "emptyInto(?act,plate,trash_bin)"]}
  - say: "Undo that."
    goal: "undo(self)"
    reply: "(?i)^ok\\. I undid the last change"
    script: {name: clearPlate, steps: ["findObj(?act,plate)", "emptyInto(?act,plate,trash_bin)"]}
  - say: "When you clean the plate you should take the fork and knife off of the plate before you empty it in the trash."
    goal: "modifyAction(clearPlate(self),insert(takeOff(self,cutlery,plate)),step(before(emptyInto(self,plate,trash_bin))))"
    reply: "(?i)^ok"
    script: {name: clearPlate, steps: ["findObj(?act,plate)", "takeOff(?act,cutlery,plate)", "emptyInto(?act,plate,trash_bin)"]}
  - say: "Clear the plate."
    goal: "clearPlate(self)"
    reply: "(?i)^ok"
    world: ["on(fork,table)", "on(knife,table)", "not(in(fork,trash_bin))", "not(in(knife,trash_bin))",
            "in(bread,trash_bin)", "in(cheese,trash_bin)", "in(carrot,trash_bin)", "on(plate,table)"]
