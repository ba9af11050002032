name: kinova
description: >-
  A table-setting arm (a Franka Panda stands in for the Kinova Gen 3 of the paper's user study): it finds,
  grasps, moves and releases objects, puts them on, left of or right of others, takes things off a plate
  and tips a plate out into the trash bin.
body: kinova_arm
base: [-0.65, 0.0, 0.0]          # x, y, yaw: at the near edge of the table, facing along +x
camera: table                    # pictures show the table top close up
scene:
  # setting the table: the plate in front, the cutlery lying to the right, the trash bin on the left
  objects:
    plate: [-0.15, 0.0]
    knife: [-0.28, -0.24]
    fork: [-0.28, -0.32]
    fork2: [-0.28, -0.40]
    trash_bin: [-0.30, 0.36]
  people: {brad: [-0.4, -0.8]}
  undetectable: []
scenes:                          # named layouts over the scene above (the REPL's /reset NAME, repl --scene NAME)
  set-the-table: {}              # the study's first task: the scene above
  clear-the-plate:               # its second: the fork, the knife and the leftovers on the plate
    objects:
      plate: [-0.15, 0.0]
      fork: [-0.15, 0.06]
      knife: [-0.15, -0.06]
      bread: [-0.09, 0.0]
      cheese: [-0.06, 0.032]
      carrot: [-0.065, -0.03]
      trash_bin: [-0.30, 0.36]
primitives: [findObj, graspObj, moveObj, releaseObj, placeOn, locate, placeLeftOf, placeRightOf, takeOff, tipInto]
roles: {brad: supervisor}        # who may change skills (modify, teach, undo); a transcript may override
default_role: user               # anyone else may ask and command, not change
