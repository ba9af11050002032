# Teaching over several turns (DIARC's main way): each instruction is performed as a demonstration and
# recorded; "that is how you wave" teaches it (checked like any change). The new verb comes from the
# teaching itself; the robot says it back in its own words, knows it, forgets it and gets it back.
robot: nao
speaker: brad
turns:
  - say: "Hello Nao."
    goal: "greet(self)"
    reply: "^Hello, Brad\\.$"
  - say: "Do you know how to wave?"
    goal: "knowsHow(self,wave(self))"
    reply: "^No, I do not know how to wave\\.$"
  - say: "Okay, I will teach you how to wave."
    goal: "beginLearning(self,wave(self))"
    reply: "^Ok\\. Show me how to wave\\.$"
  - say: "First, raise your right arm."
    goal: "raise(self,right_arm)"
    reply: "^Ok\\.$"
    world: ["raised(self,right_arm)"]
  - say: "Then please lower your right arm."
    goal: "lower(self,right_arm)"
    reply: "^Ok\\.$"
    world: ["not(raised(self,right_arm))"]
  - say: "Next, raise your right arm again."
    goal: "raise(self,right_arm)"
    reply: "^Ok\\.$"
  - say: "Finally lower your right arm."
    goal: "lower(self,right_arm)"
  - say: "That is how you wave."
    goal: "endLearning(self,wave(self))"
    reply: "^Ok\\. Now I know how to wave\\.$"
    script:
      name: wave
      params: [{act: agent}]
      steps: ["raise(?act,right_arm)", "lower(?act,right_arm)", "raise(?act,right_arm)", "lower(?act,right_arm)"]
  - say: "Can you wave?"
    goal: "knowsHow(self,wave(self))"
    reply: "^Yes, I know how to wave\\.$"
  - say: "Wave."
    goal: "wave(self)"
    reply: "^Ok\\.$"
    world: ["not(raised(self,right_arm))"]
  - say: "Describe how to wave."
    reply: "^To wave I raise my right arm, I lower my right arm, I raise my right arm, and I lower my right arm\\.$"
  - say: "Forget how to wave."
    goal: "forgetAction(self,wave)"
    reply: "^Ok\\. I no longer know how to wave\\.$"
  - say: "Do you know how to wave?"
    reply: "^No, I do not know how to wave\\.$"
  - say: "Undo that."
    reply: "^Ok\\. I undid"
  - say: "Do you know how to wave?"
    reply: "^Yes, I know how to wave\\.$"
  - say: "Thank you."
    goal: "thank(self)"
    reply: "^You are welcome, Brad\\.$"
