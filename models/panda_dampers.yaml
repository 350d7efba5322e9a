# The Panda of models/urdf/panda.urdf in its "ready" pose, released at rest
# under gravity, with the joint dampers its file gives (<dynamics damping>:
# 0.003 N m s/rad on the arm joints, 0.3 N s/m on the fingers) and its
# joint limits (<limit lower upper>: dead stops, restitution 0, on by
# default). The elbow (panda_joint4) and joints 1, 3, 5 and 7 reach their
# stops and are held there: every joint stays inside its range to round-off
# and no step gains energy (tests/test_contacts.cpp, PandaDampers). One line
# switches each: `joint_damping: false` makes the run conservative,
# `joint_limits: false` lets the arm swing through its stops.
name: panda_dampers
description: Panda from its URDF, falling from its ready pose, joint dampers and joint limits on.

include:
  urdf: urdf/panda.urdf
  joint_damping: true                   # false: the file's damping is ignored
  joint_limits: true                    # false: the file's <limit>s are ignored
  joint_positions:                      # rad: the ready pose (zero violates joint 4's limits)
    panda_joint2: -0.785
    panda_joint4: -2.356
    panda_joint6: 1.571
    panda_joint7: 0.785

simulation:
  scheme: endpoint
  dt: 0.001                             # s
  duration: 3.0                         # s
