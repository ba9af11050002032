name: crouch
primitive: true
params:
  - act: agent
pre: []
operating: []
post: []
failure: []
