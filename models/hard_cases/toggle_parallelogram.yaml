# Hard case: a parallelogram four-bar (crank a = rocker c = 0.5 m, coupler
# b = ground d = 1 m, 1 kg/m rods) that swings through its change point:
# at phi = 0 all links are collinear and the loop-closure Jacobian loses
# rank (the linkage can branch into an antiparallelogram there).
# Conventions as in S4_fourbar.yaml: body frames at the proximal ends, x
# along the rod, rpy [0, -phi, 0], hinge axes -y. Started with the crank
# upright (phi = 90 deg) turning towards phi = 0 at 2 rad/s, under gravity.
name: toggle_parallelogram
description: >-
  Parallelogram four-bar released upright at 2 rad/s; it passes its
  collinear (dead-centre) configuration, where the constraint Jacobian is singular.

bodies:
  - name: crank                                   # AB
    type: rigid_body
    mass: 0.5                                     # kg
    centre_of_mass: [0.25, 0, 0]                  # m, body frame
    inertia: {ixx: 2.5e-07, iyy: 0.010416666666666666, izz: 0.010416666666666666}
    position: [0.0, 0.0, 0.0]                     # m: A
    orientation: {rpy: [0, -1.5707963267948966, 0]}   # phi = 90 deg
    angular_velocity: [0.0, 2.0, 0.0]             # rad/s: dphi/dt = -2
  - name: coupler                                 # BC, stays parallel to the ground
    type: rigid_body
    mass: 1.0
    centre_of_mass: [0.5, 0, 0]
    inertia: {ixx: 5.0e-07, iyy: 0.08333333333333333, izz: 0.08333333333333333}
    position: [0.0, 0.0, 0.5]                     # m: B
    orientation: {rpy: [0, 0, 0]}
    velocity: [1.0, 0.0, 0.0]                     # m/s: dB/dt = a w (-sin phi, 0, cos phi)
  - name: rocker                                  # DC, parallel to the crank
    type: rigid_body
    mass: 0.5
    centre_of_mass: [0.25, 0, 0]
    inertia: {ixx: 2.5e-07, iyy: 0.010416666666666666, izz: 0.010416666666666666}
    position: [1.0, 0.0, 0.0]                     # m: D
    orientation: {rpy: [0, -1.5707963267948966, 0]}
    angular_velocity: [0.0, 2.0, 0.0]

joints:
  - name: A
    type: revolute
    bodies: [world, crank]
    frame_A: {position: [0.0, 0.0, 0.0], axis: [0, -1, 0]}
    frame_B: {position: [0.0, 0.0, 0.0], axis: [0, -1, 0]}
  - name: B
    type: revolute
    bodies: [crank, coupler]
    frame_A: {position: [0.5, 0.0, 0.0], axis: [0, -1, 0]}
    frame_B: {position: [0.0, 0.0, 0.0], axis: [0, -1, 0]}
  - name: D
    type: revolute
    bodies: [world, rocker]
    frame_A: {position: [1.0, 0.0, 0.0], axis: [0, -1, 0]}
    frame_B: {position: [0.0, 0.0, 0.0], axis: [0, -1, 0]}
  - name: C
    type: in_plane_revolute                       # loop closure
    bodies: [coupler, rocker]
    frame_A: {position: [1.0, 0.0, 0.0], axis: [0, -1, 0]}
    frame_B: {position: [0.5, 0.0, 0.0], axis: [0, -1, 0]}

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]               # m/s^2

simulation:
  scheme: endpoint
  dt: 0.001                                       # s
  duration: 5.0                                   # s
  energy_scale: 14.715                            # J, g sum m_i L_i = 9.81 (0.25 + 1 + 0.25)
