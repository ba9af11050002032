"""Every utterance family with its canonical goal predicate (speaker brad), the paper's list verbatim."""


import pytest

from minidiarc.agent.terms import Const, parse_term
from minidiarc.components.nl import DialogueContext, parse_lines

# (utterances said before, in the same dialogue; the utterance; the expected predicate)
PAPER = [
    ((), "Pass me the knife.", "pass(self,brad,knife)"),
    ((), "When you pass me the knife replace move the knife forward with move the knife toward me.",
     "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"),
    ((), "Describe how to do a squat.", "describeAction(self,squat(self))"),
    ((), "When you do a squat make sure you lower your arms after you stand up.",
     "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"),
    ((), "Show me the knife.", "show(self,brad,knife)"),
    ((), "Show me the knife is like pass me the knife without release the knife.",
     "modifyAction(show(self,brad,knife),pass(self,brad,knife),remove(releaseObj(self,knife)),step())"),
    (("Show me the knife is like pass me the knife without release the knife.",), "Describe how to show me the knife.",
     "describeAction(self,show(self,brad,knife))"),
    ((), "Pick up the knife.", "pickUp(self,knife)"),
    ((), "Hand me the knife.", "handOver(self,brad,knife)"),
    (("Pick up the knife.",), "After you pick up the object successfully you are holding the object.",
     "modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))"),
]

COMMANDS = [
    ((), "pass the knife to me", "pass(self,brad,knife)"),
    ((), "Please pass me the fork!", "pass(self,brad,fork)"),
    ((), "Could you pass andy the spoon?", "pass(self,andy,spoon)"),
    ((), "could you please pick the cup up", "pickUp(self,cup)"),
    ((), "PICK UP THE TRASH BIN", "pickUp(self,trash_bin)"),
    ((), "give me the mug", "handOver(self,brad,mug)"),
    ((), "hand the plate to Laura", "handOver(self,laura,plate)"),
    ((), "move the ball left", "moveObj(self,ball,left)"),
    ((), "move the cup toward andy", "moveObj(self,cup,toward(andy))"),
    ((), "let go of the knife", "releaseObj(self,knife)"),
    ((), "release the mug", "releaseObj(self,mug)"),
    ((), "find the ball", "findObj(self,ball)"),
    ((), "find me", "locate(self,brad)"),
    ((), "locate tyler", "locate(self,tyler)"),
    ((), "grab the fork", "graspObj(self,fork)"),
    ((), "grasp the cup", "graspObj(self,cup)"),
    ((), "raise your arms", "raise(self,arms)"),
    ((), "raise your left arm", "raise(self,left_arm)"),
    ((), "lower your arms", "lower(self,arms)"),
    ((), "crouch down", "crouch(self)"),
    ((), "crouch", "crouch(self)"),
    ((), "stand up", "standUp(self)"),
    ((), "do a squat", "squat(self)"),
    ((), "squat", "squat(self)"),
    (("offer me the knife is like pass me the knife",), "offer andy the mug", "offer(self,andy,mug)"),
    ((), "place the cup on the table", "placeOn(self,cup,table)"),
    ((), "put the fork on the plate for me", "placeOn(self,fork,plate)"),
    (("pick up the mug",), "now put it down on the table", "placeOn(self,mug,table)"),
    (("find the ball",), "pick it up", "pickUp(self,ball)"),
    (("find the ball",), "move them toward me", "moveObj(self,ball,toward(brad))"),
    ((), "have andy pick up the ball", "pickUp(andy,ball)"),
]

DESCRIBE = [
    ((), "describe how you pass me the knife", "describeAction(self,pass(self,brad,knife))"),
    ((), "How do you do a squat?", "describeAction(self,squat(self))"),
    ((), "tell me how to pick up the cup", "describeAction(self,pickUp(self,cup))"),
    ((), "explain how to hand me the knife", "describeAction(self,handOver(self,brad,knife))"),
    ((), "describe squatting", "describeAction(self,squat(self))"),
    ((), "how do you pass", "describeAction(self,pass(self,?recipient,?object))"),
]

