name: pass
params:
  - act1: agent
  - act2: agent
  - obj: object
pre: []
operating: []
post: []
failure: []
steps:
  - findObj(?act1,?obj)
  - graspObj(?act1,?obj)
  - moveObj(?act1,?obj,up)
  - moveObj(?act1,?obj,forward)
  - releaseObj(?act1,?obj)
