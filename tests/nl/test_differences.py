"""While the differences of "X is like Y" are asked for, a change said alone is a change of X (the new
script), in every way a change of a step or a condition can be said; an order is still an order."""

import pytest

from minidiarc.agent.terms import parse_term
from minidiarc.components.nl import DialogueContext

P = parse_term
NEW, BASE = P("offer(self,brad,mug)"), P("pass(self,brad,mug)")


@pytest.mark.parametrize("said,goal", [
    ("first locate me", "modifyAction(offer(self,brad,mug),insert(locate(self,brad)),step(before(findObj(self,mug))))"),
    ("finally, locate me", "modifyAction(offer(self,brad,mug),insert(locate(self,brad)),step())"),
    ("don't release the mug", "modifyAction(offer(self,brad,mug),remove(releaseObj(self,mug)),step())"),
    ("remove release the mug", "modifyAction(offer(self,brad,mug),remove(releaseObj(self,mug)),step())"),
    ("replace move the mug forward with move the mug toward me",
     "modifyAction(offer(self,brad,mug),replace(moveObj(self,mug,toward(brad)),moveObj(self,mug,forward)),step())"),
    ("instead of moving the mug forward, move it toward me",
     "modifyAction(offer(self,brad,mug),replace(moveObj(self,mug,toward(brad)),moveObj(self,mug,forward)),step())"),
    ("also locate me before you find it",
     "modifyAction(offer(self,brad,mug),insert(locate(self,brad)),step(before(findObj(self,mug))))"),
    ("add the pre condition you see the mug", "modifyAction(offer(self,brad,mug),insert(see(self,mug)),pre-condition())"),
    ("before you offer me the mug you must see it",
     "modifyAction(offer(self,brad,mug),insert(see(self,mug)),pre-condition())"),
    ("move it up", "moveObj(self,mug,up)"),
    ("that is all", "done(self)"),
])
def test_a_difference_said_alone_changes_the_new_script(understander, shipped_scripts, said, goal):
    ctx = DialogueContext(scripts=shipped_scripts.get, last_object=P("mug"))
    understander.understand("offer me the mug is like pass me the mug", "brad", ctx)
    ctx.differences = (NEW, BASE)
    assert understander.understand(said, "brad", ctx) == P(goal)
