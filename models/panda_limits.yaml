# The Panda of panda_dampers.yaml with its URDF joint limits enforced: dead
# stops (restitution 0) at each joint's <limit lower upper>. Released under
# gravity from its ready pose, the elbow (panda_joint4) and joints 1, 3, 5
# and 7 reach their stops and are held there; every joint stays inside its
# range to round-off and no step gains energy (docs/theory.md, the impact
# law; tests/test_contacts.cpp, PandaLimits).
name: panda_limits
description: Panda from its URDF, falling from its ready pose, joint dampers and joint limits on.

include:
  urdf: urdf/panda.urdf
  joint_damping: true                   # false: the file's damping is ignored
  joint_limits: true                    # the URDF's <limit>: stops at every joint
  joint_positions:                      # rad: the ready pose (zero violates joint 4's limits)
    panda_joint2: -0.785
    panda_joint4: -2.356
    panda_joint6: 1.571
    panda_joint7: 0.785

simulation:
  scheme: endpoint
  dt: 0.001                             # s
  duration: 3.0                         # s
