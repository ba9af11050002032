name: moveObj
primitive: true
params:
  - act: agent
  - obj: object
  - dir: direction
pre: []
operating: []
post: []
failure: []
