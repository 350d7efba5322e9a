# Hard case: the S3 chain (10 uniform rods, m = 0.1 kg, L = 0.1 m, hinged
# end to end to the world, released straight and horizontal at rest;
# models/S3_chain_N10.yaml) with dead stops (e = 0) at +-0.5 rad on every
# hinge. The root stops catch the falling chain, the others catch each rod
# on its neighbour while the free end whips: impacts at up to 45 rad/s,
# stops on neighbouring hinges hit within microseconds of each other, held
# rows whose step multipliers alternate in sign (the endpoint step's
# velocity defect), and the free end's swing through a stop it leaves
# again within a sub-step (docs/stability.md, contacts and joint limits).
name: whipping_chain_with_limits
description: S3 chain, N = 10, with dead stops at +-0.5 rad on every hinge, released horizontal

bodies:
  - name: rod1
    type: rigid_body
    mass: 0.1                                       # kg
    centre_of_mass: [0.05, 0, 0]                    # m, body frame: the rod midpoint
    inertia: {ixx: 5.0000000000000004e-08, iyy: 8.333333333333336e-05, izz: 8.333333333333336e-05} # kg m^2, about the centre of mass
    position: [0.0, 0.0, 0.0]                       # m, world: the proximal end
    orientation: {rpy: [0, 0, 0]}                   # phi = 0: along +x
  - name: rod2
    type: rigid_body
    mass: 0.1
    centre_of_mass: [0.05, 0, 0]
    inertia: {ixx: 5.0000000000000004e-08, iyy: 8.333333333333336e-05, izz: 8.333333333333336e-05}
    position: [0.1, 0.0, 0.0]
    orientation: {rpy: [0, 0, 0]}
  - name: rod3
    type: rigid_body
    mass: 0.1
    centre_of_mass: [0.05, 0, 0]
    inertia: {ixx: 5.0000000000000004e-08, iyy: 8.333333333333336e-05, izz: 8.333333333333336e-05}
    position: [0.2, 0.0, 0.0]
    orientation: {rpy: [0, 0, 0]}
  - name: rod4
    type: rigid_body
    mass: 0.1
    centre_of_mass: [0.05, 0, 0]
    inertia: {ixx: 5.0000000000000004e-08, iyy: 8.333333333333336e-05, izz: 8.333333333333336e-05}
    position: [0.30000000000000004, 0.0, 0.0]
    orientation: {rpy: [0, 0, 0]}
  - name: rod5
    type: rigid_body
    mass: 0.1
    centre_of_mass: [0.05, 0, 0]
    inertia: {ixx: 5.0000000000000004e-08, iyy: 8.333333333333336e-05, izz: 8.333333333333336e-05}
    position: [0.4, 0.0, 0.0]
    orientation: {rpy: [0, 0, 0]}
  - name: rod6
    type: rigid_body
    mass: 0.1
    centre_of_mass: [0.05, 0, 0]
    inertia: {ixx: 5.0000000000000004e-08, iyy: 8.333333333333336e-05, izz: 8.333333333333336e-05}
    position: [0.5, 0.0, 0.0]
    orientation: {rpy: [0, 0, 0]}
  - name: rod7
    type: rigid_body
    mass: 0.1
    centre_of_mass: [0.05, 0, 0]
    inertia: {ixx: 5.0000000000000004e-08, iyy: 8.333333333333336e-05, izz: 8.333333333333336e-05}
    position: [0.6000000000000001, 0.0, 0.0]
    orientation: {rpy: [0, 0, 0]}
  - name: rod8
    type: rigid_body
    mass: 0.1
    centre_of_mass: [0.05, 0, 0]
    inertia: {ixx: 5.0000000000000004e-08, iyy: 8.333333333333336e-05, izz: 8.333333333333336e-05}
    position: [0.7000000000000001, 0.0, 0.0]
    orientation: {rpy: [0, 0, 0]}
  - name: rod9
    type: rigid_body
    mass: 0.1
    centre_of_mass: [0.05, 0, 0]
    inertia: {ixx: 5.0000000000000004e-08, iyy: 8.333333333333336e-05, izz: 8.333333333333336e-05}
    position: [0.8, 0.0, 0.0]
    orientation: {rpy: [0, 0, 0]}
  - name: rod10
    type: rigid_body
    mass: 0.1
    centre_of_mass: [0.05, 0, 0]
    inertia: {ixx: 5.0000000000000004e-08, iyy: 8.333333333333336e-05, izz: 8.333333333333336e-05}
    position: [0.9, 0.0, 0.0]
    orientation: {rpy: [0, 0, 0]}

