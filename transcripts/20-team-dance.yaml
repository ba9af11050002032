# A script with two robots: dance(?a1,?a2) has steps for either. Shafer dancing with dempster and
# dempster dancing with shafer run the same script with the roles swapped; each body does its own part
# (a teammate's step goes to that teammate, which believes what it did).
robots: {dempster: nao, shafer: nao}
speaker: brad
scripts:
  - name: dance
    description: dance with ?a2
    params: [{a1: agent}, {a2: agent}]
    steps:
      - standUp(?a1)
      - lower(?a2,arms)
      - raise(?a1,arms)
      - crouch(?a2)
turns:
  - say: "Shafer, do the dance with dempster."
    goal: "dance(self,dempster)"
    reply: "^Shafer: (?i:ok)"
    world: ["raised(shafer,arms)", "standing(shafer)", "crouching(dempster)", "not(raised(dempster,arms))"]
    belief: ["crouching(dempster)", "raised(shafer,arms)"]
  - say: "Dempster, do the dance with shafer."
    goal: "dance(self,shafer)"
    reply: "^Dempster: (?i:ok)"
    world: ["raised(dempster,arms)", "standing(dempster)", "crouching(shafer)", "not(raised(shafer,arms))"]
    belief: ["crouching(shafer)", "standing(dempster)"]
  - say: "Describe how to do the dance with shafer."
    goal: "describeAction(self,dance(self,shafer))"
    reply: "^Dempster: .*I stand up, Shafer lowers .*I raise my arms, and Shafer crouches down\\.$"
