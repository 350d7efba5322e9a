# A double pendulum that carries every kind of visual (docs/model-format.md,
# "Geometry"): box, sphere, cylinder, capsule and two mesh files made for it
# (meshes/hex_prism.obj, meshes/pyramid.stl). The geometry is for drawing
# only: the dynamics are those of the two rods' masses and inertias.
name: visual_primitives
description: >-
  Double pendulum of two 1 kg, 1 m rods hinged about -y, released horizontal;
  each link drawn with the visual primitives and meshes.

bodies:
  - name: upper
    type: rigid_body
    mass: 1.0                                       # kg
    centre_of_mass: [0.5, 0, 0]                     # m, body frame: the rod midpoint
    inertia: {ixx: 0.0005, iyy: 0.08333333333333333, izz: 0.08333333333333333}  # kg m^2
    position: [0.0, 0.0, 0.0]                       # m, world: the pivot
    visual:
      - {type: box, size: [1.0, 0.04, 0.04], position: [0.5, 0, 0], colour: [0.85, 0.45, 0.15]}
      - {type: cylinder, radius: 0.05, length: 0.1, axis: [0, 1, 0], colour: [0.3, 0.3, 0.3]}
      - {type: sphere, radius: 0.07, position: [1.0, 0, 0], colour: [0.2, 0.45, 0.8]}
      - {type: mesh, file: meshes/pyramid.stl, position: [0.5, 0, 0.02], colour: [0.9, 0.8, 0.2]}
  - name: lower
    type: rigid_body
    mass: 1.0
    centre_of_mass: [0.5, 0, 0]
    inertia: {ixx: 0.0005, iyy: 0.08333333333333333, izz: 0.08333333333333333}
    position: [1.0, 0.0, 0.0]
    visual:
      - {type: capsule, radius: 0.025, length: 1.0, position: [0.5, 0, 0], axis: [1, 0, 0], colour: [0.3, 0.65, 0.3]}
      - {type: mesh, file: meshes/hex_prism.obj, scale: 1.0, position: [1.0, 0, 0], orientation: {rpy: [1.5707963267948966, 0, 0]}, colour: [0.6, 0.6, 0.65, 0.9]}

joints:
  - name: shoulder
    type: revolute
    bodies: [world, upper]
    frame_A: {position: [0, 0, 0], axis: [0, -1, 0]}
    frame_B: {position: [0, 0, 0], axis: [0, -1, 0]}
  - name: elbow
    type: revolute
    bodies: [upper, lower]
    frame_A: {position: [1.0, 0, 0], axis: [0, -1, 0]}
    frame_B: {position: [0, 0, 0], axis: [0, -1, 0]}

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]                 # m/s^2

simulation:
  dt: 0.001                                         # s
  duration: 3.0                                     # s
  energy_scale: 19.62                               # J, 2 m g L
