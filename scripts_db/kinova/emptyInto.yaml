# Empty a container into another: take it, tip it out over the other, put it back down where it was.
name: emptyInto
params:
  - act: agent
  - obj: object
  - dest: object
pre: []
operating: []
post: []
failure: []
steps:
  - graspObj(?act,?obj)
  - tipInto(?act,?obj,?dest)
  - placeOn(?act,?obj,table)
