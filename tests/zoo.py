"""The shared scenario zoo: the paper's four modifications as predicates."""

PAPER_MODS = {
    "pass": "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())",
    "squat": "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))",
    "show": "modifyAction(show(self,brad,knife),pass(self,brad,knife),remove(releaseObj(self,knife)),step())",
    "pickUp": "modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))",
}
