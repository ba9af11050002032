# The one lexicon of minidiarc's language: understanding (components/nl/understanding.py) and generation
# (components/nl/generation.py) both read it, so whatever the robot says about a step or a condition it can
# also understand.
#
# actions:    action name -> its parameters by role (the first, `actor`, is the clause's subject and is
#             never spoken as an argument) and its verb-phrase frames. The FIRST frame is the one the robot
#             says; all are understood. A frame is words and {role} slots; a role's type is given by
#             `roles` below. A slot {role=constant} fixes the role to that constant and is not said:
#             "look up {bodypart=head}" is raise with the head. The robot says a step by the first frame
#             whose fixed roles are the step's own arguments ("I look up"), else by the first frame that
#             fixes none. `bare` is how the action is named without arguments ("I am not able to crouch").
# verbs:      irregular verb forms (s-form, -ing form); regular ones are made by rule.
# constants:  constant name -> its type and the words that name it (several words make one name); a group
#             lists its `members`, and objects said together ("the fork and the knife") name the smallest
#             group that holds them all.
# predicates: predicate name -> argument types, and how a state is said: `be` forms are said after a form
#             of "to be" ("I am holding the knife"), `verb` forms after the subject with the verb inflected
#             ("Andy sees the cup"); {0}, {1} are the arguments; `subject` is the argument said first.
# phrases:    whole utterances with a fixed meaning (after normalisation: lower case, no punctuation).

roles:
  actor: agent
  recipient: agent
  other: agent
  object: object
  destination: object
  direction: direction
  bodypart: bodypart

actions:
  pass:
    params: [actor, recipient, object]
    frames: ["pass {recipient} {object}", "pass {object} to {recipient}"]
  handOver:
    params: [actor, recipient, object]
    frames: ["hand {recipient} {object}", "hand {object} to {recipient}", "hand over {object} to {recipient}",
             "hand {object} over to {recipient}", "give {recipient} {object}", "give {object} to {recipient}"]
    bare: hand things over
  pickUp:
    params: [actor, object]
    frames: ["pick up {object}", "pick {object} up", "lift {object}", "pickup {object}"]
  placeOn:
    params: [actor, object, destination]
    frames: ["place {object} on {destination}", "put {object} on {destination}", "put {object} down on {destination}",
             "put {object} on top of {destination}", "place {object} on top of {destination}",
             "lay {object} on {destination}",
             "move {object} onto {destination}", "put {object} onto {destination}", "place {object} onto {destination}"]
  moveObj:
    params: [actor, object, direction]
    frames: ["move {object} {direction}"]
  releaseObj:
    params: [actor, object]
    frames: ["release {object}", "let go of {object}", "drop {object}", "put down {object}", "put {object} down",
             "set down {object}", "set {object} down"]
  findObj:
    params: [actor, object]
    frames: ["find {object}", "look for {object}"]
  graspObj:
    params: [actor, object]
    frames: ["grab {object}", "grasp {object}", "take {object}"]
  locate:
    params: [actor, other]
    frames: ["locate {other}", "find {other}", "look for {other}"]
  raise:
    params: [actor, bodypart]
    frames: ["raise {bodypart}", "lift {bodypart}", "put {bodypart} up", "raise {bodypart} up", "lift {bodypart} up",
             "tilt {bodypart} up", "tilt {bodypart} back", "look up {bodypart=head}", "look upward {bodypart=head}",
             "look upwards {bodypart=head}"]
  lower:
    params: [actor, bodypart]
    frames: ["lower {bodypart}", "put {bodypart} down", "lower {bodypart} down", "tilt {bodypart} down",
             "tilt {bodypart} forward", "look down {bodypart=head}", "look downward {bodypart=head}",
             "look downwards {bodypart=head}"]
  crouch:
    params: [actor]
    frames: ["crouch down", "crouch"]
    bare: crouch
  standUp:
    params: [actor]
    frames: ["stand up"]
  squat:
    params: [actor]
    frames: ["do a squat", "squat"]
    bare: squat
  setTable:
    params: [actor]
    frames: ["set the table", "lay the table"]
    bare: set the table
  clearPlate:
    params: [actor]
    frames: ["clear the plate", "clean the plate", "clear off the plate"]
    bare: clear the plate
  placeLeftOf:
    params: [actor, object, destination]
    frames: ["put {object} left of {destination}", "put {object} to the left of {destination}",
             "put {object} on the left of {destination}", "place {object} left of {destination}",
             "place {object} to the left of {destination}", "place {object} on the left of {destination}",
             "lay {object} left of {destination}", "lay {object} to the left of {destination}",
             "put {object} on the left side of {destination}", "put {object} to the left side of {destination}",
             "place {object} on the left side of {destination}", "place {object} to the left side of {destination}",
             "move {object} to the left of {destination}", "move {object} to the left side of {destination}"]
    bare: put things left of others
  placeRightOf:
    params: [actor, object, destination]
    frames: ["put {object} right of {destination}", "put {object} to the right of {destination}",
             "put {object} on the right of {destination}", "place {object} right of {destination}",
             "place {object} to the right of {destination}", "place {object} on the right of {destination}",
             "lay {object} right of {destination}", "lay {object} to the right of {destination}",
             "put {object} on the right side of {destination}", "put {object} to the right side of {destination}",
             "place {object} on the right side of {destination}", "place {object} to the right side of {destination}",
             "move {object} to the right of {destination}", "move {object} to the right side of {destination}"]
    bare: put things right of others
  takeOff:
    params: [actor, object, destination]
    frames: ["take {object} off {destination}", "take {object} off of {destination}", "take {object} from {destination}",
             "take {object} out of {destination}", "lift {object} off {destination}", "get {object} off {destination}",
             "move {object} off {destination}", "clear {object} off {destination}", "pick {object} off {destination}",
             "pick up {object} from {destination}", "pick {object} up off {destination}"]
    bare: take things off others
  emptyInto:
    params: [actor, object, destination]
    frames: ["empty {object} into {destination}", "empty {object} in {destination}", "empty out {object} into {destination}",
             "tip {object} into {destination}", "dump {object} into {destination}", "dump {object} in {destination}",
             "throw out {object} into {destination}"]
    bare: empty things into others
  tipInto:
    params: [actor, object, destination]
    frames: ["tip {object} out over {destination}", "turn {object} over above {destination}"]
    bare: tip things out over others


