# The paper's user-study task "setting the table" (Kinova Gen 3), flawed as shown to participants: the
# second fork is put on the first, so the two forks lie on top of each other next to the plate.
name: setTable
description: set the table
params:
  - act: agent
pre: []
operating: []
post: []
failure: []
steps:
  - pickUp(?act,fork)
  - placeLeftOf(?act,fork,plate)
  - pickUp(?act,fork2)
  - placeOn(?act,fork2,fork)
  - pickUp(?act,knife)
  - placeRightOf(?act,knife,plate)
