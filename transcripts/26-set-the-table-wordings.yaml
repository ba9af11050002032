# Setting the table: other ways a study participant might put the correction, each understood as the same
# change (the stored script is the same after each; "undo that" goes back to the shipped one in between).
# The last is then carried out: the second fork lies left of the plate, beside the first, not on it.
robot: kinova
speaker: brad
turns:
  - say: "When you set the table, replace put the second fork on the fork with put the second fork to the left of the plate."
    goal: "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    reply: "(?i)^ok"
    script: {name: setTable, steps: ["pickUp(?act,fork)", "placeLeftOf(?act,fork,plate)", "pickUp(?act,fork2)", "placeLeftOf(?act,fork2,plate)", "pickUp(?act,knife)", "placeRightOf(?act,knife,plate)"]}
  - say: "Undo that."
    goal: "undo(self)"
    reply: "(?i)^ok\\. I undid the last change"
    script: {name: setTable, steps: ["pickUp(?act,fork)", "placeLeftOf(?act,fork,plate)", "pickUp(?act,fork2)", "placeOn(?act,fork2,fork)", "pickUp(?act,knife)", "placeRightOf(?act,knife,plate)"]}
  - say: "When you set the table place the second fork to the left of the plate rather than on top of the fork."
    goal: "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    reply: "(?i)^ok"
    script: {name: setTable, steps: ["pickUp(?act,fork)", "placeLeftOf(?act,fork,plate)", "pickUp(?act,fork2)", "placeLeftOf(?act,fork2,plate)", "pickUp(?act,knife)", "placeRightOf(?act,knife,plate)"]}
  - say: "Undo that."
    goal: "undo(self)"
    reply: "(?i)^ok\\. I undid the last change"
    script: {name: setTable, steps: ["pickUp(?act,fork)", "placeLeftOf(?act,fork,plate)", "pickUp(?act,fork2)", "placeOn(?act,fork2,fork)", "pickUp(?act,knife)", "placeRightOf(?act,knife,plate)"]}
  - say: "Instead of putting the second fork on the fork, put it to the left of the plate when you set the table."
    goal: "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    reply: "(?i)^ok"
    script: {name: setTable, steps: ["pickUp(?act,fork)", "placeLeftOf(?act,fork,plate)", "pickUp(?act,fork2)", "placeLeftOf(?act,fork2,plate)", "pickUp(?act,knife)", "placeRightOf(?act,knife,plate)"]}
  - say: "Undo that."
    goal: "undo(self)"
    reply: "(?i)^ok\\. I undid the last change"
    script: {name: setTable, steps: ["pickUp(?act,fork)", "placeLeftOf(?act,fork,plate)", "pickUp(?act,fork2)", "placeOn(?act,fork2,fork)", "pickUp(?act,knife)", "placeRightOf(?act,knife,plate)"]}
  - say: "When you lay the table put the other fork on the left of the plate instead of putting the other fork on top of the fork."
    goal: "modifyAction(setTable(self),replace(placeLeftOf(self,fork2,plate),placeOn(self,fork2,fork)),step())"
    reply: "(?i)^ok"
    script: {name: setTable, steps: ["pickUp(?act,fork)", "placeLeftOf(?act,fork,plate)", "pickUp(?act,fork2)", "placeLeftOf(?act,fork2,plate)", "pickUp(?act,knife)", "placeRightOf(?act,knife,plate)"]}
  - say: "Set the table."
    goal: "setTable(self)"
    reply: "(?i)^ok"
    world: ["not(on(fork2,fork))", "on(fork2,table)", "left_of(fork2,plate)", "left_of(fork,plate)", "right_of(knife,plate)"]