# asks: the ways people ask for a description of a skill, or whether the robot knows one; X is the skill,
# said as an order ("pass me the knife") or a gerund ("passing me the knife"). Read by the pipeline
# (components/nl/pipeline.py) when the grammar does not read the sentence.
asks:
  describe: ["talk me through how you X", "talk me through X", "walk me through how you X", "walk me through X",
             "which steps do you take to X", "what steps do you take to X", "what steps do you go through to X",
             "which steps do you go through to X", "what do you do to X", "what do you do when you X",
             "how exactly do you X", "how do you X exactly", "how would you go about X", "how do you go about X",
             "how would you X", "tell me what you do to X", "tell me what you do when you X", "tell me how you X",
             "tell me how to X", "explain how you X", "explain to me how you X", "explain how to X",
             "explain X", "tell me the steps for X", "tell me the steps to X", "what are the steps for X",
             "what are the steps to X", "what are your steps for X", "the steps for X", "steps for X",
             "what does X involve", "what does X involve for you", "what is involved in X",
             "what is the procedure for X", "how does X work", "how do you do X", "show me how you X",
             "describe how you X", "describe X", "give me the steps for X", "list the steps for X",
             "list the steps of X", "what is your process for X", "what is the process for X",
             "break down X", "break down how you X", "explain the steps of X", "how is X done",
             "explain what you do when you X", "explain what you do to X", "what happens when you X",
             "tell me what happens when you X", "what exactly do you do to X", "what do you do exactly to X"]
  knows_how: ["is X something you know how to do", "is X something you can do", "do you know how to X",
              "are you able to X", "do you know X",
              "is X something you are able to do", "do you have a way to X", "are you capable of X",
              "can you do X", "do you know the way to X"]