LEARN = [
    ((), "to do a jumping jack, raise your arms, crouch and stand up",
     "learnAction(self,jumpingJack(self),steps(raise(self,arms),crouch(self),standUp(self)))"),
    ((), "To do a squat, raise your arms, crouch down, and stand up.",
     "learnAction(self,squat(self),steps(raise(self,arms),crouch(self),standUp(self)))"),
    ((), "to do a stretch first raise your arms and then lower your arms",
     "learnAction(self,stretch(self),steps(raise(self,arms),lower(self,arms)))"),
    ((), "to tidy the cup, pick it up and place it on the table",
     "learnAction(self,tidy(self,cup),steps(pickUp(self,cup),placeOn(self,cup,table)))"),
    (("to do a jumping jack, raise your arms, crouch and stand up",), "do a jumping jack", "jumpingJack(self)"),
    (("to do a jumping jack, raise your arms, crouch and stand up",), "describe how to do a jumping jack",
     "describeAction(self,jumpingJack(self))"),
    (("to tidy the cup, pick it up and place it on the table",), "tidy the fork", "tidy(self,fork)"),
]

PASS = "pass(self,brad,knife)"
MOVE_F = "moveObj(self,knife,forward)"
MOVE_T = "moveObj(self,knife,toward(brad))"
STEPS = [
    # insert: after / before / at the start / at the end / (no place: appended)
    ((), "when you do a squat, lower your arms after standing up",
     "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"),
    ((), "Lower your arms after you stand up when you do a squat.",
     "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"),
    ((), "When you do a squat, after you stand up, lower your arms.",
     "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))"),
    ((), "when you pass me the knife you must locate me before you grab it",
     f"modifyAction({PASS},insert(locate(self,brad)),step(before(graspObj(self,knife))))"),
    ((), "When you pass me the knife, insert locate me before grab the knife.",
     f"modifyAction({PASS},insert(locate(self,brad)),step(before(graspObj(self,knife))))"),
    ((), "when you pass me the knife, locate me first",
     f"modifyAction({PASS},insert(locate(self,brad)),step(before(findObj(self,knife))))"),
    ((), "When you pass me the knife, at the start, locate me.",
     f"modifyAction({PASS},insert(locate(self,brad)),step(before(findObj(self,knife))))"),
    ((), "when you pick up the knife, move it toward me at the end",
     f"modifyAction(pickUp(self,knife),insert({MOVE_T}),step())"),
    ((), "When you pick up the knife, finally move it toward me.",
     f"modifyAction(pickUp(self,knife),insert({MOVE_T}),step())"),
    ((), "when you do a squat, also crouch down",
     "modifyAction(squat(self),insert(crouch(self)),step())"),
    ((), "when you do a squat, have andy stand up after you crouch",
     "modifyAction(squat(self),insert(standUp(andy)),step(after(crouch(self))))"),
    ((), "When you do a squat, lower your arms after andy stands up",
     "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(andy))))"),
    # remove: anywhere / before / after
    ((), "when you pass me the knife, don't release it", f"modifyAction({PASS},remove(releaseObj(self,knife)),step())"),
    ((), "When you pass me the knife do not let go of the knife.",
     f"modifyAction({PASS},remove(releaseObj(self,knife)),step())"),
    ((), "when you pass me the knife, skip releasing it", f"modifyAction({PASS},remove(releaseObj(self,knife)),step())"),
    ((), "Remove release the knife when you pass me the knife.",
     f"modifyAction({PASS},remove(releaseObj(self,knife)),step())"),
    ((), "when you pass me the knife, you do not need to move it up",
     f"modifyAction({PASS},remove(moveObj(self,knife,up)),step())"),
    ((), "when you pass me the knife, don't move it up before you move it forward",
     f"modifyAction({PASS},remove(moveObj(self,knife,up)),step(before({MOVE_F})))"),
    ((), "when you pass me the knife, don't release it after you move it forward",
     f"modifyAction({PASS},remove(releaseObj(self,knife)),step(after({MOVE_F})))"),
    ((), "never release the knife when you pass me the knife",
     f"modifyAction({PASS},remove(releaseObj(self,knife)),step())"),
    # replace: anywhere / before / after; several phrasings
    ((), "when you pass me the knife, move it toward me instead of forward",
     f"modifyAction({PASS},replace({MOVE_T},{MOVE_F}),step())"),
    ((), "When you pass me the knife, move the knife toward me instead of moving it forward.",
     f"modifyAction({PASS},replace({MOVE_T},{MOVE_F}),step())"),
    ((), "When you pass me the knife, instead of moving it forward, move it toward me.",
     f"modifyAction({PASS},replace({MOVE_T},{MOVE_F}),step())"),
    ((), "replace move the knife forward with move the knife toward me when you pass me the knife",
     f"modifyAction({PASS},replace({MOVE_T},{MOVE_F}),step())"),
    ((), "When passing me the knife, move it toward me rather than forward.",
     f"modifyAction({PASS},replace({MOVE_T},{MOVE_F}),step())"),
    ((), "when you pass me the knife, replace grab it with pick it up before you move it forward",
     f"modifyAction({PASS},replace(pickUp(self,knife),graspObj(self,knife)),step(before({MOVE_F})))"),
    ((), "when you pass me the knife, replace release it with place it on the table after you move it forward",
     f"modifyAction({PASS},replace(placeOn(self,knife,table),releaseObj(self,knife)),step(after({MOVE_F})))"),
]

