# Scene S4 (docs/theory.md): four-bar linkage (closed loop), crank-rocker (Grashof).
# Ground pivots A = (0, 0, 0) (crank) and D = (1, 0, 0) (rocker); moving links
# are uniform rods of 1 kg/m: crank AB a = 0.3 m, coupler BC b = 1.0 m,
# rocker DC c = 0.8 m. Inertia: m L^2/12 transverse, m r^2/2 axial (r = 0.001 m).
# Every rod's body frame is at its proximal end with x along the rod, so a rod
# at absolute angle phi has orientation rpy [0, -phi, 0] and angular velocity
# (0, -dphi/dt, 0). Hinge axes are -y: each joint angle is the relative angle
# of the scenes (docs/theory.md).
#
# The loop-closing joint C is an in_plane_revolute (2 rows): the other three
# revolutes already keep all links in the x-z plane with their axes along y,
# so a spatial revolute at C would add 3 dependent rows (rank 35 of 38,
# docs/theory.md, closed loops). With it the 35 rows are independent (1 degree of freedom).
#
# Initial state: the scene's definition (docs/theory.md, scenes) (crank phi_2 = 60 deg, dphi_2/dt = 2 rad/s,
# the rest solved on the open branch).
name: S4_fourbar
description: >-
  Planar crank-rocker four-bar (d = 1, a = 0.3, b = 1.0, c = 0.8 m, 1 kg/m rods)
  under gravity, crank at 60 deg turning at 2 rad/s; state check at t = 2 s.

bodies:
  - name: crank                                   # AB
    type: rigid_body
    mass: 0.3                                     # kg
    centre_of_mass: [0.15, 0, 0]                  # m, body frame: midpoint
    inertia: {ixx: 1.5e-07, iyy: 0.00225, izz: 0.00225}   # kg m^2: m r^2/2, m a^2/12
    position: [0.0, 0.0, 0.0]                     # m: A
    orientation: {rpy: [0, -1.0471975511965976, 0]}       # phi_2 = 60 deg
    velocity: [0.0, 0.0, 0.0]                     # m/s, of A
    angular_velocity: [0.0, -2.0, 0.0]            # rad/s: dphi_2/dt = 2
  - name: coupler                                 # BC
    type: rigid_body
    mass: 1.0
    centre_of_mass: [0.5, 0, 0]
    inertia: {ixx: 5.0e-07, iyy: 0.08333333333333333, izz: 0.08333333333333333}
    position: [0.15, 0.0, 0.25980762113533157]    # m: B = a (cos phi_2, 0, sin phi_2)
    orientation: {rpy: [0, -0.5706129170220393, 0]}       # phi_3
    velocity: [-0.5196152422706632, 0.0, 0.3]     # m/s: dB/dt = a w2 (-sin phi_2, 0, cos phi_2)
    angular_velocity: [0.0, 0.36054449844301845, 0.0]     # rad/s: w3 = -0.36054449844301845
  - name: rocker                                  # DC
    type: rigid_body
    mass: 0.8
    centre_of_mass: [0.4, 0, 0]
    inertia: {ixx: 4.0e-07, iyy: 0.042666666666666665, izz: 0.042666666666666665}
    position: [1.0, 0.0, 0.0]                     # m: D
    orientation: {rpy: [0, -1.581333937590354, 0]}        # phi_4
    velocity: [0.0, 0.0, 0.0]
    angular_velocity: [0.0, -0.4061073795569093, 0.0]     # rad/s: w4

joints:
  - name: A
    type: revolute
    bodies: [world, crank]
    frame_A: {position: [0.0, 0.0, 0.0], axis: [0, -1, 0]}   # ground pivot A
    frame_B: {position: [0.0, 0.0, 0.0], axis: [0, -1, 0]}   # crank's proximal end
  - name: B
    type: revolute
    bodies: [crank, coupler]
    frame_A: {position: [0.3, 0.0, 0.0], axis: [0, -1, 0]}   # crank tip
    frame_B: {position: [0.0, 0.0, 0.0], axis: [0, -1, 0]}
  - name: D
    type: revolute
    bodies: [world, rocker]
    frame_A: {position: [1.0, 0.0, 0.0], axis: [0, -1, 0]}   # ground pivot D
    frame_B: {position: [0.0, 0.0, 0.0], axis: [0, -1, 0]}
  - name: C
    type: in_plane_revolute                       # loop closure: in-plane rows only
    bodies: [coupler, rocker]
    frame_A: {position: [1.0, 0.0, 0.0], axis: [0, -1, 0]}   # coupler's distal end
    frame_B: {position: [0.8, 0.0, 0.0], axis: [0, -1, 0]}   # rocker's distal end

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]               # m/s^2

simulation:
  scheme: endpoint
  dt: 0.001                                       # s
  duration: 20.0                                  # s, the scene's T
  energy_scale: 16.9713                           # J, g sum m_i L_i = 9.81 (0.09 + 1.0 + 0.64)
