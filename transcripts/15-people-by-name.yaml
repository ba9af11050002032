# People are known by name from the robot configuration, the scene and the transcript, not a fixed list:
# Ravenna stands at the table in this scene and is spoken of; Quinn only speaks. Asked how to do something
# for nobody named, the robot says "someone" and "something".
robot: pr2
speaker: brad
scene:
  people: {brad: [-0.4, -0.8], ravenna: [0.3, -0.8]}
turns:
  - say: "Pass the knife to ravenna."
    goal: "pass(self,ravenna,knife)"
    reply: "^Ok\\.$"
  - say: "Describe how to pass Ravenna the knife."
    reply: "^To pass Ravenna the knife, I find it, I grab it, I move it up, I move it forward, and I release it\\.$"
  - say: "Hello robot."
    speaker: quinn
    goal: "greet(self)"
    reply: "^Hello, Quinn\\.$"
  - say: "Do you know how to pass me the cup?"
    speaker: quinn
    goal: "knowsHow(self,pass(self,quinn,cup))"
    reply: "^Yes, I know how to pass you the cup\\.$"
  - say: "Tell me how to hand over the knife."
    speaker: quinn
    reply: "^To hand someone the knife, I locate that person, I move it toward that person, that person grabs it, and I release it\\. Before I start, I must be holding the knife\\."
  - say: "Describe passing."
    reply: "^To pass someone something, I find it, I grab it, I move it up, I move it forward, and I release it\\.$"