HO = "handOver(self,brad,knife)"
HOLD = "holding(self,knife)"
CONDITIONS = [
    # pre-conditions
    ((), "before you hand me the knife you must be holding it", f"modifyAction({HO},insert({HOLD}),pre-condition())"),
    ((), "Before you hand me the knife, make sure that you are holding the knife.",
     f"modifyAction({HO},insert({HOLD}),pre-condition())"),
    ((), "You need to be holding the knife before you hand it to me.",
     f"modifyAction({HO},insert({HOLD}),pre-condition())"),
    ((), "before you hand me the knife, the knife must be within reach of you",
     f"modifyAction({HO},insert(within_reach(knife,self)),pre-condition())"),
    ((), "before you hand me the knife you no longer need to be holding it",
     f"modifyAction({HO},remove({HOLD}),pre-condition())"),
    ((), "Before you hand me the knife, you don't have to be holding it.",
     f"modifyAction({HO},remove({HOLD}),pre-condition())"),
    ((), "before you hand me the knife, you must see it instead of holding it",
     f"modifyAction({HO},replace(see(self,knife),{HOLD}),pre-condition())"),
    ((), "before you hand me the knife, the knife must be on the table instead of you holding it",
     f"modifyAction({HO},replace(on(knife,table),{HOLD}),pre-condition())"),
    ((), "before you pick up the cup, you must not be holding the knife",
     "modifyAction(pickUp(self,cup),insert(not(holding(self,knife))),pre-condition())"),
    # operating conditions
    ((), "while you hand me the knife, you must be holding it",
     f"modifyAction({HO},insert({HOLD}),operating-condition())"),
    ((), "While handing me the knife you must keep holding it.",
     f"modifyAction({HO},insert({HOLD}),operating-condition())"),
    ((), "You must see the knife while you hand it to me",
     "modifyAction(handOver(self,brad,knife),insert(see(self,knife)),operating-condition())"),
    ((), "while you hand me the knife, you do not need to be holding it",
     f"modifyAction({HO},remove({HOLD}),operating-condition())"),
    ((), "while you hand me the knife, you must be touching it instead of holding it",
     f"modifyAction({HO},replace(touching(self,knife),{HOLD}),operating-condition())"),
    # success post-conditions (effects)
    ((), "after you pick up the knife, you are holding it", f"modifyAction(pickUp(self,knife),insert({HOLD}),post-condition(success))"),
    ((), "If you pick up the knife successfully you are holding it.",
     f"modifyAction(pickUp(self,knife),insert({HOLD}),post-condition(success))"),
    ((), "After picking up the knife successfully, you are holding the knife",
     f"modifyAction(pickUp(self,knife),insert({HOLD}),post-condition(success))"),
    ((), "after you hand me the knife, you are no longer holding it",
     f"modifyAction({HO},insert(not({HOLD})),post-condition(success))"),
    ((), "after you hand me the knife, I am holding it",
     f"modifyAction({HO},insert(holding(brad,knife)),post-condition(success))"),
    ((), "after you pick up the knife, do not assume that you are holding it",
     f"modifyAction(pickUp(self,knife),remove({HOLD}),post-condition(success))"),
    ((), "after you pick up the knife, you see it instead of holding it",
     f"modifyAction(pickUp(self,knife),replace(see(self,knife),{HOLD}),post-condition(success))"),
    ((), "you are holding the knife after you pick it up",
     f"modifyAction(pickUp(self,knife),insert({HOLD}),post-condition(success))"),
    # failure post-conditions
    ((), "if you fail to pick up the knife, you are not holding it",
     "modifyAction(pickUp(self,knife),insert(not(holding(self,knife))),post-condition(failure))"),
    ((), "If you cannot pick up the knife, the knife is on the table.",
     "modifyAction(pickUp(self,knife),insert(on(knife,table)),post-condition(failure))"),
    ((), "When you fail to pick up the knife, the knife is on the table",
     "modifyAction(pickUp(self,knife),insert(on(knife,table)),post-condition(failure))"),
    ((), "if you fail to pick up the knife, don't assume the knife is on the table",
     "modifyAction(pickUp(self,knife),remove(on(knife,table)),post-condition(failure))"),
    ((), "if you fail to pick up the knife, the knife is on the plate instead of being on the table",
     "modifyAction(pickUp(self,knife),replace(on(knife,plate),on(knife,table)),post-condition(failure))"),
    ((), "if andy fails to pick up the cup, andy is not holding the cup",
     "modifyAction(pickUp(andy,cup),insert(not(holding(andy,cup))),post-condition(failure))"),
    # the condition sets by name
    ((), "when you hand me the knife, add the pre-condition that you are holding it",
     f"modifyAction({HO},insert({HOLD}),pre-condition())"),
    ((), "When you hand me the knife, remove the operating condition that you are holding the knife",
     f"modifyAction({HO},remove({HOLD}),operating-condition())"),
    ((), "when you pick up the knife, add the effect that you are holding it",
     f"modifyAction(pickUp(self,knife),insert({HOLD}),post-condition(success))"),
    ((), "when you pick up the knife, replace the failure effect that it is on the table with it is on the plate",
     "modifyAction(pickUp(self,knife),replace(on(knife,plate),on(knife,table)),post-condition(failure))"),
]

