# A ball bouncing on the ground, elastic: every impact is located inside its
# step and reverses the normal velocity exactly (docs/theory.md, unilateral
# constraints), so the discrete energy stays at round-off over every bounce.
# Dropped from rest with its lowest point 0.2 m above the ground: it meets the
# ground at t1 = sqrt(2 * 0.2 / 9.81) = 0.20193 s with 1.98091 m/s and is back
# at the top every 2 t1 = 0.40387 s; 41 s are 101 bounces.
name: bouncing_ball
description: >-
  Solid ball (m = 0.5 kg, r = 0.05 m) dropped from 0.2 m onto a frictionless
  plane with restitution e = 1.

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
    restitution: 1.0             # elastic

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]   # m/s^2

simulation:
  scheme: endpoint
  dt: 0.001                      # s
  duration: 41.0                 # s: 101 bounces
  energy_scale: 0.981            # J, m g h with h = 0.2 m
