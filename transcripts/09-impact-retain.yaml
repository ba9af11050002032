# Impact on other skills: serve uses pickUp. Adding an effect to pickUp changes its interface, so the
# original is retained and serve keeps using it; the confirmation says so. (An overwrite that reaches
# another script is in 05: "The script exercise now uses the new version.")
robot: pr2
speaker: brad
scripts:
  - name: serve
    params: [{act1: agent}, {act2: agent}, {obj: object}]
    steps: ["pickUp(?act1,?obj)", "handOver(?act1,?act2,?obj)"]
turns:
  - say: "After you pick up the knife successfully you are holding the knife."
    goal: "modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))"
    reply: "^Ok\\. Now I know that after I pick up the knife, I am holding it\\. I kept the old version too\\. The script serve still uses the old one\\.$"
    script:
      name: pickUp
      post: ["holding(?act1,?obj)"]
  - say: "What did you change?"
    reply: "^Now I know that after I pick up the knife, I am holding it\\. I kept the old version too\\. The script serve still uses the old one\\.$"
  - say: "When you pick up the knife locate me first."
    reply: "^Ok\\. When I pick up the knife I will now also locate you before I find it\\. The script serve still uses the old one\\.$"