LIKE = [
    ((), "show me the knife is like pass me the knife, but without releasing it",
     "modifyAction(show(self,brad,knife),pass(self,brad,knife),remove(releaseObj(self,knife)),step())"),
    ((), "Show me the knife is just like pass me the knife except you don't release it.",
     "modifyAction(show(self,brad,knife),pass(self,brad,knife),remove(releaseObj(self,knife)),step())"),
    ((), "show me the knife is the same as pass me the knife but move it up instead of forward",
     "modifyAction(show(self,brad,knife),pass(self,brad,knife),"
     "replace(moveObj(self,knife,up),moveObj(self,knife,forward)),step())"),
    ((), "show me the knife is like pass me the knife but move it toward me instead of moving it forward",
     "modifyAction(show(self,brad,knife),pass(self,brad,knife),"
     "replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())"),
    ((), "show me the knife is like pass me the knife but locate me after you grab it",
     "modifyAction(show(self,brad,knife),pass(self,brad,knife),insert(locate(self,brad)),"
     "step(after(graspObj(self,knife))))"),
    ((), "show me the knife is like pass me the knife but locate me before you find it",
     "modifyAction(show(self,brad,knife),pass(self,brad,knife),insert(locate(self,brad)),"
     "step(before(findObj(self,knife))))"),
    ((), "show me the knife is like pass me the knife but also locate me",
     "modifyAction(show(self,brad,knife),pass(self,brad,knife),insert(locate(self,brad)),step())"),
    ((), "show me the knife is like pass me the knife but first locate me",
     "modifyAction(show(self,brad,knife),pass(self,brad,knife),insert(locate(self,brad)),"
     "step(before(findObj(self,knife))))"),
]

