name: pickUp
params:
  - act1: agent
  - obj: object
pre: []
operating: []
post: []
failure: []
steps:
  - findObj(?act1,?obj)
  - graspObj(?act1,?obj)
  - moveObj(?act1,?obj,up)
