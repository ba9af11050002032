# History and undo: every change is kept with who asked for it and what they said; "undo that" restores
# the exact previous version, "use the old way of passing" goes back to an older one, and "undo the last
# change to pass" takes that back again. Each reply says what happened.
robot: pr2
speaker: brad
turns:
  - say: "When you pass me the knife replace move the knife forward with move the knife toward me."
    goal: "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"
    reply: "^Ok\\. When I pass you the knife I will now move it toward you instead of forward\\.$"
    script:
      name: pass
      steps: ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)",
              "moveObj(?act1,?obj,toward(?act2))", "releaseObj(?act1,?obj)"]
  - say: "What did you change?"
    goal: "whatChanged(self)"
    reply: "^When I pass you the knife I will now move it toward you instead of forward\\.$"
  - say: "Undo that."
    goal: "undo(self)"
    reply: "^Ok\\. I undid the last change to pass \\(\"When you pass me the knife replace move the knife forward with move the knife toward me\\.\"\\); it is as it was before\\.$"
    script:
      name: pass
      steps: ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)",
              "moveObj(?act1,?obj,forward)", "releaseObj(?act1,?obj)"]
  - say: "Use the old way of passing."
    goal: "useOldVersion(self,pass)"
    reply: "^Ok\\. I went back to the earlier version of pass\\.$"
    script:
      name: pass
      steps: ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)",
              "moveObj(?act1,?obj,toward(?act2))", "releaseObj(?act1,?obj)"]
  - say: "Undo the last change to pass."
    goal: "undo(self,pass)"
    reply: "^Ok\\. I undid the last change to pass"
    script:
      name: pass
      steps: ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)",
              "moveObj(?act1,?obj,forward)", "releaseObj(?act1,?obj)"]
  - say: "Undo that."                  # the one change Brad made is undone already: nothing is left
    goal: "undo(self)"
    reply: "^Sorry"
  - say: "Pass me the knife."          # the restored version runs: forward, out of Brad's reach
    goal: "pass(self,brad,knife)"
    reply: "(?i)^ok"
    world: ["not(within_reach(knife,brad))", "not(holding(self,knife))"]
