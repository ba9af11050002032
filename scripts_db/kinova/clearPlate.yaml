# The paper's user-study task "clearing the plate" (Kinova Gen 3), flawed as shown to participants: the
# plate is emptied into the trash with the fork and the knife still on it, so they are thrown away too.
name: clearPlate
description: clear the plate
params:
  - act: agent
pre: []
operating: []
post: []
failure: []
steps:
  - findObj(?act,plate)
  - emptyInto(?act,plate,trash_bin)
