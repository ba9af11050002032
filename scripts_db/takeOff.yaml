name: takeOff
primitive: true
params:
  - act: agent
  - obj: object
  - from: object
pre: []
operating: []
post: []
failure: []
