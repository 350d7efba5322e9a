# The bowl with an elliptic cross-section: z = a x^2 + b y^2 with a != b, so
# the motion is no longer a steady precession. Otherwise the paper's case
# (models/bowl.yaml); docs/model-format.md describes the format.
name: bowl_elliptic
description: >-
  Particle on the elliptic paraboloid z = a x^2 + b y^2 with a = 0.5 1/m and
  b = 0.3 1/m under gravity, started at (1, 0, z0) with velocity (0, 0.2, w0).

bodies:
  - name: particle
    type: particle
    mass: 1.0                    # m, kg (as the paper's bowl)
    position: [1.0, 0.0, free]   # x0 = 1 m, y0 = 0 m; z0 = a x0^2 + b y0^2 = 0.5 m from the constraint
    velocity: [0.0, 0.2, free]   # u0 = 0, v0 = 0.2 m/s; w0 = 2 (a x0 u0 + b y0 v0) = 0 m/s from the constraint

joints:
  - name: bowl
    type: point_on_surface
    body: particle               # the particle's position is kept on the surface
    surface: {type: paraboloid, a: 0.5, b: 0.3}   # a = 0.5 1/m along x, b = 0.3 1/m along y

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.806555]   # g = 9.806555 m/s^2 along -z (as the paper)

simulation:
  scheme: endpoint               # constraints enforced at the step end (energy-conserving variant)
  dt: 0.001                      # s, step h (as the paper)
  duration: 5.0                  # s (as the paper)
  # energy_scale omitted: dE is relative to |E0|
