# Hard case: the heavy top of heavy_top.yaml (m = 1 kg, l = 0.1 m,
# A_cm = 0.006, C = 0.01 kg m^2) nearly upright (tilt 1e-4 rad about y)
# spinning at 50 rad/s about its axis: above the sleeping threshold
# C^2 w^2 > 4 A m g l (w > 25 rad/s), so it stays up. Sensitive: the
# tilt is 1e-4 and every invariant (energy, the vertical angular momentum)
# must hold to round-off.
name: sleeping_top
description: Heavy top tilted 1e-4 rad from the vertical, spinning at 50 rad/s (sleeping).

bodies:
  - name: top
    type: rigid_body
    mass: 1.0
    centre_of_mass: [0.0, 0.0, 0.1]
    inertia: {ixx: 0.006, iyy: 0.006, izz: 0.01}
    position: [0.0, 0.0, 0.0]
    orientation: {axis_angle: {axis: [0, 1, 0], angle: 1.0e-4}}
    angular_velocity: [0.004999999916666667, 0.0, 49.99999975]   # rad/s, world: 50 e_3

joints:
  - {name: pivot, type: spherical, bodies: [world, top], anchor: [0.0, 0.0, 0.0]}

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]

simulation:
  scheme: endpoint
  dt: 0.001
  duration: 10.0
  energy_scale: 13.481                            # J, E0 = C w^2 / 2 + m g l
