# Who may change skills: Brad is the robot's supervisor (robots/pr2.yaml); Andy may ask and command but
# not change how the robot does things. His modification and his undo are refused politely and nothing
# changes; Brad's goes through.
robot: pr2
speaker: brad
roles: {andy: user}
turns:
  - say: "When you pass me the knife replace move the knife forward with move the knife toward me."
    speaker: andy
    goal: "modifyAction(pass(self,andy,knife),replace(moveObj(self,knife,toward(andy)),moveObj(self,knife,forward)),step())"
    reply: "^Sorry, Andy, only a supervisor can change how I do things\\.$"
    script:
      name: pass
      steps: ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)",
              "moveObj(?act1,?obj,forward)", "releaseObj(?act1,?obj)"]
  - say: "Describe how to pass me the knife."        # asking is for everyone
    speaker: andy
    reply: "^To pass you the knife, I find it"
  - say: "When you pass me the knife replace move the knife forward with move the knife toward me."
    reply: "^Ok\\. When I pass you the knife I will now move it toward you instead of forward\\.$"
  - say: "Undo that."
    speaker: andy
    goal: "undo(self)"
    reply: "^Sorry, Andy, only a supervisor can change how I do things\\.$"
    script:
      name: pass
      steps: ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)",
              "moveObj(?act1,?obj,toward(?act2))", "releaseObj(?act1,?obj)"]
  - say: "Use the old way of passing."
    speaker: andy
    goal: "useOldVersion(self,pass)"
    reply: "^Sorry, Andy, only a supervisor"
    script:
      name: pass
      steps: ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)",
              "moveObj(?act1,?obj,toward(?act2))", "releaseObj(?act1,?obj)"]
