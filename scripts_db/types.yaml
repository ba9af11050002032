# The shipped type hierarchy, constants and predicate signatures (docs/scripts.md "The types file").
types:
  thing: null
  agent: thing
  object: thing
  direction: null
  bodypart: null
constants:
  self: agent
  brad: agent
  andy: agent
  tyler: agent
  dempster: agent
  shafer: agent
  laura: agent
  knife: object
  mug: object
  ball: object
  cup: object
  plate: object
  fork: object
  fork2: object
  spoon: object
  trash_bin: object
  bread: object
  cheese: object
  carrot: object
  cutlery: object          # a group: the fork, the second fork, the knife and the spoon that are there
  table: object
  up: direction
  down: direction
  left: direction
  right: direction
  forward: direction
  arms: bodypart
  left_arm: bodypart
  right_arm: bodypart
  legs: bodypart
  head: bodypart
functions:
  toward: {args: [agent], type: direction}
predicates:
  holding: [agent, object]
  on: [object, object]
  left_of: [object, object]
  right_of: [object, object]
  in: [object, object]
  touching: [thing, thing]
  see: [agent, object]
  within_reach: [object, agent]
  raised: [agent, bodypart]
  crouching: [agent]
  standing: [agent]
  capable: [agent, thing]
