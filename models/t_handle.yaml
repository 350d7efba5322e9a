# Free-tumbling T-handle (Dzhanibekov effect), no gravity, no joints.
# A shaft (0.05 kg, 0.08 m along body y from the origin) carries a crossbar
# (0.05 kg, 0.1 m along body x, centred at y = 0.08 m), both cylinders of
# radius 0.005 m. Centre of mass at (0, 0.06, 0); the inertia is given about
# the body ORIGIN (the shaft's foot) and shifted by the loader. About the
# centre of mass the principal moments are 4.26e-5 (y) < 6.76e-5 (x) <
# 1.0896e-4 (z) kg m^2: x, the crossbar, is the intermediate axis.
#
# Spun at 20 rad/s about x with a 0.01 rad/s perturbation about y and z; the
# spin about the intermediate axis is unstable (growth rate ~9.4 1/s) and the
# handle flips over periodically while its angular momentum stays fixed. The
# origin's velocity -w x c keeps the centre of mass at rest.
name: t_handle
description: >-
  Free T-handle spinning at 20 rad/s about its intermediate axis, with a small
  perturbation: it flips periodically (Dzhanibekov effect).

bodies:
  - name: handle
    type: rigid_body
    mass: 0.1                                     # kg
    centre_of_mass: [0.0, 0.06, 0.0]              # m, body frame
    inertia: {ixx: 0.00042760416666666674, iyy: 4.260416666666668e-05, izz: 0.0004689583333333334}
    inertia_about: body_origin                    # parallel-axis shift to the centre of mass
    position: [0.0, 0.0, 0.0]                     # m
    orientation: {rpy: [0, 0, 0]}
    velocity: [0.0006, 0.0, -1.2]                 # m/s of the origin: -w x c
    angular_velocity: [20.0, 0.01, 0.01]          # rad/s, world

simulation:
  scheme: endpoint
  dt: 0.001                                       # s
  duration: 10.0                                  # s
  energy_scale: 0.013520840911458352              # J, E0 (kinetic)
