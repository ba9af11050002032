# Modifications feed planning at once: with the effect "after you pick up the knife you are holding
# it" the next plan picks the knife up and hands it over; with the effect removed again the planner no
# longer finds a way.
robot: pr2
speaker: brad
turns:
  - say: "Brad should have the knife."
    goal: "holding(brad,knife)"
    reply: "^I know no way to make you hold the knife\\.$"
    world: ["not(holding(brad,knife))"]
  - say: "After you pick up the knife you are holding the knife."
    goal: "modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))"
    reply: "(?i)^ok"
    script:
      name: pickUp
      post: ["holding(?act1,?obj)"]
  - say: "Brad should have the knife."
    goal: "holding(brad,knife)"
    reply: "^I will pick up the knife and then hand it to you\\.$"
    world: ["holding(brad,knife)", "not(holding(self,knife))"]
    belief: ["holding(brad,knife)"]
  - say: "After you pick up the knife, do not assume that you are holding the knife."
    goal: "modifyAction(pickUp(self,knife),remove(holding(self,knife)),post-condition(success))"
    reply: "(?i)^ok"
    script:
      name: pickUp
      post: []
  - say: "Make sure I am holding the mug."
    goal: "holding(brad,mug)"
    reply: "^I know no way to make you hold the mug\\.$"
    world: ["not(holding(brad,mug))", "not(holding(self,mug))"]
