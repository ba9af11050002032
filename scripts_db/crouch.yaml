name: crouch
primitive: true
params:
  - act: agent
pre: []
operating: []
post:
  - crouching(?act)
  - not(standing(?act))
failure: []