QUESTIONS = [
    ((), "what can you do?", "listActions(self)"),
    ((), "What do you know how to do", "listActions(self)"),
    ((), "what are you holding?", "queryState(self,holding(self,?x))"),
    ((), "What is Andy holding?", "queryState(self,holding(andy,?x))"),
    ((), "what do you see", "queryState(self,see(self,?x))"),
    ((), "what is on the table?", "queryState(self,on(?x,table))"),
    ((), "who is holding the knife", "queryState(self,holding(?x,knife))"),
    ((), "are you holding the knife?", "queryState(self,holding(self,knife))"),
    ((), "can you see the knife?", "queryState(self,see(self,knife))"),      # not "do you know how to see"
    ((), "are you holding anything?", "queryState(self,holding(self,?x))"),   # asks what
    ((), "Is Andy holding something?", "queryState(self,holding(andy,?x))"),
    ((), "do you see anything", "queryState(self,see(self,?x))"),
    ((), "is anything on the table?", "queryState(self,on(?x,table))"),
    ((), "Can you see the mug", "queryState(self,see(self,mug))"),
    ((), "is the cup on the table", "queryState(self,on(cup,table))"),
    ((), "why?", "explainFailure(self)"),
    ((), "Why not?", "explainFailure(self)"),
    ((), "why did you fail", "explainFailure(self)"),
    ((), "what did you change?", "whatChanged(self)"),
    ((), "undo that", "undo(self)"),
    ((), "Please undo the last change.", "undo(self)"),
    ((), "undo the last change to pass", "undo(self,pass)"),
    ((), "undo the last change to picking up", "undo(self,pickUp)"),
    ((), "use the old way of passing", "useOldVersion(self,pass)"),
    ((), "go back to the old version of squatting", "useOldVersion(self,squat)"),
    ((), "yes", "answer(yes)"),
    ((), "Sure.", "answer(yes)"),
    ((), "no", "answer(no)"),
    ((), "cancel that", "answer(no)"),
    ((), "stop", "cancel(self)"),
    ((), "cancel!", "cancel(self)"),
]

TEACHING = [
    ((), "i will teach you how to nod", "beginLearning(self,nod(self))"),
    ((), "Okay, I will teach you how to pass me the plate.", "beginLearning(self,pass(self,brad,plate))"),
    ((), "let me show you how to serve andy the cup", "beginLearning(self,serve(self,andy,cup))"),
    ((), "I am going to teach you how to fetch the spoon", "beginLearning(self,fetch(self,spoon))"),
    (("i will teach you how to nod",), "that is how you nod", "endLearning(self,nod(self))"),
    (("i will teach you how to nod",), "and that's how you nod", "endLearning(self,nod(self))"),
    (("i will teach you how to serve me the cup",), "this is how you serve me the cup",
     "endLearning(self,serve(self,brad,cup))"),
    ((), "first, raise your arms", "raise(self,arms)"),
    ((), "then lower your left arm", "lower(self,left_arm)"),
    ((), "next, crouch", "crouch(self)"),
    ((), "after that stand up", "standUp(self)"),
    ((), "finally, put the cup on the table please", "placeOn(self,cup,table)"),
    ((), "now pick up the knife", "pickUp(self,knife)"),
    ((), "never mind", "stopLearning(self)"),
    ((), "stop teaching", "stopLearning(self)"),
    ((), "that is all", "done(self)"),
    ((), "No, that's it.", "done(self)"),
    ((), "none", "done(self)"),
]

KNOWING = [
    ((), "do you know how to pass me the knife?", "knowsHow(self,pass(self,brad,knife))"),
    ((), "can you do a squat?", "knowsHow(self,squat(self))"),
    ((), "are you able to pick up the cup?", "knowsHow(self,pickUp(self,cup))"),
    ((), "do you know how to juggle", "knowsHow(self,juggle(self))"),
    ((), "forget how to do a squat", "forgetAction(self,squat)"),
    ((), "please forget how to hand me the knife", "forgetAction(self,handOver)"),
    ((), "hello", "greet(self)"),
    ((), "Hi Nao!", "greet(self)"),
    ((), "good morning", "greet(self)"),
    ((), "thank you", "thank(self)"),
    ((), "thanks a lot, robot", "thank(self)"),
    ((), "Show me the knife.", "show(self,brad,knife)"),
    ((), "hold the cup", "hold(self,cup)"),
]

