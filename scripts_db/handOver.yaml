name: handOver
params:
  - a1: agent
  - a2: agent
  - o1: object
pre:
  - holding(?a1,?o1)
operating:
  - holding(?a1,?o1)
post:
  - not(holding(?a1,?o1))
  - holding(?a2,?o1)
failure: []
steps:
  - locate(?a1,?a2)
  - moveObj(?a1,?o1,toward(?a2))
  - graspObj(?a2,?o1)
  - releaseObj(?a1,?o1)
