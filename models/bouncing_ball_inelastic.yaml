# The ball of bouncing_ball.yaml with restitution e = 0.8: each impact keeps
# e^2 = 64% of the kinetic energy (the loss is (1 - e^2)/2 m v^2, reported per
# impact), the bounces shrink geometrically, and once the ball meets the
# ground slower than the rest speed (1e-3 m/s, docs/theory.md) it stays in
# contact with lambda = m g: a finite number of bounces (about 34), at rest
# after t1 (1 + 2 e / (1 - e)) = 1.8174 s, not an endless cascade.
name: bouncing_ball_inelastic
description: >-
  Solid ball (m = 0.5 kg, r = 0.05 m) dropped from 0.2 m onto a frictionless
  plane with restitution e = 0.8.

bodies:
  - name: ball
    type: rigid_body
    mass: 0.5                                  # kg
    inertia: {ixx: 5e-4, iyy: 5e-4, izz: 5e-4} # kg m^2, 2/5 m r^2 (solid sphere)
    position: [0.0, 0.0, 0.25]                 # m: the centre, r + 0.2 m above the ground
    velocity: [0.0, 0.0, 0.0]                  # m/s

joints:
  - name: ground
    type: plane_contact
    body: ball
    radius: 0.05                 # m
    plane_point: [0, 0, 0]       # m: the ground is z = 0
    normal: [0, 0, 1]
    restitution: 0.8             # each bounce keeps e^2 = 64% of the energy

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]   # m/s^2

simulation:
  scheme: endpoint
  dt: 0.001                      # s
  duration: 3.0                  # s: at rest after 1.81 s (see above)
  energy_scale: 0.981            # J, m g h with h = 0.2 m
