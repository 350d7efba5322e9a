# The S2 double pendulum (docs/theory.md, scenes) started from joint coordinates instead
# of body poses: hinge1 at -60 deg below the horizontal, hinge2 bent by
# +45 deg, turning at 1 and -2 rad/s. The bodies' poses below are the
# straight S2 pose, only the starting guess: the loader moves them onto the
# joint coordinates of `initial` (docs/model-format.md, "Initial conditions").
# Rod k is at phi_k = sum of the hinge angles up to k (hinge axes -y).
name: double_pendulum_by_joint_angles
description: S2's double pendulum (2 rods, m = 1 kg, L = 1 m) released from hinge angles -60 and +45 deg, turning at 1 and -2 rad/s

bodies:
  - name: rod1
    type: rigid_body
    mass: 1.0                                       # kg
    centre_of_mass: [0.5, 0, 0]                     # m, body frame: the rod midpoint
    inertia: {ixx: 5e-07, iyy: 0.08333333333333333, izz: 0.08333333333333333} # kg m^2, about the centre of mass
    position: [0.0, 0.0, 0.0]                       # m, world: the proximal end
    orientation: {rpy: [0, 0, 0]}                   # phi = 0: along +x
  - name: rod2
    type: rigid_body
    mass: 1.0
    centre_of_mass: [0.5, 0, 0]
    inertia: {ixx: 5e-07, iyy: 0.08333333333333333, izz: 0.08333333333333333}
    position: [1.0, 0.0, 0.0]
    orientation: {rpy: [0, 0, 0]}

joints:
  - name: hinge1
    type: revolute
    bodies: [world, rod1]
    frame_A: {position: [0.0, 0, 0], axis: [0, -1, 0]} # the pivot, world frame
    frame_B: {position: [0, 0, 0], axis: [0, -1, 0]} # proximal end of rod1
  - name: hinge2
    type: revolute
    bodies: [rod1, rod2]
    frame_A: {position: [1.0, 0, 0], axis: [0, -1, 0]} # distal end of rod1
    frame_B: {position: [0, 0, 0], axis: [0, -1, 0]} # proximal end of rod2

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]                 # m/s^2

initial:
  joint_positions: {hinge1: -1.0471975511965976, hinge2: 0.7853981633974483}   # rad
  joint_velocities: {hinge1: 1.0, hinge2: -2.0}                                # rad/s

simulation:
  scheme: endpoint
  dt: 0.001                                         # s
  duration: 5.0                                     # s
  energy_scale: 19.62                               # J, E_s = N m g L (docs/theory.md, scenes)
