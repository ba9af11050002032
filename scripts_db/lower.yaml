name: lower
primitive: true
params:
  - act: agent
  - part: bodypart
pre: []
operating: []
post:
  - not(raised(?act,?part))
failure: []
