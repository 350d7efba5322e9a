# The Panda of models/urdf/panda.urdf in its "ready" pose, released at rest
# under gravity, with the joint dampers its file gives (<dynamics damping>:
# 0.003 N m s/rad on the arm joints, 0.3 N s/m on the fingers). One line
# switches them: `joint_damping: false` makes the run conservative.
name: panda_dampers
description: Panda from its URDF, falling from its ready pose, joint dampers on.

include:
  urdf: urdf/panda.urdf
  joint_damping: true                   # false: the file's damping is ignored
  joint_positions:                      # rad: the ready pose (zero violates joint 4's limits)
    panda_joint2: -0.785
    panda_joint4: -2.356
    panda_joint6: 1.571
    panda_joint7: 0.785

simulation:
  scheme: endpoint
  dt: 0.001                             # s
  duration: 2.0                         # s