# synonyms: the words people use for the lexicon's own when they correct a step ("you stacked the forks" is
# putting one on the other). Only the robust reader of corrections (components/nl/ground.py) reads them;
# the robot never says them, and the strict grammar does not know them.
#   verbs:     a verb (its lemma) -> the lexicon verb it stands for, the first word of that action's frames
#   relations: where a thing is put relative to another -> the words between {object} and {destination} of
#              the frames that put it there; next_to is "the free side" of the other thing
#   toward:    words that, before a person, mean "toward them"; away: words that mean the robot's forward
#   people:    words for the other person of the task (the recipient): "him", "the man"
#   perceive:  actions that only look (a step inserted "first" goes after them, before the first that acts)
synonyms:
  verbs:
    bring: move
    push: move
    shove: move
    slide: move
    carry: move
    extend: move
    reach: move
    hold: move
    send: move
    swing: move
    offer: move
    movement: move
    motion: move
    travel: move
    direct: move
    aim: move
    come: move
    head: move
    stack: put on
    pile: put on
    set: put
    lay: put
    leave: put
    position: put
    arrange: put
    rest: put
    place: put
    go: put
    land: put
    end: put
    belong: put
    dump: empty
    tip: empty
    throw: empty
    toss: empty
    pour: empty
    chuck: empty
    trash: empty
    bin: empty
    discard: empty
    remove: take
    pull: take
    grab: take
    get: take
    clear: take
    separate: take
    lift: take
    bend: crouch
    kneel: crouch
    squat: crouch
    drop: lower
    relax: lower
    rise: stand
  phrasal:                 # two or three words that are one verb of the lexicon
    get up: stand
    get back up: stand
    come up: stand
    come back up: stand
    stand back up: stand
    be back up: stand
    back up: stand
    back on your feet: stand
    straighten up: stand
    be upright: stand
    bring down: lower
    take down: lower
    put down: lower
    let down: lower
    go down: lower
    come down: lower
    put up: raise
    throw away: empty
    throw out: empty
    toss out: empty
    chuck out: empty
    dump out: empty
    tip out: empty
    empty out: empty
    clear away: empty
    get rid of: empty
    put aside: take
    set aside: take
    move aside: take
    take out: take
  relations:
    left of: [left of, to the left of, on the left of, on the left side of, to the left side of, left side of, at the left of]
    right of: [right of, to the right of, on the right of, on the right side of, to the right side of, right side of, at the right of]
    next_to: [next to, beside, besides, alongside, by, near, close to, adjacent to, nearby, beside of, at the side of,
              to the side of, next by, side by side with, by the side of, with]
    "on": [on top of, on, onto, atop, over, upon]
    "off": [off of, off, from, out of, aside, to one side, to the side]
    into: [into, in, inside]
  toward: [toward, towards, to, closer to, near, nearer to, over to, in front of, at, within reach of, in reach of, where,
           in the direction of, in direction of, for, up to]
  # said with no person after them, these mean toward the one speaking ("bring it over here"); with a
  # possessive, toward that person ("in Brad's direction", "my way")
  toward_me: [over here, here, this way, my way, my direction, in my direction, to my hand, into my hand, to my side,
              closer, nearer, to where i am, to where i stand, where i am, where i can reach it, within my reach,
              in my reach, so i can reach it, so i can grab it, so that i can reach it, so that i can grab it]
  toward_possessive: [direction, way, side, hand, hands, reach]
  away: [forward, forwards, ahead, away, out, straight, far, further, farther, front, in front of you, in front of yourself,
         away from me, away from you, away from him, away from her, straight ahead, straight out, far away, fwd]
  people: [him, her, them, person, man, woman, human, guy, lady, user, partner, someone, somebody, receiver, recipient]
  # how a body part's state is said: up or down
  states:
    up: [in the air, up high, up in the air, above your head, over your head, raised, lifted, still up, stuck up]
    down: [by your sides, at your sides, by your side, at your side, to your sides, lowered, down again, back down]
  perceive: [findObj, locate]

verbs:
  do: {s: does, ing: doing}
  grab: {ing: grabbing}
  put: {ing: putting}
  let: {ing: letting}
  drop: {ing: dropping}
  set: {ing: setting}
  tip: {ing: tipping}
  squat: {ing: squatting}
  have: {s: has, ing: having}
  be: {s: is, ing: being}

