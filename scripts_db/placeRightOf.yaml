name: placeRightOf
primitive: true
params:
  - act: agent
  - obj: object
  - dest: object
pre: []
operating: []
post: []
failure: []
