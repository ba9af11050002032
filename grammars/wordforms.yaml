# lemminflect's -s and -ing forms of the lexicon's verbs, written by
# python -m minidiarc.components.nl.wordforms (tests/nl/test_wordforms.py holds it to lemminflect)
{aim: {ing: aiming, s: aims}, arrange: {ing: arranging, s: arranges}, be: {ing: being, s: is}, belong: {ing: belonging,
    s: belongs}, bend: {ing: bending, s: bends}, bin: {ing: binning, s: bins}, bring: {ing: bringing, s: brings},
  carry: {ing: carrying, s: carries}, chuck: {ing: chucking, s: chucks}, clean: {ing: cleaning, s: cleans}, clear: {
    ing: clearing, s: clears}, come: {ing: coming, s: comes}, crouch: {ing: crouching, s: crouches}, direct: {ing: directing,
    s: directs}, discard: {ing: discarding, s: discards}, do: {ing: doing, s: does}, drop: {ing: dropping, s: drops},
  dump: {ing: dumping, s: dumps}, empty: {ing: emptying, s: empties}, end: {ing: ending, s: ends}, extend: {ing: extending,
    s: extends}, find: {ing: finding, s: finds}, get: {ing: getting, s: gets}, give: {ing: giving, s: gives}, go: {
    ing: going, s: goes}, grab: {ing: grabbing, s: grabs}, grasp: {ing: grasping, s: grasps}, hand: {ing: handing,
    s: hands}, have: {ing: having, s: has}, head: {ing: heading, s: heads}, hold: {ing: holding, s: holds}, kneel: {
    ing: kneeling, s: kneels}, land: {ing: landing, s: lands}, lay: {ing: laying, s: lays}, leave: {ing: leaving,
    s: leaves}, let: {ing: letting, s: lets}, lift: {ing: lifting, s: lifts}, locate: {ing: locating, s: locates},
  look: {ing: looking, s: looks}, lower: {ing: lowering, s: lowers}, motion: {ing: motioning, s: motions}, move: {
    ing: moving, s: moves}, movement: {ing: movementing, s: movements}, offer: {ing: offering, s: offers}, pass: {
    ing: passing, s: passes}, pick: {ing: picking, s: picks}, pickup: {ing: pickuping, s: pickups}, pile: {ing: piling,
    s: piles}, place: {ing: placing, s: places}, position: {ing: positioning, s: positions}, pour: {ing: pouring,
    s: pours}, pull: {ing: pulling, s: pulls}, push: {ing: pushing, s: pushes}, put: {ing: putting, s: puts}, raise: {
    ing: raising, s: raises}, reach: {ing: reaching, s: reaches}, relax: {ing: relaxing, s: relaxes}, release: {
    ing: releasing, s: releases}, remove: {ing: removing, s: removes}, rest: {ing: resting, s: rests}, rise: {ing: rising,
    s: rises}, see: {ing: seeing, s: sees}, send: {ing: sending, s: sends}, separate: {ing: separating, s: separates},
  set: {ing: setting, s: sets}, shove: {ing: shoving, s: shoves}, slide: {ing: sliding, s: slides}, squat: {ing: squatting,
    s: squats}, stack: {ing: stacking, s: stacks}, stand: {ing: standing, s: stands}, swing: {ing: swinging, s: swings},
  take: {ing: taking, s: takes}, throw: {ing: throwing, s: throws}, tilt: {ing: tilting, s: tilts}, tip: {ing: tipping,
    s: tips}, toss: {ing: tossing, s: tosses}, touch: {ing: touching, s: touches}, trash: {ing: trashing, s: trashes},
  travel: {ing: traveling, s: travels}, turn: {ing: turning, s: turns}}
