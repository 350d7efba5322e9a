# Hard case: a three-rod pendulum (L = 0.5 m) whose middle rod is 1e6 times
# lighter than the others (1 kg, 1e-6 kg, 1 kg), released horizontal.
# Conventions as in S2_double_pendulum.yaml.
name: mass_ratio_chain
description: Three-rod chain with masses 1, 1e-6, 1 kg (ratio 1e6), released horizontal.

bodies:
  - name: rod1
    type: rigid_body
    mass: 1.0
    centre_of_mass: [0.25, 0, 0]
    inertia: {ixx: 5.0e-07, iyy: 0.020833333333333332, izz: 0.020833333333333332}
    position: [0.0, 0.0, 0.0]
    orientation: {rpy: [0, 0, 0]}
  - name: rod2
    type: rigid_body
    mass: 1.0e-6
    centre_of_mass: [0.25, 0, 0]
    inertia: {ixx: 5.0e-13, iyy: 2.0833333333333333e-08, izz: 2.0833333333333333e-08}
    position: [0.5, 0.0, 0.0]
    orientation: {rpy: [0, 0, 0]}
  - name: rod3
    type: rigid_body
    mass: 1.0
    centre_of_mass: [0.25, 0, 0]
    inertia: {ixx: 5.0e-07, iyy: 0.020833333333333332, izz: 0.020833333333333332}
    position: [1.0, 0.0, 0.0]
    orientation: {rpy: [0, 0, 0]}

joints:
  - {name: hinge1, type: revolute, bodies: [world, rod1], frame_A: {position: [0, 0, 0], axis: [0, -1, 0]}, frame_B: {position: [0, 0, 0], axis: [0, -1, 0]}}
  - {name: hinge2, type: revolute, bodies: [rod1, rod2], frame_A: {position: [0.5, 0, 0], axis: [0, -1, 0]}, frame_B: {position: [0, 0, 0], axis: [0, -1, 0]}}
  - {name: hinge3, type: revolute, bodies: [rod2, rod3], frame_A: {position: [0.5, 0, 0], axis: [0, -1, 0]}, frame_B: {position: [0, 0, 0], axis: [0, -1, 0]}}

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]

simulation:
  scheme: endpoint
  dt: 0.001
  duration: 2.0
  energy_scale: 9.81                              # J, g sum m_i L_i