constants:
  self: {type: agent, words: [yourself]}
  brad: {type: agent, words: [brad]}
  andy: {type: agent, words: [andy]}
  tyler: {type: agent, words: [tyler]}
  dempster: {type: agent, words: [dempster]}
  shafer: {type: agent, words: [shafer]}
  laura: {type: agent, words: [laura]}
  knife: {type: object, words: [knife]}
  mug: {type: object, words: [mug]}
  ball: {type: object, words: [ball]}
  cup: {type: object, words: [cup]}
  plate: {type: object, words: [plate]}
  fork: {type: object, words: [fork]}
  fork2: {type: object, words: [second fork, other fork, fork 2, second one]}
  spoon: {type: object, words: [spoon]}
  trash_bin: {type: object, words: [trash bin, trash can, bin, trash, garbage, garbage can, rubbish bin, waste bin]}
  bread: {type: object, words: [bread, crust]}
  cheese: {type: object, words: [cheese]}
  carrot: {type: object, words: [carrot]}
  cutlery: {type: object, words: [cutlery, silverware, utensils], members: [fork, fork2, knife, spoon]}
  table: {type: object, words: [table]}
  up: {type: direction, words: [up, upward, upwards]}
  down: {type: direction, words: [down, downward, downwards]}
  left: {type: direction, words: [left]}
  right: {type: direction, words: [right]}
  forward: {type: direction, words: [forward, forwards, ahead]}
  arms: {type: bodypart, words: [arms, hands]}
  left_arm: {type: bodypart, words: [left arm, left hand]}
  right_arm: {type: bodypart, words: [right arm, right hand]}
  legs: {type: bodypart, words: [legs]}
  head: {type: bodypart, words: [head]}

functions:
  toward: {args: [agent], words: [toward, towards]}

predicates:
  holding: {args: [agent, object], be: ["holding {1}", "carrying {1}", "holding on to {1}"],
            verb: ["hold {1}", "have {1}", "carry {1}"]}
  on: {args: [object, object], be: ["on {1}", "on top of {1}", "lying on {1}"]}
  left_of: {args: [object, object], be: ["left of {1}", "to the left of {1}", "on the left of {1}",
                                                  "on the left side of {1}", "to the left side of {1}"]}
  right_of: {args: [object, object], be: ["right of {1}", "to the right of {1}", "on the right of {1}",
                                                  "on the right side of {1}", "to the right side of {1}"]}
  in: {args: [object, object], be: ["in {1}", "inside {1}"]}
  touching: {args: [thing, thing], be: ["touching {1}"], verb: ["touch {1}"]}
  see: {args: [agent, object], verb: ["see {1}"], be: ["seeing {1}"]}
  within_reach: {args: [object, agent], be: ["within reach of {1}", "within {1}'s reach", "in reach of {1}"]}
  raised: {args: [agent, bodypart], verb: ["have {1} raised", "have {1} up"]}
  crouching: {args: [agent], be: ["crouching", "crouching down", "crouched"]}
  standing: {args: [agent], be: ["standing", "standing up"]}
  capable: {args: [agent, thing], be: ["able to {1}"]}

