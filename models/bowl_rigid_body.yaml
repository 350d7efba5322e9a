# The bowl with a rigid body instead of a particle: a spinning symmetric top
# whose tip slides without friction on the paper's paraboloid
# z = 0.5 (x^2 + y^2) under gravity. The tip is a body point (the body frame
# origin) on the surface; the top is free to tilt, precess and spin about it.
# Started upright at the paper's initial point, tip velocity (0, 0.2, w0),
# spin 40 rad/s about its axis.
name: bowl_rigid_body
description: >-
  Spinning symmetric top (m = 1 kg, l = 0.1 m) with its tip on the paraboloid
  bowl z = 0.5 (x^2 + y^2), under gravity.

bodies:
  - name: top
    type: rigid_body
    mass: 1.0
    centre_of_mass: [0.0, 0.0, 0.1]                 # m, body frame: l up the axis from the tip
    inertia: {ixx: 0.006, iyy: 0.006, izz: 0.01}   # kg m^2 about the centre of mass
    position: [1.0, 0.0, free]                      # the tip: z0 = 0.5 m from the surface
    orientation: {axis_angle: {axis: [0, 1, 0], angle: 0.2}}   # tilted 0.2 rad
    velocity: [0.0, 0.2, free]                      # of the tip; w0 from the surface
    angular_velocity: [7.946773231802449, 0.0, 39.20266311364966]   # 40 rad/s along the tilted axis

joints:
  - name: bowl
    type: point_on_surface
    body: top
    point: [0.0, 0.0, 0.0]                          # the tip
    surface: {type: paraboloid, a: 0.5, b: 0.5}

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.806555]

simulation:
  dt: 0.001
  duration: 10.0
  energy_scale: 13.0          # J: m g (z0 + l) plus the spin energy C w^2 / 2 = 8
