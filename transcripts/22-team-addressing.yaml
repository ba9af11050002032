# Addressing in a team: a name at the start or end, else the robot this speaker last addressed; each
# speaker has their own; a name that is no robot here changes nothing.
robots: {dempster: nao, shafer: nao}
speaker: brad
turns:
  - say: "Hello shafer."
    reply: "^Shafer: Hello, Brad\\.$"
  - say: "Raise your arms."
    goal: "raise(self,arms)"
    reply: "^Shafer: (?i:ok)"
    world: ["raised(shafer,arms)", "not(raised(dempster,arms))"]
  - say: "Kasper, lower your arms."
    reply: "^There is no robot called Kasper here\\.$"
    world: ["raised(shafer,arms)"]
  - say: "Hello, kasper!"
    reply: "^There is no robot called Kasper here\\.$"
  - say: "Crouch down."
    speaker: tyler
    reply: "^Dempster: (?i:ok)"
    world: ["crouching(dempster)", "standing(shafer)"]
  - say: "Lower your arms."
    reply: "^Shafer: (?i:ok)"
    world: ["not(raised(shafer,arms))"]
  - say: "Stand up, dempster."
    speaker: tyler
    reply: "^Dempster: (?i:ok)"
    world: ["standing(dempster)"]
