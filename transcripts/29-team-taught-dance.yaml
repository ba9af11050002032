# Teaching a two-robot script: a lesson to dempster whose steps are said to either robot. A step said to
# shafer while the lesson is open is a step of the lesson with shafer as its actor (performed by shafer's
# body, recorded by dempster), not an order to shafer. "that is how you dance with shafer" stores
# dance(?act,?act2); shafer then dances with dempster, the roles swapped, each body doing its own part.
# Steps done at once: "at the same time, A and shafer B" and "both of you B" are a together(...) step, each
# robot doing its part at the same time; a shipped script may have them too (below: salute).
robots: {dempster: nao, shafer: nao}
speaker: brad
scripts:
  - name: salute
    params: [{a1: agent}, {a2: agent}]
    steps:
      - together(raise(?a1,arms),crouch(?a2))
      - together(lower(?a1,arms),standUp(?a2))
turns:
  - say: "Dempster, do you know how to dance with shafer?"
    reply: "^Dempster: No, I do not know how to dance with Shafer\\.$"
  - say: "Dempster, I will teach you how to dance with shafer."
    goal: "beginLearning(self,dance(self,shafer))"
    reply: "^Dempster: Ok\\. Show me how to dance with Shafer\\.$"
  - say: "First, raise your arms."
    goal: "raise(self,arms)"
    reply: "^Dempster: Ok\\.$"
    world: ["raised(dempster,arms)", "not(raised(shafer,arms))"]
  - say: "Shafer, raise your arms."
    goal: "raise(shafer,arms)"
    reply: "^Dempster: Ok\\.$"
    world: ["raised(shafer,arms)"]
    belief: ["raised(shafer,arms)"]
  - say: "Then lower your arms."
    goal: "lower(self,arms)"
    world: ["not(raised(dempster,arms))", "raised(shafer,arms)"]
  - say: "Lower your arms shafer."
    goal: "lower(shafer,arms)"
    world: ["not(raised(shafer,arms))"]
  - say: "Shafer crouch down."
    goal: "crouch(shafer)"
    world: ["crouching(shafer)"]
  - say: "That is how you dance with shafer."
    goal: "endLearning(self,dance(self,shafer))"
    reply: "^Dempster: Ok\\. Now I know how to dance with Shafer\\.$"
    script:
      name: dance
      params: [{act: agent}, {act2: agent}]
      steps: ["raise(?act,arms)", "raise(?act2,arms)", "lower(?act,arms)", "lower(?act2,arms)", "crouch(?act2)"]
  - say: "Shafer, stand up."
    goal: "standUp(self)"
    world: ["standing(shafer)"]
  - say: "Shafer, dance with dempster."
    goal: "dance(self,dempster)"
    reply: "^Shafer: (?i:ok)"
    world: ["crouching(dempster)", "standing(shafer)", "not(raised(shafer,arms))", "not(raised(dempster,arms))"]
    belief: ["crouching(dempster)"]
  - say: "Describe how to dance with dempster."
    reply: "^Shafer: To dance with Dempster, I raise my arms, Dempster raises .*, and Dempster crouches down\\.$"
  - say: "Dempster, stand up."
    world: ["standing(dempster)"]
  - say: "Dempster, do the dance with shafer."
    goal: "dance(self,shafer)"
    reply: "^Dempster: (?i:ok)"
    world: ["crouching(shafer)", "standing(dempster)"]
  - say: "Shafer, stand up."
    world: ["standing(shafer)"]
  - say: "Dempster, let me teach you how to cheer with shafer."
    goal: "beginLearning(self,cheer(self,shafer))"
  - say: "At the same time, raise your arms and shafer raise your arms."
    goal: "together(raise(self,arms),raise(shafer,arms))"
    reply: "^Dempster: Ok\\.$"
    world: ["raised(dempster,arms)", "raised(shafer,arms)"]
  - say: "Both of you lower your arms."
    goal: "together(lower(self,arms),lower(shafer,arms))"
    world: ["not(raised(dempster,arms))", "not(raised(shafer,arms))"]
  - say: "Shafer, then crouch down."
    goal: "crouch(shafer)"
  - say: "That is how you cheer with shafer."
    reply: "^Dempster: Ok\\. Now I know how to cheer with Shafer\\.$"
    script:
      name: cheer
      params: [{act: agent}, {act2: agent}]
      steps: ["together(raise(?act,arms),raise(?act2,arms))", "together(lower(?act,arms),lower(?act2,arms))",
              "crouch(?act2)"]
  - say: "Shafer, stand up."
  - say: "Shafer, cheer with dempster."
    goal: "cheer(self,dempster)"
    reply: "^Shafer: (?i:ok)"
    world: ["crouching(dempster)", "standing(shafer)", "not(raised(shafer,arms))"]
    belief: ["crouching(dempster)"]
  - say: "Describe how to cheer with dempster."
    reply: "^Shafer: To cheer with Dempster, at the same time I raise my arms and Dempster raises .*, then at the same time I lower my arms and Dempster lowers .*, then Dempster crouches down\\.$"
  - say: "Dempster, stand up."
  - say: "Dempster, do the salute with shafer."
    goal: "salute(self,shafer)"
    world: ["standing(shafer)", "not(raised(dempster,arms))"]
    belief: ["standing(shafer)"]
