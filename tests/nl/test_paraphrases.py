"""The word classes and frames that let a person say a thing their own way (issue: held-out dialogues and
utterances nobody has seen): teaching openers read from their parts, quantifiers before a noun, contractions
typed without an apostrophe, verbs never heard, a body part or particle said with an action that takes no
arguments, a known verb in a sense the robot has no action for, and the bare name of a new action."""

import pytest

from minidiarc.agent.errors import NotUnderstoodError
from minidiarc.agent.terms import parse_term
from minidiarc.components.nl import DialogueContext
from minidiarc.components.nl.lexicon import Slot, bare_of, phrasing_entry
from minidiarc.components.nl.tokens import words_of

P = parse_term


def understood(understander, text, ctx=None, speaker="brad"):
    return understander.understand(text, speaker, ctx if ctx is not None else DialogueContext())


@pytest.mark.parametrize("who", ["I will", "I'm going to", "let me", "I'd like to", "we are going to", "I need to"])
@pytest.mark.parametrize("how", ["teach you how to", "teach you to", "show you how to"])
def test_a_lesson_opens_however_the_opener_is_put_together(understander, who, how):
    assert understood(understander, f"{who} {how} bow.") == P("beginLearning(self,bow(self))")


@pytest.mark.parametrize("text", ["I want you to learn to wave.", "Here is how you wave.",
                                  "You will learn how to wave.", "I am teaching you to wave."])
def test_other_openers_name_the_action_taught(understander, text):
    assert understood(understander, text) == P("beginLearning(self,wave(self))")


def test_a_teaching_opener_without_an_action_is_still_refused(understander):
    with pytest.raises(NotUnderstoodError, match="stops too early"):
        understood(understander, "I will teach you")


@pytest.mark.parametrize("text", ["lower both arms", "lower both of your arms", "lower all of your arms",
                                  "lower each of your arms"])
def test_quantifiers_before_a_noun_are_fillers(understander, text):
    assert understood(understander, text) == P("lower(self,arms)")


def test_a_quantifier_does_not_hide_a_group_or_a_fixed_phrase(understander):
    assert understood(understander, "put all the cutlery on the table") == P("placeOn(self,cutlery,table)")
    assert understood(understander, "at the same time, raise your arms and shafer raise your arms") == \
        P("together(raise(self,arms),raise(shafer,arms))")


def test_contractions_typed_without_an_apostrophe_open():
    assert [w for w, _ in words_of("thats it, dont drop it, im done")] == \
        ["that", "is", "it", ",", "do", "not", "drop", "it", ",", "i", "am", "done"]
    assert [w for w, _ in words_of("that's it")] == [w for w, _ in words_of("thats it")]


def test_a_contraction_without_apostrophe_reads_like_the_one_with(understander):
    assert understood(understander, "Okay thats it") == P("done(self)")
    assert understood(understander, "when you pass me the knife dont release it") == \
        understood(understander, "when you pass me the knife don't release it") == \
        P("modifyAction(pass(self,brad,knife),remove(releaseObj(self,knife)),step())")
    ctx = DialogueContext()
    understood(understander, "I will teach you how to nod", ctx)
    assert understood(understander, "thats how you nod", ctx) == P("endLearning(self,nod(self))")


@pytest.mark.parametrize("text, reason", [
    ("walk forward", "Sorry, I don't understand the word 'walk': I do not know how to walk forward. You can teach me: "
                     "say 'I will teach you how to walk forward'."),
    ("walk to me", "Sorry, I don't understand the word 'walk': I do not know how to walk to you. You can teach me: "
                   "say 'I will teach you how to walk to me'."),
    ("could you walk the ball for me?", "Sorry, I don't understand the word 'walk': I do not know how to walk the "
                                        "ball. You can teach me: say 'I will teach you how to walk the ball'."),
])
def test_a_verb_never_heard_is_refused_with_what_teaching_it_takes(understander, text, reason):
    with pytest.raises(NotUnderstoodError) as e:
        understood(understander, text)
    assert str(e.value) == reason and e.value.word == "walk"


def test_a_word_never_heard_that_names_no_order_is_refused_plainly(understander):
    with pytest.raises(NotUnderstoodError) as e:
        understood(understander, "walk is fun")
    assert str(e.value) == "Sorry, I don't understand the word 'walk'."


def test_a_slip_of_a_known_word_is_refused_with_what_was_meant(understander):
    with pytest.raises(NotUnderstoodError) as e:
        understood(understander, "rasie your arms")
    assert e.value.suggestion == "raise" and "the word 'rasie'" in str(e.value)


