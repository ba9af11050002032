name: tipInto
primitive: true
params:
  - act: agent
  - obj: object
  - dest: object
pre: []
operating: []
post: []
failure: []