phrases:
  what are you doing: whatDoing(self)
  what are you doing now: whatDoing(self)
  what are you doing right now: whatDoing(self)
  what are you up to: whatDoing(self)
  what are you busy with: whatDoing(self)
  what are you working on: whatDoing(self)
  what can you do: listActions(self)
  what do you know how to do: listActions(self)
  what actions do you know: listActions(self)
  which actions do you know: listActions(self)
  list your actions: listActions(self)
  list everything you can do: listActions(self)
  tell me what you can do: listActions(self)
  what else can you do: listActions(self)
  what are you able to do: listActions(self)
  what do you know: listActions(self)
  what skills do you have: listActions(self)
  what can you do for me: listActions(self)
  what are your actions: listActions(self)
  why: explainFailure(self)
  why not: explainFailure(self)
  why did you fail: explainFailure(self)
  why did that fail: explainFailure(self)
  why can not you: explainFailure(self)
  why can not you do that: explainFailure(self)
  why did not that work: explainFailure(self)
  why did not you do it: explainFailure(self)
  what went wrong: explainFailure(self)
  what happened: explainFailure(self)
  what is wrong: explainFailure(self)
  what was the problem: explainFailure(self)
  why did that not work: explainFailure(self)
  how come: explainFailure(self)
  why could not you do it: explainFailure(self)
  why did you not do it: explainFailure(self)
  what is in your hand: queryState(self,holding(self,?x))
  what is in your hands: queryState(self,holding(self,?x))
  what is in your gripper: queryState(self,holding(self,?x))
  what do you have in your hand: queryState(self,holding(self,?x))
  what do you have in your hands: queryState(self,holding(self,?x))
  what are you holding in your hand: queryState(self,holding(self,?x))
  what are you holding in your hands: queryState(self,holding(self,?x))
  what have you got: queryState(self,holding(self,?x))
  what have you got in your hand: queryState(self,holding(self,?x))
  what have you got in your hands: queryState(self,holding(self,?x))
  execute while learning: performWhileLearning(self,yes)
  do the steps while i teach you: performWhileLearning(self,yes)
  do each step as i teach it: performWhileLearning(self,yes)
  do each step as i teach you: performWhileLearning(self,yes)
  show me each step as i teach you: performWhileLearning(self,yes)
  do not execute while learning: performWhileLearning(self,no)
  do not do the steps: performWhileLearning(self,no)
  do not do the steps while i teach you: performWhileLearning(self,no)
  do not perform the steps: performWhileLearning(self,no)
  just remember the steps: performWhileLearning(self,no)
  only remember the steps: performWhileLearning(self,no)
  just listen: performWhileLearning(self,no)
  just listen and remember: performWhileLearning(self,no)
  do not move just listen: performWhileLearning(self,no)
  do you trust me: trusts(self)
  do you believe me: trusts(self)
  do you believe what i tell you: trusts(self)
  do you believe what i say: trusts(self)
  will you believe me: trusts(self)
  what did you change: whatChanged(self)
  what changed: whatChanged(self)
  what have you changed: whatChanged(self)
  what was changed: whatChanged(self)
  what did i teach you: whatChanged(self)
  what did i just teach you: whatChanged(self)
  what have i taught you: whatChanged(self)
  what have i just taught you: whatChanged(self)
  what did i show you: whatChanged(self)
  what did i just show you: whatChanged(self)
  what did you learn: whatChanged(self)
  what did you just learn: whatChanged(self)
  what have you learned: whatChanged(self)
  what have you learnt: whatChanged(self)
  what have you just learned: whatChanged(self)
  what did you learn just now: whatChanged(self)
  what was the last thing i taught you: whatChanged(self)
  what was the last thing you learned: whatChanged(self)
  what is the last thing you learned: whatChanged(self)
  put everything back: resetScene(self)
  put everything back where it was: resetScene(self)
  put everything back the way it was: resetScene(self)
  put it all back: resetScene(self)
  put things back: resetScene(self)
  reset the scene: resetScene(self)
  reset the table: resetScene(self)
  lay the table out again: resetScene(self)
  set everything up again: resetScene(self)
  start again from the beginning: resetScene(self)
  undo: undo(self)
  undo that: undo(self)
  undo it: undo(self)
  undo the last change: undo(self)
  undo your last change: undo(self)
  take that back: undo(self)
  yes: answer(yes)
  yeah: answer(yes)
  yep: answer(yes)
  yes please: answer(yes)
  sure: answer(yes)
  ok: answer(yes)
  okay: answer(yes)
  go ahead: answer(yes)
  do it: answer(yes)
  keep it: answer(yes)
  keep the change: answer(yes)
  yes keep it: answer(yes)
  yes keep the change: answer(yes)
  yes do it: answer(yes)
  yes go ahead: answer(yes)
  no: answer(no)
  nope: answer(no)
  no thanks: answer(no)
  no thank you: answer(no)
  cancel that: answer(no)
  never mind: stopLearning(self)
  nevermind: stopLearning(self)
  forget it: stopLearning(self)
  forget that: stopLearning(self)
  stop teaching: stopLearning(self)
  stop teaching me: stopLearning(self)
  stop the lesson: stopLearning(self)
  cancel the lesson: stopLearning(self)
  forget the lesson: stopLearning(self)
  let us stop: stopLearning(self)
  let us stop the lesson: stopLearning(self)
  we will stop here: stopLearning(self)
  never mind that: stopLearning(self)
  that is all: done(self)
  that is how you do it: done(self)
  that is how it is done: done(self)
  and that is it: done(self)
  and that is how you do it: done(self)
  that is the whole thing: done(self)
  that is all there is to it: done(self)
  that is it: done(self)
  that is everything: done(self)
  that will be all: done(self)
  that is all for now: done(self)
  that is all the differences: done(self)
  those are all the differences: done(self)
  that is the only difference: done(self)
  no that is all: done(self)
  no that is it: done(self)
  no other differences: done(self)
  no more differences: done(self)
  there are no other differences: done(self)
  there are no more differences: done(self)
  there are no differences: done(self)
  no differences: done(self)
  nothing else: done(self)
  nothing more: done(self)
  no more: done(self)
  none: done(self)
  i am done: done(self)
  we are done: done(self)
  you are done: done(self)
  we are finished: done(self)
  i am finished: done(self)
  that is the end: done(self)
  the end: done(self)
  end of lesson: done(self)
  finished: done(self)
  done: done(self)
  thank you: thank(self)
  thanks: thank(self)
  thank you very much: thank(self)
  thanks a lot: thank(self)
  thank you so much: thank(self)
  many thanks: thank(self)
  great thanks: thank(self)
  good job: thank(self)
  well done: thank(self)
  nice job: thank(self)
  good work: thank(self)
  great job: thank(self)
  great work: thank(self)
  nicely done: thank(self)
  cheers: thank(self)
  perfect: thank(self)
  excellent: thank(self)
  awesome: thank(self)
  very good: thank(self)
  thank you robot: thank(self)
  thanks so much: thank(self)
  hello: greet(self)
  hi: greet(self)
  hey: greet(self)
  hi there: greet(self)
  hello there: greet(self)
  hey there: greet(self)
  good morning: greet(self)
  good afternoon: greet(self)
  good evening: greet(self)
  greetings: greet(self)
  howdy: greet(self)
  what is your name: greet(self,name)
  who are you: greet(self,name)
  what are you called: greet(self,name)
  what should i call you: greet(self,name)
  tell me your name: greet(self,name)
  introduce yourself: greet(self,name)
  goodbye: greet(self,goodbye)
  good bye: greet(self,goodbye)
  bye: greet(self,goodbye)
  bye bye: greet(self,goodbye)
  see you: greet(self,goodbye)
  see you later: greet(self,goodbye)
  see you soon: greet(self,goodbye)
  good night: greet(self,goodbye)
  farewell: greet(self,goodbye)
  talk to you later: greet(self,goodbye)
  sorry: greet(self,apology)
  i am sorry: greet(self,apology)
  oops: greet(self,apology)
  my bad: greet(self,apology)
  my mistake: greet(self,apology)
  sorry about that: greet(self,apology)
  nice to meet you: greet(self,meeting)
  pleased to meet you: greet(self,meeting)
  good to meet you: greet(self,meeting)
  how are you: greet(self,wellbeing)
  how are you doing: greet(self,wellbeing)
  how is it going: greet(self,wellbeing)
  do not: answer(no)
  do not do that: answer(no)
  no cancel that: answer(no)
  no do not: answer(no)
  no leave it: answer(no)
  leave it as it was: answer(no)
  no leave it as it was: answer(no)
  do not change it: answer(no)
  no do not change it: answer(no)
  stop: cancel(self)
  cancel: cancel(self)
  halt: cancel(self)
  stop it: cancel(self)
  stop that: cancel(self)
  stop now: cancel(self)
  do it again: doAgain(self)
  do that again: doAgain(self)
  again: doAgain(self)
  once more: doAgain(self)
  one more time: doAgain(self)
  repeat that: doAgain(self)
  repeat it: doAgain(self)
  do the same again: doAgain(self)
  stop doing that: cancel(self)
  stop doing it: cancel(self)
  stop what you are doing: cancel(self)
  freeze: cancel(self)
  wait: cancel(self)
  wait a moment: cancel(self)
  wait a second: cancel(self)
  hold on: cancel(self)
  hang on: cancel(self)
