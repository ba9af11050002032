name: nao
description: >-
  A small humanoid standing on the floor by the table: it raises and lowers its arms and its head
  (looks up and down), crouches and stands up; it cannot grasp or carry objects.
body: humanoid
base: [-1.0, 0.1, 0.0]           # x, y, yaw: on the floor off the near end of the table
scene:
  objects: [knife, mug, ball, cup, plate, fork, fork2, spoon, trash_bin]
  people: {brad: [-0.4, -0.8]}
  undetectable: []
primitives: [raise, lower, crouch, standUp]
roles: {brad: supervisor}        # who may change skills (modify, teach, undo); a transcript may override
default_role: user               # anyone else may ask and command, not change
planner: {engine: pyperplan, timeout: 2.0}   # plans state goals (any engine unified-planning has installed)
