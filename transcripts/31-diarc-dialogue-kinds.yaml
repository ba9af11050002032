# The kinds of utterance DIARC's own tests put to its two naos, said again in other words: greeting and
# thanking by name, polite requests and bare verbs ("could you please stand", "stand"), verbs the robots
# never heard ("walk forward", "turn right", said to be unknown and teachable), a name at the end, both
# arms, teaching a two-robot skill with another opener and recalling it, steps at once refused with the
# robot and the reason that refused them, and forgetting; a name asked, trust, can-by-name, everyone at
# once, "lower it" for the arm just raised, "do it again". Nothing here is a sentence of those tests.
robots: {dempster: nao, shafer: nao}
speaker: brad
turns:
  - say: "Hello Shafer."
    reply: "^Shafer: Hello, Brad\\.$"
  - say: "Could you please stand?"
    goal: "standUp(self)"
    reply: "^Shafer: Ok\\.$"
    world: ["standing(shafer)"]
  - say: "Please walk forward."
    reply: "^Shafer: Sorry, I don't understand the word 'walk': I do not know how to walk forward\\. You can teach me: say 'I will teach you how to walk forward'\\.$"
  - say: "Could you turn right?"
    goal: "turn(self,right)"
    reply: "^Shafer: Sorry, I do not know how to turn right\\.$"
  - say: "Stop."
    goal: "cancel(self)"
    reply: "^Shafer: Ok, I stopped\\.$"
  - say: "Raise both your hands."
    goal: "raise(self,arms)"
    world: ["raised(shafer,arms)", "not(raised(dempster,arms))"]
  - say: "Now lower each of your arms."
    goal: "lower(self,arms)"
    world: ["not(raised(shafer,arms))"]
  - say: "Crouch, Dempster."
    goal: "crouch(self)"
    reply: "^Dempster: Ok\\.$"
    world: ["crouching(dempster)", "standing(shafer)"]
  - say: "Stand."
    goal: "standUp(self)"
    reply: "^Dempster: Ok\\.$"
    world: ["standing(dempster)"]
  - say: "Nod your head."
    reply: "^Dempster: Sorry, I don't understand the word 'nod': I do not know how to nod my head\\. You can teach me"
  - say: "Dance with shafer."
    reply: "^Dempster: Sorry, I don't understand the word 'dance': I do not know how to dance with Shafer\\. You can teach me"
  - say: "Let me show you how to dance with shafer."
    goal: "beginLearning(self,dance(self,shafer))"
    reply: "^Dempster: Ok\\. Show me how to dance with Shafer\\.$"
  - say: "At the same time, raise your hands and shafer raise your hands."
    world: ["raised(dempster,arms)", "raised(shafer,arms)"]
  - say: "At the same time, lower your hands and shafer lower your hands."
    world: ["not(raised(dempster,arms))", "not(raised(shafer,arms))"]
  - say: "Thats how you dance with shafer."
    goal: "endLearning(self,dance(self,shafer))"
    reply: "^Dempster: Ok\\. Now I know how to dance with Shafer\\.$"
  - say: "What have you just learned?"
    goal: "whatChanged(self)"
    reply: "^Dempster: The last thing I learned was how to dance with Shafer\\.$"
  - say: "Shafer, dance with dempster."
    goal: "dance(self,dempster)"
    reply: "^Shafer: Ok\\.$"
    world: ["not(raised(dempster,arms))", "not(raised(shafer,arms))"]
  - say: "At the same time, raise your arms and dempster raise your legs."
    reply: "^Shafer: Sorry, I cannot raise my arms while Dempster raises .*legs because Dempster cannot raise .*legs: Dempster's body has no way to do that\\.$"
  - say: "At the same time, raise your arms and raise your head."
    reply: "^Shafer: Sorry, I cannot .*: steps done at the same time must be two or more, each by a different robot\\.$"
  - say: "Raise your legs."
    reply: "^Shafer: Sorry, I cannot raise my legs because my body has no way to do that\\.$"
  - say: "Thank you, Dempster."
    goal: "thank(self)"
    reply: "^Dempster: You are welcome, Brad\\.$"
  - say: "Okay, that's it."
    goal: "done(self)"
    reply: "^Dempster: Ok\\. I was not learning anything, so there is nothing to finish\\.$"
  - say: "Forget how to dance with shafer."
    goal: "forgetAction(self,dance)"
    reply: "^Dempster: Ok\\. I no longer know how to dance with someone\\.$"
  - say: "Do you know how to dance with shafer?"
    goal: "knowsHow(self,dance(self,shafer))"
    reply: "^Dempster: No, I do not know how to dance with Shafer\\.$"
  - say: "Dempster, tell shafer to crouch."
    goal: "crouch(shafer)"
    reply: "^Dempster: Ok\\.$"
    world: ["crouching(shafer)", "standing(dempster)"]
  - say: "Ask shafer to stand up."
    goal: "standUp(shafer)"
    reply: "^Dempster: Ok\\.$"
    world: ["standing(shafer)"]
  - say: "Shafer, what is your name?"
    goal: "greet(self,name)"
    reply: "^Shafer: My name is Shafer\\.$"
  - say: "Do you trust me, Shafer?"
    goal: "trusts(self)"
    reply: "^Shafer: Yes, Brad: I believe what you tell me\\.$"
  - say: "Can Dempster crouch?"
    goal: "knowsHow(self,crouch(self))"
    reply: "^Dempster: Yes, I know how to crouch down\\.$"
  - say: "Everyone, raise your arms."
    reply: "^Dempster: Ok\\.\\nShafer: Ok\\.$"
    world: ["raised(dempster,arms)", "raised(shafer,arms)"]
  - say: "Shafer, are your hands up?"
    goal: "queryState(self,raised(self,arms))"
    reply: "^Shafer: Yes\\.$"
  - say: "Dempster and Shafer, lower your arms."
    reply: "^Dempster: Ok\\.\\nShafer: Ok\\.$"
    world: ["not(raised(dempster,arms))", "not(raised(shafer,arms))"]
  - say: "Shafer, raise your right arm."
    world: ["raised(shafer,right_arm)"]
  - say: "Now lower it."
    goal: "lower(self,right_arm)"
    reply: "^Shafer: Ok\\.$"
    world: ["not(raised(shafer,right_arm))"]
  - say: "Do it again, Shafer."
    goal: "lower(self,right_arm)"
    reply: "^Shafer: Ok\\.$"
  - say: "Goodbye, Shafer."
    goal: "greet(self,goodbye)"
    reply: "^Shafer: Goodbye, Brad\\.$"