def test_an_action_without_arguments_said_with_the_body_part_it_moves(understander):
    ctx = DialogueContext()
    understood(understander, "I will teach you how to nod", ctx)
    understood(understander, "that is how you nod", ctx)
    for text in ("nod your head", "nod your head down", "nod"):
        assert understood(understander, text, ctx) == P("nod(self)"), text
    assert understood(understander, "squat down") == P("squat(self)")
    assert understood(understander, "raise your head") == P("raise(self,head)")     # its own argument


def test_a_body_part_is_no_manner_of_an_action_with_arguments(understander):
    with pytest.raises(NotUnderstoodError):
        understood(understander, "pass your head")
    with pytest.raises(NotUnderstoodError):
        understood(understander, "squat your head your arms")


@pytest.mark.parametrize("text", ["stand", "could you please stand", "please stand"])
def test_a_verb_whose_particle_goes_unsaid(understander, text):
    assert understood(understander, text) == P("standUp(self)")


def test_only_a_particle_goes_unsaid(understander):
    with pytest.raises(NotUnderstoodError, match="missing"):
        understood(understander, "look")                 # "look for": no direction word
    with pytest.raises(NotUnderstoodError, match="missing"):
        understood(understander, "pass the knife")


def test_a_known_verb_in_a_sense_the_robot_has_no_action_for(understander):
    ctx = DialogueContext()
    assert understood(understander, "turn right", ctx) == P("turn(self,right)")
    assert understood(understander, "move left", ctx) == P("move(self,left)")
    assert understood(understander, "turn the cup over above the plate") == P("tipInto(self,cup,plate)")


def test_a_known_verb_read_part_way_is_a_mistake_not_a_new_action(understander):
    with pytest.raises(NotUnderstoodError, match="'knife' in 'raise the knife'"):
        understood(understander, "raise the knife")     # raise would take another action's name
    with pytest.raises(NotUnderstoodError, match="'andy' in 'pick up andy'"):
        understood(understander, "pick up andy")
    with pytest.raises(NotUnderstoodError):
        understood(understander, "first turn right")     # only a plain order is read so


@pytest.mark.parametrize("text", ["What did I just teach you?", "what have you learned", "What did you learn?"])
def test_asking_what_was_taught_last(understander, text):
    assert understood(understander, text) == P("whatChanged(self)")


def test_the_bare_name_of_a_new_action_keeps_a_word_for_what_it_asks_for(understander):
    ctx = DialogueContext()
    understood(understander, "I will teach you how to dance with shafer", ctx)
    understood(understander, "I will teach you how to serve me the plate", ctx)
    understood(understander, "I will teach you how to put the cup into the bin", ctx)
    bare = {name: a.bare for name, a in ctx.learned.actions.items()}
    assert bare == {"dance": "dance with someone", "serve": "serve", "put": "put something into something"}
    assert bare_of(["walk", "to", Slot("object", "object")]) == "walk to something"
    assert phrasing_entry("dance", [("a1", "agent"), ("a2", "agent")], ["dance with {a2}"])["bare"] == \
        "dance with someone"


@pytest.mark.parametrize("text, goal", [
    ("can you describe how to do a squat", "describeAction(self,squat(self))"),
    ("can you forget how to do a squat", "forgetAction(self,squat)"),
    ("can you have andy pick up the ball", "pickUp(andy,ball)"),
    ("can you do a squat", "knowsHow(self,squat(self))"),            # a question of know-how still
])
def test_can_you_before_a_request_is_polite_not_a_question(understander, text, goal):
    assert understood(understander, text) == P(goal)


def test_the_words_after_do_are_the_name_only_while_a_frame_is_said(understander):
    assert understood(understander, "when you do a squat lower your arms last") == \
        P("modifyAction(squat(self),insert(lower(self,arms)),step())")
    assert understood(understander, "do a squat") == P("squat(self)")
    assert understood(understander, "do the jumping jack") == P("jumpingJack()")


@pytest.mark.parametrize("text", ["now you know how to nod", "ok, now you know how to nod", "you now know how to nod"])
def test_now_you_know_ends_a_lesson(understander, text):
    ctx = DialogueContext()
    understood(understander, "I will teach you how to nod", ctx)
    assert understood(understander, text, ctx) == P("endLearning(self,nod(self))")


