# The paper's third case, "Generating an Action from an Existing Script" (PR2, limited vision).
# pass already moves the object toward the receiver (the paper's "Original Script" for this case).
robot: pr2
speaker: brad
scene:
  undetectable: [knife]
scripts:
  - name: pass
    params: [{act1: agent}, {act2: agent}, {obj: object}]
    steps:
      - findObj(?act1,?obj)
      - graspObj(?act1,?obj)
      - moveObj(?act1,?obj,up)
      - moveObj(?act1,?obj,toward(?act2))
      - releaseObj(?act1,?obj)
turns:
  - say: "Show me the knife."
    goal: "show(self,brad,knife)"
    reply: "^Sorry, I do not know how to show you the knife\\.$"
  - say: "Show me the knife is like pass me the knife without release the knife."
    goal: "modifyAction(show(self,brad,knife),pass(self,brad,knife),remove(releaseObj(self,knife)),step())"
    reply: "(?i)^ok"
    script:
      name: show
      params: [{act1: agent}, {act2: agent}, {obj: object}]
      steps:
        - findObj(?act1,?obj)
        - graspObj(?act1,?obj)
        - moveObj(?act1,?obj,up)
        - moveObj(?act1,?obj,toward(?act2))
  - say: "Show me the knife."
    goal: "show(self,brad,knife)"
    reply: "(?i)^sorry, I cannot show you the knife because I cannot (find|see) (it|the knife)"
    world: ["not(holding(self,knife))", "on(knife,table)"]
  - say: "Describe how to show me the knife."
    goal: "describeAction(self,show(self,brad,knife))"
    reply: "^To show you the knife, I find it, I grab it, I move it up, and I move it toward you\\.$"
    script:
      name: pass                     # the base is unchanged: it still releases
      steps:
        - findObj(?act1,?obj)
        - graspObj(?act1,?obj)
        - moveObj(?act1,?obj,up)
        - moveObj(?act1,?obj,toward(?act2))
        - releaseObj(?act1,?obj)
