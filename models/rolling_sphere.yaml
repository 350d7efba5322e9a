# A solid sphere rolling down an incline (docs/theory.md, rolling). The
# slope rises at a = 30 degrees along +x; with mu = 0.4 >= 2/7 tan a = 0.165
# the contact sticks and the sphere rolls without slipping, v = omega r,
# accelerating at 5/7 g sin a = 3.5036 m/s^2 (a sliding block: g sin a). Its
# contact point moves over the sphere as it turns: the no-slip condition is
# non-holonomic, a slip map per step, and rolling does no work, so the
# energy (kinetic, translational and rotational, plus potential) stays
# exact while the sphere rolls 1.75 m in 1 s.
name: rolling_sphere
description: >-
  Solid sphere (m = 1.5 kg, r = 0.1 m) released on a 30-degree incline with
  mu = 0.4: rolls without slipping at 5/7 g sin a.

bodies:
  - name: ball
    type: rigid_body
    mass: 1.5                                        # kg
    inertia: {ixx: 0.006, iyy: 0.006, izz: 0.006}    # kg m^2: 2/5 m r^2
    position: [-0.049999999999999994, 0.0, 0.08660254037844387]  # m: touching the slope

joints:
  - name: slope
    type: plane_contact
    body: ball
    radius: 0.1                                      # m
    normal: [-0.49999999999999994, 0.0, 0.8660254037844387]  # (-sin a, 0, cos a)
    friction: 0.4                                    # Coulomb's mu

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]                  # m/s^2

simulation:
  scheme: endpoint
  dt: 0.001                                          # s
  duration: 1.0                                      # s
  energy_scale: 1.0                                  # J
