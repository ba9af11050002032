name: graspObj
primitive: true
params:
  - act: agent
  - obj: object
pre: []
operating: []
post: []
failure: []
