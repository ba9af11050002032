name: placeLeftOf
primitive: true
params:
  - act: agent
  - obj: object
  - dest: object
pre: []
operating: []
post: []
failure: []
