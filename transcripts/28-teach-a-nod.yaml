# DIARC's best-known test dialogue: teaching the nao to nod step by step. "Look up" and "look down" are
# raising and lowering the head (the lexicon's frames that fix the body part); each step is performed
# on the neck in the physics and recorded; the robot says the lesson back in the same words.
robot: nao
speaker: brad
turns:
  - say: "Do you know how to nod?"
    goal: "knowsHow(self,nod(self))"
    reply: "^No, I do not know how to nod\\.$"
  - say: "Can you look up?"
    goal: "knowsHow(self,raise(self,head))"
    reply: "^Yes, I know how to look up\\.$"
  - say: "I will teach you how to nod."
    goal: "beginLearning(self,nod(self))"
    reply: "^Ok\\. Show me how to nod\\.$"
  - say: "Look up."
    goal: "raise(self,head)"
    reply: "^Ok\\.$"
    world: ["raised(self,head)"]
  - say: "Look down."
    goal: "lower(self,head)"
    reply: "^Ok\\.$"
    world: ["not(raised(self,head))"]
  - say: "That is how you nod."
    goal: "endLearning(self,nod(self))"
    reply: "^Ok\\. Now I know how to nod\\.$"
    script:
      name: nod
      params: [{act: agent}]
      steps: ["raise(?act,head)", "lower(?act,head)"]
  - say: "Describe how to nod."
    reply: "^To nod I look up and I look down\\.$"
  - say: "Do you know how to nod?"
    goal: "knowsHow(self,nod(self))"
    reply: "^Yes, I know how to nod\\.$"
  - say: "Raise your head."
    goal: "raise(self,head)"
    reply: "^Ok\\.$"
    world: ["raised(self,head)", "not(raised(self,arms))"]
  - say: "Nod."
    goal: "nod(self)"
    reply: "^Ok\\.$"
    world: ["not(raised(self,head))", "standing(self)"]
  - say: "Forget how to nod."
    goal: "forgetAction(self,nod)"
    reply: "^Ok\\. I no longer know how to nod\\.$"
  - say: "Okay, I will teach you how to nod."
    goal: "beginLearning(self,nod(self))"
    reply: "^Ok\\. Show me how to nod\\.$"
  - say: "First, look up."
    goal: "raise(self,head)"
    reply: "^Ok\\.$"
    world: ["raised(self,head)"]
  - say: "Then look down."
    goal: "lower(self,head)"
    reply: "^Ok\\.$"
    world: ["not(raised(self,head))"]
  - say: "That's how you nod."
    goal: "endLearning(self,nod(self))"
    reply: "^Ok\\. Now I know how to nod\\.$"
    script:
      name: nod
      steps: ["raise(?act,head)", "lower(?act,head)"]
  - say: "Tilt your head up."
    goal: "raise(self,head)"
    world: ["raised(self,head)"]
  - say: "Please nod."
    goal: "nod(self)"
    reply: "^Ok\\.$"
    world: ["not(raised(self,head))"]
