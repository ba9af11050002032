name: pr2
description: >-
  An arm robot at the kitchen table (a Franka Panda stands in for the PR2's arm): it finds, grasps,
  moves, releases and places objects, and locates people.
body: panda_arm
base: [-0.65, 0.0, 0.0]          # x, y, yaw: at the near edge of the table, facing along +x
scene:
  objects: [knife, mug, ball, cup, plate, fork, fork2, spoon, trash_bin]
  people: {brad: [-0.4, -0.8]}   # beside the robot, on its right, not in front of it
  undetectable: []
primitives: [findObj, graspObj, moveObj, releaseObj, placeOn, locate]
roles: {brad: supervisor}        # who may change skills (modify, teach, undo); a transcript may override
default_role: user               # anyone else may ask and command, not change
planner: {engine: pyperplan, timeout: 2.0}   # plans state goals (any engine unified-planning has installed)
