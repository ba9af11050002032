name: locate
primitive: true
params:
  - act: agent
  - other: agent
pre: []
operating: []
post: []
failure: []
