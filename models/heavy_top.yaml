# Heavy symmetric top on a fixed tip: a spherical joint at the world origin,
# gravity -z. Body frame at the tip with z along the symmetry axis; centre of
# mass l = 0.1 m up the axis; m = 1 kg; inertia about the centre of mass
# A_cm = 0.006 (transverse), C = 0.01 kg m^2 (axial), so A = A_cm + m l^2 =
# 0.016 kg m^2 about the tip.
#
# Started tilted by theta = 30 deg (axis in the x-z plane) with spin
# omega_3 = 50 rad/s about the axis, in EXACT steady precession: the slow
# root of A Omega^2 cos(theta) - C omega_3 Omega + m g l = 0,
#   Omega = (C w3 - sqrt(C^2 w3^2 - 4 A cos(theta) m g l)) / (2 A cos(theta))
#         = 2.0821440145798737 rad/s  (the fast-top estimate m g l / (C w3) = 1.962),
# and angular velocity w = Omega e_z + (omega_3 - Omega cos theta) e_3.
# The axis then precesses about +z at Omega with no nutation; the vertical
# angular momentum about the tip is conserved.
name: heavy_top
description: >-
  Heavy symmetric top (m = 1 kg, l = 0.1 m, A_cm = 0.006, C = 0.01 kg m^2) on a
  spherical joint at the origin, tilted 30 deg, spinning at 50 rad/s in steady
  precession (Omega = 2.0821 rad/s).

bodies:
  - name: top
    type: rigid_body
    mass: 1.0                                     # kg
    centre_of_mass: [0.0, 0.0, 0.1]               # m, body frame: l up the axis
    inertia: {ixx: 0.006, iyy: 0.006, izz: 0.01}  # kg m^2 about the centre of mass
    position: [0.0, 0.0, 0.0]                     # m: the tip, on the pivot
    orientation: {axis_angle: {axis: [0, 1, 0], angle: 0.5235987755982988}}   # tilt 30 deg
    velocity: [0.0, 0.0, 0.0]                     # m/s, of the tip
    angular_velocity: [24.09840519451805, 0.0, 43.8218061928669]   # rad/s, world

joints:
  - name: pivot
    type: spherical
    bodies: [world, top]
    anchor: [0.0, 0.0, 0.0]                       # world coordinates at t = 0: the tip

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]               # m/s^2

simulation:
  scheme: endpoint
  dt: 0.001                                       # s
  duration: 10.0                                  # s
  energy_scale: 13.358241568507434                # J, E0 = T0 + m g l cos(theta)
