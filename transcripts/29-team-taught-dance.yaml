# Teaching a two-robot script: a lesson to dempster whose steps are said to either robot. A step said to
# shafer while the lesson is open is a step of the lesson with shafer as its actor (performed by shafer's
# body, recorded by dempster), not an order to shafer. "that is how you dance with shafer" stores
# dance(?act,?act2); shafer then dances with dempster, the roles swapped, each body doing its own part.
# A shipped script with a step done at once: together(A,B) has each robot do its part at the same time.
robots: {dempster: nao, shafer: nao}
speaker: brad
scripts:
  - name: cheer
    params: [{a1: agent}, {a2: agent}]
    steps:
      - together(raise(?a1,arms),raise(?a2,arms))
      - together(lower(?a1,arms),crouch(?a2))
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
  - say: "Dempster, do the cheer with shafer."
    goal: "cheer(self,shafer)"
    reply: "^Dempster: (?i:ok)"
    world: ["crouching(shafer)", "raised(shafer,arms)", "not(raised(dempster,arms))"]
    belief: ["crouching(shafer)", "raised(shafer,arms)"]
  - say: "Describe how to do the cheer with shafer."
    reply: "^Dempster: .*at the same time I raise my arms and Shafer raises .*, then at the same time I lower my arms and Shafer crouches down\\.$"
