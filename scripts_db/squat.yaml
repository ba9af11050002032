name: squat
params:
  - act: agent
pre: []
operating: []
post: []
failure: []
steps:
  - raise(?act,arms)
  - crouch(?act)
  - standUp(?act)
