name: releaseObj
primitive: true
params:
  - act: agent
  - obj: object
pre: []
operating: []
post: []
failure: []
