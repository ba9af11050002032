# Teaching said the many ways people say it: the opener of a lesson is read from its parts (who, "teach
# you" or "show you", "how to" or "to"), its end from "that's it" or "that's how you do it"; a verb the
# robot never heard is not understood, but the robot says what it would have to be taught; the verb taught
# afterwards is understood with the body part it moves ("nod your head") or its particle left out.
robot: nao
speaker: brad
turns:
  - say: "Walk forward."
    reply: "^Sorry, I don't understand the word 'walk': I do not know how to walk forward\\. You can teach me: say 'I will teach you how to walk forward'\\.$"
  - say: "Rasie your arms."                # a slip: read as corrected, and asked about before it is done
    reply: "^Do you want me to raise my arms\\?$"
    world: ["not(raised(self,arms))"]
  - say: "yes"
    reply: "^Ok\\.$"
    world: ["raised(self,arms)"]
  - say: "Lower your arms."
    goal: "lower(self,arms)"
  - say: "Do you know how to bow?"
    goal: "knowsHow(self,bow(self))"
    reply: "^No, I do not know how to bow\\.$"
  - say: "I want you to learn to bow."
    goal: "beginLearning(self,bow(self))"
    reply: "^Ok\\. Show me how to bow\\.$"
  - say: "Look down."
    goal: "lower(self,head)"
    reply: "^Ok\\.$"
    world: ["not(raised(self,head))"]
  - say: "Then look up."
    goal: "raise(self,head)"
    reply: "^Ok\\.$"
    world: ["raised(self,head)"]
  - say: "Okay, that's it."
    goal: "done(self)"
    reply: "^Ok\\. Now I know how to bow\\.$"
    script:
      name: bow
      params: [{act: agent}]
      steps: ["lower(?act,head)", "raise(?act,head)"]
  - say: "What did I just teach you?"
    goal: "whatChanged(self)"
    reply: "^The last thing I learned was how to bow\\.$"
  - say: "Bow."
    goal: "bow(self)"
    reply: "^Ok\\.$"
  - say: "Thats it."
    goal: "done(self)"
    reply: "^Ok\\. I was not learning anything, so there is nothing to finish\\.$"
  - say: "Let me show you how to clap."
    goal: "beginLearning(self,clap(self))"
    reply: "^Ok\\. Show me how to clap\\.$"
  - say: "Raise both arms."
    goal: "raise(self,arms)"
    world: ["raised(self,arms)"]
  - say: "Now lower both of your arms."
    goal: "lower(self,arms)"
    world: ["not(raised(self,arms))"]
  - say: "That is how you clap."
    goal: "endLearning(self,clap(self))"
    reply: "^Ok\\. Now I know how to clap\\.$"
    script:
      name: clap
      steps: ["raise(?act,arms)", "lower(?act,arms)"]
  - say: "I'm going to teach you to nod."
    goal: "beginLearning(self,nod(self))"
    reply: "^Ok\\. Show me how to nod\\.$"
  - say: "Tilt your head back."
    goal: "raise(self,head)"
  - say: "Tilt your head forward."
    goal: "lower(self,head)"
  - say: "And that's how you do it."
    goal: "done(self)"
    reply: "^Ok\\. Now I know how to nod\\.$"
    script:
      name: nod
      steps: ["raise(?act,head)", "lower(?act,head)"]
  - say: "Nod your head."
    goal: "nod(self)"
    reply: "^Ok\\.$"
    world: ["not(raised(self,head))"]
  - say: "Jump."
    reply: "^Sorry, I don't understand the word 'jump'; if it is something to do, you can teach me: say 'I will teach you how to jump'\\.$"
  - say: "Here is how you jump."
    goal: "beginLearning(self,jump(self))"
    reply: "^Ok\\. Show me how to jump\\.$"
  - say: "Crouch."
    goal: "crouch(self)"
    world: ["crouching(self)"]
  - say: "Stand."
    goal: "standUp(self)"
    world: ["standing(self)"]
  - say: "That's how you jump."
    goal: "endLearning(self,jump(self))"
    reply: "^Ok\\. Now I know how to jump\\.$"
    script:
      name: jump
      steps: ["crouch(?act)", "standUp(?act)"]
  - say: "Describe how to jump."
    reply: "^To jump I crouch down and I stand up\\.$"
  - say: "Raise your legs."
    goal: "raise(self,legs)"
    reply: "^Sorry, I cannot raise my legs because my body has no way to do that\\.$"
  - say: "Why?"
    reply: "^Sorry, I cannot raise my legs because my body has no way to do that\\.$"
  - say: "Oops, sorry."
    goal: "greet(self,apology)"
    reply: "^That is all right, Brad\\.$"
  - say: "My name is Brad."
    reply: "^Sorry, I don't understand the word 'name'\\.$"
  - say: "Let's jump."
    goal: "jump(self)"
    reply: "^Ok\\.$"
