# A ball (a point mass) dropped into the paper's bowl, z = (x^2 + y^2) / 2,
# with an elastic contact (surface_contact, e = 1): it falls freely, meets the
# curved wall inside a step (the impact located to round-off), bounces off
# along the mirror image of its velocity about the wall's tangent plane, and
# keeps doing so. Every flight is exact free fall for the endpoint step and
# every bounce keeps the kinetic energy exactly, so the discrete energy stays
# at round-off (docs/theory.md, unilateral constraints).
name: ball_in_bowl
description: >-
  Point mass (m = 1 kg) dropped into the paraboloid bowl z = (x^2 + y^2)/2
  from (0.6, 0, 1) m with 0.3 m/s sideways; elastic bounces on the bowl.

bodies:
  - name: ball
    type: particle
    mass: 1.0                    # kg
    position: [0.6, 0.0, 1.0]    # m: above the wall (z = 0.18 m there)
    velocity: [0.0, 0.3, 0.0]    # m/s

joints:
  - name: bowl
    type: surface_contact
    body: ball
    surface: {type: paraboloid, a: 0.5, b: 0.5}   # z = a x^2 + b y^2, 1/m
    side: 1                      # stays where z >= a x^2 + b y^2: inside the bowl
    restitution: 1.0             # elastic

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]   # m/s^2

simulation:
  scheme: endpoint
  dt: 0.001                      # s
  duration: 5.0                  # s
  energy_scale: 9.81             # J, m g (1 m)
