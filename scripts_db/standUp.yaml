name: standUp
primitive: true
params:
  - act: agent
pre: []
operating: []
post:
  - standing(?act)
  - not(crouching(?act))
failure: []