@pytest.mark.parametrize("text, goal", [("great job", "thank(self)"), ("cheers", "thank(self)"),
                                        ("you're done", "done(self)"), ("what happened?", "explainFailure(self)"),
                                        ("list everything you can do", "listActions(self)"),
                                        ("explain what you do to squat", "describeAction(self,squat(self))")])
def test_more_ways_of_the_fixed_requests(understander, text, goal):
    assert understood(understander, text) == P(goal)


@pytest.mark.parametrize("text", ["when you pass me the knife, make sure you are holding it",
                                  "when you pass me the knife, you must be holding it",
                                  "whenever you pass me the knife you have to be holding it"])
def test_a_state_said_after_when_is_what_must_hold_first(understander, text):
    assert understood(understander, text) == \
        P("modifyAction(pass(self,brad,knife),insert(holding(self,knife)),pre-condition())")


def test_an_order_after_when_is_still_a_step(understander):
    assert understood(understander, "when you pass me the knife, you must locate me") == \
        P("modifyAction(pass(self,brad,knife),insert(locate(self,brad)),step())")
    assert understood(understander, "when you pass me the knife, make sure you locate me") == \
        P("modifyAction(pass(self,brad,knife),insert(locate(self,brad)),step())")


@pytest.mark.parametrize("text, reason", [
    ("pass me the bottle", "Sorry, I don't know anything called 'bottle'."),
    ("pass Tom the cup", "Sorry, I don't know anyone called 'Tom'."),
    ("pass the cup to Tom", "Sorry, I don't know anyone called 'Tom'."),
    ("pick up the red cup",
     "Sorry, I don't understand 'red' in 'pick up the red cup': I know the cup, but not what 'red' says about it."),
])
def test_a_word_never_heard_where_a_thing_or_person_goes_is_said_as_such(understander, text, reason):
    with pytest.raises(NotUnderstoodError) as e:
        understood(understander, text)
    assert str(e.value) == reason


def test_a_slip_where_a_thing_goes_is_still_offered_its_correction(understander):
    with pytest.raises(NotUnderstoodError) as e:
        understood(understander, "pass me the knfe")
    assert e.value.suggestion == "knife"


@pytest.mark.parametrize("text, goal", [
    ("is the fork to the left of the plate", "queryState(self,left_of(fork,plate))"),
    ("is the knife on the right side of the plate", "queryState(self,right_of(knife,plate))"),
    ("make sure the fork is to the left side of the plate", "left_of(fork,plate)"),
])
def test_a_state_said_with_its_article_is_heard(understander, text, goal):
    assert understood(understander, text) == P(goal)


@pytest.mark.parametrize("text, goal", [
    ("could you place the knife on the right side of the plate", "placeRightOf(self,knife,plate)"),
    ("move the fork to the left of the plate", "placeLeftOf(self,fork,plate)"),
    ("lay the fork on the plate", "placeOn(self,fork,plate)"),
    ("put the cup onto the plate", "placeOn(self,cup,plate)"),
    ("move the fork left", "moveObj(self,fork,left)"),
    ("set the table", "setTable(self)"),
])
def test_placing_said_with_other_verbs_and_sides(understander, text, goal):
    assert understood(understander, text) == P(goal)


@pytest.mark.parametrize("text", ["goodbye", "bye shafer", "see you later", "good night, dempster"])
def test_taking_leave_is_a_greeting_of_its_own(understander, text):
    assert understood(understander, text) == P("greet(self,goodbye)")


@pytest.mark.parametrize("text, goal", [("tell andy to pick up the ball", "pickUp(andy,ball)"),
                                        ("ask shafer to stand up", "standUp(shafer)"),
                                        ("get andy to hand me the knife", "handOver(andy,brad,knife)"),
                                        ("tell me how to do a squat", "describeAction(self,squat(self))")])
def test_a_request_passed_on_is_the_others_step(understander, text, goal):
    assert understood(understander, text) == P(goal)


def test_an_action_said_in_full_is_described_before_one_with_arguments_unsaid(understander):
    assert understood(understander, "how do you set the table?") == P("describeAction(self,setTable(self))")
    assert understood(understander, "how do you pick up") == P("describeAction(self,pickUp(self,?object))")


@pytest.mark.parametrize("text, goal", [("sorry", "greet(self,apology)"), ("sorry dempster", "greet(self,apology)"),
                                        ("nice to meet you", "greet(self,meeting)"),
                                        ("how are you?", "greet(self,wellbeing)")])
