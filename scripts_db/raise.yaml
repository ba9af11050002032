name: raise
primitive: true
params:
  - act: agent
  - part: bodypart
pre: []
operating: []
post:
  - raised(?act,?part)
failure: []