DIFFERENCES = [
    ((), "offer me the mug is like pass me the mug", "likeAction(self,offer(self,brad,mug),pass(self,brad,mug))"),
    ((), "Bring Andy the cup is just like passing Andy the cup.",
     "likeAction(self,bring(self,andy,cup),pass(self,andy,cup))"),
    ((), "offer me the mug is like pass me the mug without release the mug",
     "modifyAction(offer(self,brad,mug),pass(self,brad,mug),remove(releaseObj(self,mug)),step())"),
    ((), "hand over the cup to me is like pass me the cup but move the cup down instead of up",
     "modifyAction(handOver(self,brad,cup),pass(self,brad,cup),replace(moveObj(self,cup,down),moveObj(self,cup,up)),step())"),
    ((), "present the ball to andy is like pass andy the ball without releasing it",
     "modifyAction(present(self,andy,ball),pass(self,andy,ball),remove(releaseObj(self,ball)),step())"),
    (("offer me the mug is like pass me the mug",), "offer andy the knife", "offer(self,andy,knife)"),
]

DIARC_CONDITIONS = [
    ((), "add pre condition sees the knife to pickup the knife",
     "modifyAction(pickUp(self,knife),insert(see(self,knife)),pre-condition())"),
    ((), "add pre-condition you see the knife to pick up the knife",
     "modifyAction(pickUp(self,knife),insert(see(self,knife)),pre-condition())"),
    ((), "add overall condition holding the knife to pass me the knife",
     "modifyAction(pass(self,brad,knife),insert(holding(self,knife)),operating-condition())"),
    ((), "add success effect you are holding the cup to pick up the cup",
     "modifyAction(pickUp(self,cup),insert(holding(self,cup)),post-condition(success))"),
    ((), "add failure effect the cup is on the table to pick up the cup",
     "modifyAction(pickUp(self,cup),insert(on(cup,table)),post-condition(failure))"),
    ((), "remove success effect holding the knife from pick up the knife",
     "modifyAction(pickUp(self,knife),remove(holding(self,knife)),post-condition(success))"),
    ((), "remove pre condition sees the knife to pickup the knife",
     "modifyAction(pickUp(self,knife),remove(see(self,knife)),pre-condition())"),
]

ROWS = (PAPER + COMMANDS + DESCRIBE + LEARN + STEPS + CONDITIONS + LIKE + QUESTIONS + TEACHING + KNOWING
        + DIFFERENCES + DIARC_CONDITIONS)


@pytest.mark.parametrize("before,text,expected", ROWS, ids=[r[1][:60] for r in ROWS])
def test_understood(understander, context, before, text, expected):
    for b in before:
        understander.understand(b, "brad", context)
    assert understander.understand(text, "brad", context) == parse_term(expected)


def test_the_paper_dialogue_as_one_conversation(understander, context):
    got = [str(understander.understand(text, "brad", context)) for _, text, _ in PAPER]
    assert got == [str(parse_term(e)) for _, _, e in PAPER]


def test_speaker_decides_me_and_i(understander):
    assert str(understander.understand("pass me the knife", "andy")) == "pass(self,andy,knife)"
    assert str(understander.understand("after you hand me the cup I am holding it", "laura")) == \
        "modifyAction(handOver(self,laura,cup),insert(holding(laura,cup)),post-condition(success))"


def test_context_remembers_the_object_and_learned_phrases(understander):
    ctx = DialogueContext()
    understander.understand("find the spoon", "brad", ctx)
    assert ctx.last_object == Const("spoon")
    understander.understand("to do a wave, raise your right arm and lower your right arm", "brad", ctx)
    assert "wave" in ctx.learned.actions
    assert str(understander.understand("do a wave", "brad", ctx)) == "wave(self)"
    assert str(understander.understand("do a wave", "brad", DialogueContext())) != "wave(self)"


def test_generic_actions_need_no_lexicon_entry(understander):
    assert str(understander.understand("do action 3 with the ball, andy and left", "brad")) == \
        "action_3(ball,andy,left)"
    assert str(understander.understand("when you do action 3, do action 1 with yourself at the end", "brad")) == \
        "modifyAction(action_3,insert(action_1(self)),step())".replace("action_3,", "action_3(),", 1)


def test_parse_lines_is_one_dialogue_with_errors_inline():
    out = parse_lines(["Pick up the knife.", "After you pick up the object successfully you are holding the object.",
                       "when you florp the knife, stand up", ""], "brad")
    assert out[0] == "pickUp(self,knife)"
    assert out[1] == "modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))"
    assert out[2].startswith("error: Sorry, I don't understand") and "florp" in out[2]
    assert out[3].startswith("error: ")
    assert len(out) == 4