joints:
  - name: hinge1
    type: revolute
    bodies: [world, rod1]
    frame_A: {position: [0.0, 0, 0], axis: [0, -1, 0]} # the pivot, world frame
    frame_B: {position: [0, 0, 0], axis: [0, -1, 0]} # proximal end of rod1
    limits: [-0.5, 0.5]
  - name: hinge2
    type: revolute
    bodies: [rod1, rod2]
    frame_A: {position: [0.1, 0, 0], axis: [0, -1, 0]} # distal end of rod1
    frame_B: {position: [0, 0, 0], axis: [0, -1, 0]} # proximal end of rod2
    limits: [-0.5, 0.5]
  - name: hinge3
    type: revolute
    bodies: [rod2, rod3]
    frame_A: {position: [0.1, 0, 0], axis: [0, -1, 0]}
    frame_B: {position: [0, 0, 0], axis: [0, -1, 0]}
    limits: [-0.5, 0.5]
  - name: hinge4
    type: revolute
    bodies: [rod3, rod4]
    frame_A: {position: [0.1, 0, 0], axis: [0, -1, 0]}
    frame_B: {position: [0, 0, 0], axis: [0, -1, 0]}
    limits: [-0.5, 0.5]
  - name: hinge5
    type: revolute
    bodies: [rod4, rod5]
    frame_A: {position: [0.1, 0, 0], axis: [0, -1, 0]}
    frame_B: {position: [0, 0, 0], axis: [0, -1, 0]}
    limits: [-0.5, 0.5]
  - name: hinge6
    type: revolute
    bodies: [rod5, rod6]
    frame_A: {position: [0.1, 0, 0], axis: [0, -1, 0]}
    frame_B: {position: [0, 0, 0], axis: [0, -1, 0]}
    limits: [-0.5, 0.5]
  - name: hinge7
    type: revolute
    bodies: [rod6, rod7]
    frame_A: {position: [0.1, 0, 0], axis: [0, -1, 0]}
    frame_B: {position: [0, 0, 0], axis: [0, -1, 0]}
    limits: [-0.5, 0.5]
  - name: hinge8
    type: revolute
    bodies: [rod7, rod8]
    frame_A: {position: [0.1, 0, 0], axis: [0, -1, 0]}
    frame_B: {position: [0, 0, 0], axis: [0, -1, 0]}
    limits: [-0.5, 0.5]
  - name: hinge9
    type: revolute
    bodies: [rod8, rod9]
    frame_A: {position: [0.1, 0, 0], axis: [0, -1, 0]}
    frame_B: {position: [0, 0, 0], axis: [0, -1, 0]}
    limits: [-0.5, 0.5]
  - name: hinge10
    type: revolute
    bodies: [rod9, rod10]
    frame_A: {position: [0.1, 0, 0], axis: [0, -1, 0]}
    frame_B: {position: [0, 0, 0], axis: [0, -1, 0]}
    limits: [-0.5, 0.5]

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]                 # m/s^2

simulation:
  scheme: endpoint
  dt: 0.001                                         # s
  duration: 2.0                                     # s
  energy_scale: 0.981                               # J, E_s = N m g L (docs/theory.md, scenes)
