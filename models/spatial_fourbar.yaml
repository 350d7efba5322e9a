# A spatial four-bar (RSSR): a crank on a vertical hinge, a rocker on a
# horizontal hinge whose axis is skew to the crank's, and a coupler rod with a
# ball joint at each end, under gravity. A closed loop of spatial joints with
# 2 degrees of freedom (the loop's motion and the coupler's spin about its own
# axis; Grubler: 3 x 6 - 5 - 3 - 3 - 5 = 2) and no redundant rows.
#
# Geometry (m): crank pivot A = (0, 0, 0), axis z, crank tip B = (0.2, 0, 0);
# rocker pivot D = (0.8, 0, 0.3), axis x, rocker tip C = (0.8, 0.5, 0.3);
# coupler B-C, length sqrt(0.7) = 0.83666 m. Rods: radius 0.01 m, inertia
# m L^2/12 across, m r^2/2 along. The coupler's body frame is the world's
# (identity orientation, origin at B), so its inertia has off-diagonal terms:
# J = m L^2/12 (I - u u^T) + m r^2/2 u u^T, u = (C - B)/L.
#
# Initial rates, consistent with the joints: crank 3 rad/s about z
# (v_B = (0, 0.6, 0)), rocker 2 rad/s about x (v_C = (0, 0, 1)), coupler
# w = (B->C) x (v_C - v_B) / |B->C|^2 (no spin).
name: spatial_fourbar
description: >-
  RSSR spatial four-bar under gravity: crank (vertical hinge), coupler (two
  ball joints), rocker (horizontal hinge skew to the crank's).

bodies:
  - name: crank
    type: rigid_body
    mass: 0.3                                       # kg
    centre_of_mass: [0.1, 0.0, 0.0]                 # m, body frame: along x
    inertia: {ixx: 1.5e-05, iyy: 0.001, izz: 0.001} # kg m^2
    position: [0.0, 0.0, 0.0]                       # A
    angular_velocity: [0.0, 0.0, 3.0]               # rad/s
  - name: coupler
    type: rigid_body
    mass: 0.6
    centre_of_mass: [0.3, 0.25, 0.15]               # midpoint of B-C, body frame = world axes
    inertia:
      - [0.01701542857142857, -0.014987142857142855, -0.008992285714285711]
      - [-0.014987142857142855, 0.022510714285714283, -0.007493571428571427]
      - [-0.008992285714285711, -0.007493571428571427, 0.030503857142857138]
    position: [0.2, 0.0, 0.0]                       # B
    velocity: [0.0, 0.6, 0.0]                       # m/s, of B
    angular_velocity: [0.9714285714285714, -0.857142857142857, -0.5142857142857142]
  - name: rocker
    type: rigid_body
    mass: 0.4
    centre_of_mass: [0.0, 0.25, 0.0]                # along y
    inertia: {ixx: 0.008333333333333333, iyy: 2.0e-05, izz: 0.008333333333333333}
    position: [0.8, 0.0, 0.3]                       # D
    angular_velocity: [2.0, 0.0, 0.0]

joints:
  - {name: crank_pivot, type: revolute, bodies: [world, crank], anchor: [0.0, 0.0, 0.0], axis: [0, 0, 1]}
  - {name: ball_B, type: spherical, bodies: [crank, coupler], anchor: [0.2, 0.0, 0.0]}
  - {name: ball_C, type: spherical, bodies: [coupler, rocker], anchor: [0.8, 0.5, 0.3]}
  - {name: rocker_pivot, type: revolute, bodies: [world, rocker], anchor: [0.8, 0.0, 0.3], axis: [1, 0, 0]}

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]

simulation:
  dt: 0.001
  duration: 10.0
  energy_scale: 5.0           # J: m g times the mechanism's height scale, plus its kinetic energy
  initial_conditions: refuse  # the given state is consistent
