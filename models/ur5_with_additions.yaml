# The UR5 of models/urdf/ur5_robot.urdf with what URDF cannot say, added in
# YAML (docs/model-format.md, "include"): a start pose and joint rates, a
# surface contact (the wrist slides on a table), a spring pulling the wrist
# towards a point in the world, and the run. The bodies of this file are the
# URDF's links ("wrist_3_link"); links that fixed joints merged into another
# link ("ee_link", "tool0") are not bodies and cannot be named.
name: ur5_with_additions
description: >-
  UR5 from its URDF, its wrist kept on a horizontal plane and pulled by a
  spring, under gravity; the arm starts folded, its base turning.

include:
  urdf: urdf/ur5_robot.urdf             # relative to this file
  gravity: true                         # (0, 0, -9.81) m/s^2 on the robot's links
  merge_fixed_joints: true              # the default: fixed links join their parent
  joint_positions:                      # rad; every other joint starts at 0
    shoulder_lift_joint: -1.2
    elbow_joint: 1.6
    wrist_1_joint: -0.4
    wrist_2_joint: 1.5707963267948966
  joint_velocities:                     # rad/s
    shoulder_pan_joint: 0.3

joints:
  - name: table                         # one row: the wrist's origin stays on z = 0.2379 m
    type: point_on_surface
    body: wrist_3_link
    point: [0, 0, 0]                    # m, link frame
    surface:
      type: plane
      point: [0, 0, 0.23787626676802609]  # the wrist's height in the start pose
      normal: [0, 0, 1]

effects:
  - name: tether
    type: spring
    bodies: [world, wrist_3_link]
    point_A: [0.3, -0.3, 0.23787626676802609]   # m, world
    point_B: [0, 0, 0]                  # m, wrist_3_link frame
    stiffness: 20.0                     # N/m
    rest_length: 0.0                    # m

simulation:
  scheme: endpoint
  dt: 0.001                             # s
  duration: 2.0                         # s
