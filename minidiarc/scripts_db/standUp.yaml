name: standUp
primitive: true
params:
  - act: agent
pre: []
operating: []
post: []
failure: []
