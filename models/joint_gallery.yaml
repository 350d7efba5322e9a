# One of every joint type of the library, each on its own small mechanism
# hung from the world under gravity (docs/rigid-bodies-and-joints.md, "Every
# joint type in YAML"). Started at rest except where a velocity is written,
# with consistent rates: the file loads under `initial_conditions: refuse`.
# All effects are conservative, so the endpoint scheme keeps the energy to
# round-off (tests/test_model_files.cpp, JointGalleryModel).
#
# in_plane_revolute, the one type not here, closes the planar loops of
# S4_fourbar.yaml and slider_crank.yaml; prescribed_motion (a driving
# constraint) is in docs/effects.md.
name: joint_gallery
description: >-
  A spherical, universal, revolute, fixed, distance, prismatic, cylindrical,
  planar, point-on-surface joint and a coupler, each on its own mechanism.

bodies:
  # Every rigid body: 1 kg, a small box-like inertia about its origin (the
  # centre of mass), world-aligned at t = 0.
  - {name: ball_bob, type: rigid_body, mass: 1.0, inertia: {ixx: 0.02, iyy: 0.03, izz: 0.04}, position: [0.3, 0.0, -0.4]}
  - {name: cross_bob, type: rigid_body, mass: 1.0, inertia: {ixx: 0.02, iyy: 0.03, izz: 0.04}, position: [2.3, 0.2, -0.4]}
  - {name: arm, type: rigid_body, mass: 1.0, inertia: {ixx: 0.02, iyy: 0.03, izz: 0.04}, position: [4.3, 0.0, 0.0]}
  - {name: arm_tip, type: rigid_body, mass: 0.5, inertia: {ixx: 0.01, iyy: 0.015, izz: 0.02}, position: [4.6, 0.0, 0.0]}
  - {name: bob, type: particle, mass: 0.3, position: [4.6, 0.0, -0.5]}
  - {name: slider, type: rigid_body, mass: 1.0, inertia: {ixx: 0.02, iyy: 0.03, izz: 0.04}, position: [6.0, 0.0, 0.0]}
  - {name: sleeve, type: rigid_body, mass: 1.0, inertia: {ixx: 0.02, iyy: 0.03, izz: 0.04}, position: [8.0, 0.2, -0.25], velocity: [0.5, 0.0, 0.0]}
  - {name: puck, type: rigid_body, mass: 1.0, inertia: {ixx: 0.02, iyy: 0.03, izz: 0.04}, position: [10.3, 0.0, 0.0], velocity: [0.0, 0.4, 0.0]}
  - {name: bead, type: particle, mass: 0.2, position: [12.3, 0.0, 0.4]}
  - {name: gear_a, type: rigid_body, mass: 1.0, inertia: {ixx: 0.02, iyy: 0.03, izz: 0.04}, position: [14.0, 0.0, 0.0], angular_velocity: [0.0, 0.0, 2.0]}
  - {name: gear_b, type: rigid_body, mass: 1.0, inertia: {ixx: 0.02, iyy: 0.03, izz: 0.04}, position: [14.5, 0.0, 0.0], angular_velocity: [0.0, 0.0, -1.0]}

joints:
  # Frames by world anchor and axis at t = 0 (or frame_A/frame_B in the bodies' frames).
  - {name: ball_joint, type: spherical, bodies: [world, ball_bob], anchor: [0.0, 0.0, 0.0]}
  - {name: hooke, type: universal, bodies: [world, cross_bob], anchor: [2.0, 0.0, 0.0], axis: [0, 0, 1]}  # turns about world x and the bob's y
  - {name: hinge, type: revolute, bodies: [world, arm], anchor: [4.0, 0.0, 0.0], axis: [0, -1, 0]}
  - {name: weld, type: fixed, bodies: [arm, arm_tip], anchor: [4.6, 0.0, 0.0]}
  - {name: string, type: distance, bodies: [arm_tip, bob], point_A: [0.0, 0.0, 0.0], length: 0.5}
  - {name: rail, type: prismatic, bodies: [world, slider], anchor: [6.0, 0.0, 0.0], axis: [0, 0, 1]}  # slides along world z
  - {name: shaft, type: cylindrical, bodies: [world, sleeve], anchor: [8.0, 0.0, 0.0], axis: [1, 0, 0]}
  - {name: table, type: planar, bodies: [world, puck], anchor: [10.0, 0.0, 0.0], axis: [0, 0, 1]}  # axis: the plane's normal
  - name: on_ball
    type: point_on_surface
    body: bead
    surface: {type: sphere, centre: [12.0, 0.0, 0.0], radius: 0.5}
  - {name: axle_a, type: revolute, bodies: [world, gear_a], anchor: [14.0, 0.0, 0.0], axis: [0, 0, 1]}
  - {name: axle_b, type: revolute, bodies: [world, gear_b], anchor: [14.5, 0.0, 0.0], axis: [0, 0, 1]}
  - {name: gears, type: coupler, follower: axle_b, leader: axle_a, ratio: -0.5}

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]
  - {name: rail_spring, type: joint_spring, joint: rail, stiffness: 200.0, rest_position: 0.0}
  - {name: tether, type: spring, bodies: [world, puck], point_A: [10.0, 0.0, 0.0], stiffness: 5.0, rest_length: 0.1}

simulation:
  scheme: endpoint
  dt: 0.001
  duration: 5.0
  energy_scale: 10.0      # J: m g times the mechanisms' height scale (~ 0.5 m, 2 kg)
  initial_conditions: refuse
