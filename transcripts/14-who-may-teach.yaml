# Only a supervisor teaches. A lesson another speaker interrupts, or one that is stopped, stores nothing,
# and the teacher is told with the next reply. Andy is a user (robots/nao.yaml makes Brad the supervisor).
robot: nao
speaker: brad
roles: {andy: user}
turns:
  - say: "I will teach you how to wave."
    speaker: andy
    goal: "beginLearning(self,wave(self))"
    reply: "^Sorry, Andy, only a supervisor can change how I do things\\.$"
  - say: "Raise your right arm."                    # an order from Andy is just an order
    speaker: andy
    reply: "^Ok\\.$"
  - say: "Lower your right arm."
    speaker: andy
  - say: "I will teach you how to wave."
    reply: "^Ok\\. Show me how to wave\\.$"
  - say: "Raise your right arm."
    reply: "^Ok\\.$"
  - say: "Crouch."                                  # Andy interrupts the lesson
    speaker: andy
    reply: "^Ok\\.$"
  - say: "Stand up."
    goal: "standUp(self)"
    reply: "^I dropped the lesson on how to wave, because Andy asked me to do something else; none of it was stored\\. Ok\\.$"
  - say: "That is how you wave."
    reply: "^I was not learning anything"
  - say: "Do you know how to wave?"
    reply: "^No, I do not know how to wave\\.$"
  - say: "Let me teach you how to wave."
    reply: "^Ok\\. Show me how to wave\\.$"
  - say: "Raise your left arm."
    reply: "^Ok\\.$"
  - say: "Stop teaching."
    goal: "stopLearning(self)"
    reply: "^Ok, I forgot the lesson on how to wave; I did not store any of it\\.$"
  - say: "That is how you wave."
    reply: "^I was not learning anything"
  - say: "I will teach you how to wave."
    reply: "^Ok\\."
  - say: "That is how you wave."                    # no steps yet: the lesson stays open
    reply: "^You have not shown me any steps of how to wave yet\\.$"
  - say: "Raise your left arm."
  - say: "Lower your left arm."
  - say: "That is how you wave."
    reply: "^Ok\\. Now I know how to wave\\.$"
    script:
      name: wave
      steps: ["raise(?act,left_arm)", "lower(?act,left_arm)"]