def test_the_social_formulas_are_greetings_of_their_kind(understander, text, goal):
    assert understood(understander, text) == P(goal)


def test_a_sentence_with_an_auxiliary_is_no_order_of_an_unknown_action(understander):
    with pytest.raises(NotUnderstoodError, match="the word 'name'"):
        understood(understander, "my name is brad")


@pytest.mark.parametrize("text, goal", [("let's crouch down", "crouch(self)"),
                                        ("let us do a squat", "squat(self)"),
                                        ("let us stop", "stopLearning(self)"),       # the fixed phrase first
                                        ("let go of the knife", "releaseObj(self,knife)")])
def test_let_us_suggests_doing_it(understander, text, goal):
    assert understood(understander, text) == P(goal)


@pytest.mark.parametrize("text, goal", [("you raise your arms", "raise(self,arms)"),
                                        ("first you raise your arms", "raise(self,arms)"),
                                        ("then you should stand up", "standUp(self)"),
                                        ("you need to crouch", "crouch(self)")])
def test_a_step_said_as_what_the_robot_does(understander, text, goal):
    assert understood(understander, text) == P(goal)


def test_a_step_said_as_what_the_robot_does_is_not_a_state(understander):
    assert understood(understander, "are you holding the knife") == P("queryState(self,holding(self,knife))")
    assert understood(understander, "you should be holding the knife") == P("holding(self,knife)")


def test_in_a_lesson_a_step_with_first_or_last_is_the_next_step(understander):
    with pytest.raises(NotUnderstoodError, match="which action"):
        understood(understander, "raise your arms first")
    ctx = DialogueContext(session={"learning": ["bow(self)"]})
    assert understood(understander, "raise your arms first", ctx) == P("raise(self,arms)")
    assert understood(understander, "lower your arms at the end", ctx) == P("lower(self,arms)")


@pytest.mark.parametrize("word", ["jump", "blorp"])
def test_a_lone_word_never_heard_is_not_understood_but_may_be_taught(understander, word):
    with pytest.raises(NotUnderstoodError) as e:
        understood(understander, f"{word}!")
    assert str(e.value) == (f"Sorry, I don't understand the word '{word}'; if it is something to do, you can teach "
                            f"me: say 'I will teach you how to {word}'.")


@pytest.mark.parametrize("text, goal", [
    ("tell me what you see", "queryState(self,see(self,?x))"),
    ("Can you tell me what you are holding?", "queryState(self,holding(self,?x))"),
    ("could you please tell me who is holding the knife", "queryState(self,holding(?x,knife))"),
    ("I wonder what is on the table.", "queryState(self,on(?x,table))"),
    ("tell me where the cup is", "whereIs(self,cup)"),
    ("please tell me what you can do", "listActions(self)"),
    ("what have you got?", "queryState(self,holding(self,?x))"),
    ("What's in your hands?", "queryState(self,holding(self,?x))"),
    ("are you carrying anything?", "queryState(self,holding(self,?x))"),
    ("is Andy carrying the cup?", "queryState(self,holding(andy,cup))"),
    ("Is there a knife on the table?", "queryState(self,on(knife,table))"),
    ("is there anything in the trash bin?", "queryState(self,in(?x,trash_bin))"),
    ("what is there on the table?", "queryState(self,on(?x,table))"),
])
def test_a_question_put_as_a_request_or_in_other_words(understander, text, goal):
    assert understood(understander, text) == P(goal)


def test_tell_me_is_no_filler_before_what_is_not_a_question(understander):
    with pytest.raises(NotUnderstoodError):
        understood(understander, "tell me a story")


@pytest.mark.parametrize("text", ["show me the knife is like pass me the knife but remove release the knife",
                                  "show me the knife is like pass me the knife remove release the knife",
                                  "show me the knife is like pass me the knife except release the knife",
                                  "show me the knife is like pass me the knife except that you don't release it"])
def test_a_like_form_without_a_step_said_other_ways(understander, text):
    assert understood(understander, text) == \
        P("modifyAction(show(self,brad,knife),pass(self,brad,knife),remove(releaseObj(self,knife)),step())")


@pytest.mark.parametrize("text", ["When you pass me the knife, move it toward me, not forward.",
                                  "when passing me the knife, move it towards me rather than forward",
                                  "When you pass me the knife, don't move it forward, move it toward me."])
def test_the_first_case_s_replacement_said_other_ways(understander, text):
    assert understood(understander, text) == P(
        "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())")
