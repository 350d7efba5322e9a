# The reference case of the paper: a particle sliding without friction inside
# the circular paraboloid bowl z = a (x^2 + y^2) under gravity.
# Sources: docs/paper-reproduction.md (the paper) and scene S5 of docs/theory.md; the format
# is described in docs/model-format.md.
name: bowl
description: >-
  Particle on the paraboloid z = a x^2 + b y^2 with a = b = 0.5 1/m under
  gravity, started at (1, 0, z0) with velocity (0, 0.2, w0); z0 and w0 follow
  from the constraint.

bodies:
  - name: particle
    type: particle
    mass: 1.0                    # m, kg (paper)
    position: [1.0, 0.0, free]   # x0 = 1 m, y0 = 0 m (paper); z0 = a x0^2 = 0.5 m from the constraint
    velocity: [0.0, 0.2, free]   # u0 = 0, v0 = 0.2 m/s (paper); w0 = 2a (x0 u0 + y0 v0) = 0 m/s from the constraint

joints:
  - name: bowl
    type: point_on_surface
    body: particle               # the particle's position is kept on the surface
    surface: {type: paraboloid, a: 0.5, b: 0.5}   # a = b = 0.5 1/m (paper): circular bowl

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.806555]   # g = 9.806555 m/s^2 along -z (paper)

simulation:
  scheme: endpoint               # constraints enforced at the step end (energy-conserving variant)
  dt: 0.001                      # s, step h (paper)
  duration: 5.0                  # s (paper)
  energy_scale: 4.9232775        # J, E0 = m v0^2 / 2 + m g z0 = 0.02 + 4.9032775 (paper's scale for dE)
