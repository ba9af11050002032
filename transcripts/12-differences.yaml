# "X is like Y" without a difference: the robot asks for the differences, checks each against the new
# script at once, and makes it only at "that is all" — the base is unchanged, and a dialogue left in the
# middle stores nothing. The new verb's words are read off the parallel with the known side.
robot: pr2
speaker: brad
turns:
  - say: "Offer me the mug is like pass me the mug."
    goal: "likeAction(self,offer(self,brad,mug),pass(self,brad,mug))"
    reply: "^What are the differences\\?$"
  - say: "Replace move the mug forward with move the mug toward me."
    goal: "modifyAction(offer(self,brad,mug),replace(moveObj(self,mug,toward(brad)),moveObj(self,mug,forward)),step())"
    reply: "^Ok\\. Any other differences\\?$"
  - say: "Remove move the mug down."
    reply: "^When I offer you the mug I never move it down, so there was nothing to remove\\. Did you mean moving it up\\?$"
  - say: "Please remove release the mug."
    goal: "modifyAction(offer(self,brad,mug),remove(releaseObj(self,mug)),step())"
    reply: "^Ok\\. Any other differences\\?$"
  - say: "No, that is all."
    goal: "done(self)"
    reply: "^Ok\\. Now I know how to offer you the mug"
    script:
      name: offer
      params: [{act1: agent}, {act2: agent}, {obj: object}]
      steps: ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)", "moveObj(?act1,?obj,toward(?act2))"]
  - say: "Describe how to pass me the mug."
    reply: "^To pass you the mug, I find it, I grab it, I move it up, I move it forward, and I release it\\.$"
  - say: "Describe how to offer andy the cup."
    reply: "^To offer Andy the cup, I find it, I grab it, I move it up, and I move it toward Andy\\.$"
  - say: "Bring me the cup is like pass me the cup."
    reply: "^What are the differences\\?$"
  - say: "Remove release the cup."
    reply: "^Ok\\. Any other differences\\?$"
  - say: "What can you do?"                 # a question leaves the differences open
    reply: "offer"
  - say: "Pick up the knife."               # an order does not: nothing is stored, and the robot says so
    goal: "pickUp(self,knife)"
    reply: "^I stopped asking about the differences of how to bring you the cup, because you went on to something else; I did not learn it\\. Ok\\.$"
  - say: "Describe how to bring me the cup."
    reply: "^Sorry, I do not know how to bring"
  - say: "Bring me the cup is like pass me the cup."
    reply: "^What are the differences\\?$"
  - say: "Never mind."
    goal: "stopLearning(self)"
    reply: "^Ok, I did not learn how to bring you the cup\\.$"
