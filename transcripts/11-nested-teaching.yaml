# A lesson inside a lesson: while being taught to serve the knife, the robot is taught to fetch it; the
# inner skill is stored and becomes one step of the outer. Nothing is stored before "that is how ...".
robot: pr2
speaker: brad
turns:
  - say: "I will teach you how to serve me the knife."
    goal: "beginLearning(self,serve(self,brad,knife))"
    reply: "^Ok\\. Show me how to serve you the knife\\.$"
  - say: "Now I will teach you how to fetch the knife."
    goal: "beginLearning(self,fetch(self,knife))"
    reply: "^Ok\\. Show me how to fetch the knife; then we go on with how to serve you the knife\\.$"
  - say: "Find the knife."
    goal: "findObj(self,knife)"
    reply: "^Ok\\.$"
  - say: "Then grab it."
    goal: "graspObj(self,knife)"
    reply: "^Ok\\.$"
    world: ["holding(self,knife)"]
  - say: "That is how you fetch the knife."
    goal: "endLearning(self,fetch(self,knife))"
    reply: "^Ok\\. Now I know how to fetch the knife\\.$"
    script:
      name: fetch
      params: [{act: agent}, {obj: object}]
      steps: ["findObj(?act,?obj)", "graspObj(?act,?obj)"]
  - say: "Describe how to serve me the knife."        # not stored yet: the outer lesson is still open
    reply: "^Sorry, I do not know how to"
  - say: "Next, move the knife toward me."
    goal: "moveObj(self,knife,toward(brad))"
    reply: "^Ok\\.$"
  - say: "Finally release the knife."
    goal: "releaseObj(self,knife)"
    reply: "^Ok\\.$"
  - say: "Then I will grab it."                     # the teacher's own step: recorded, not performed
    goal: "graspObj(brad,knife)"
    reply: "^Ok\\.$"
  - say: "That's how you serve me the knife."
    goal: "endLearning(self,serve(self,brad,knife))"
    reply: "^Ok\\. Now I know how to serve you the knife\\.$"
    script:
      name: serve
      params: [{act: agent}, {act2: agent}, {obj: object}]
      steps: ["fetch(?act,?obj)", "moveObj(?act,?obj,toward(?act2))", "releaseObj(?act,?obj)",
              "graspObj(?act2,?obj)"]
  - say: "Describe how to serve me the knife."
    reply: "^To serve you the knife, I fetch it, I move it toward you, I release it, and you grab it\\.$"
  - say: "That is how you serve me the knife."
    reply: "^I was not learning anything"
