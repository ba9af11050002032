# A mixed team: a PR2 arm and a Nao in one kitchen, sharing their skills. What one robot's body cannot
# perform it says so; a change taught to one is described by the other at once.
robots: {robbie: pr2, dempster: nao}
speaker: brad
turns:
  - say: "Robbie, pass me the knife."
    goal: "pass(self,brad,knife)"
    reply: "^Robbie: (?i:ok)"
    world: ["not(holding(robbie,knife))", "on(knife,table)", "standing(dempster)"]
  - say: "Dempster, pass me the knife."
    goal: "pass(self,brad,knife)"
    reply: "^Dempster: Sorry, "
    world: ["not(holding(dempster,knife))"]
  - say: "Robbie, when you pass me the knife replace move the knife forward with move the knife toward me."
    reply: "^Robbie: (?i:ok)"
  - say: "Dempster, describe how to pass me the knife."
    reply: "^Dempster: To pass you the knife.* toward you.*release"
    script:
      name: pass
      steps: ["findObj(?act1,?obj)", "graspObj(?act1,?obj)", "moveObj(?act1,?obj,up)",
              "moveObj(?act1,?obj,toward(?act2))", "releaseObj(?act1,?obj)"]
  - say: "Do a squat."
    goal: "squat(self)"
    reply: "^Dempster: (?i:ok)"
    world: ["raised(dempster,arms)", "standing(dempster)"]
