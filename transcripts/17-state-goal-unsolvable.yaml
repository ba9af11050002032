# A state goal no plan reaches: as shipped, no action says it leaves the robot holding anything, so
# nothing can make Brad hold the knife. The planner's answer is said, and nothing runs.
robot: pr2
speaker: brad
turns:
  - say: "Make sure I am holding the knife."
    goal: "holding(brad,knife)"
    reply: "^I know no way to make you hold the knife\\.$"
    world: ["on(knife,table)", "not(holding(self,knife))", "not(holding(brad,knife))"]
    belief: ["not(holding(brad,knife))"]
  - say: "Why?"
    reply: "^I know no way to make you hold the knife\\.$"
  - say: "I want the mug on the plate."
    goal: "on(mug,plate)"
    reply: "^I know no way to make sure that the mug is on the plate\\.$"
    world: ["not(on(mug,plate))"]
