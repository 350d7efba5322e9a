# Slider-crank under gravity, in the x-z plane (hinge axes along y, as in the
# planar scenes of docs/theory.md). Crank r = 0.2 m and connecting rod l = 0.6 m are
# uniform rods of 1 kg/m (m L^2/12 transverse, m r^2/2 axial with r = 0.001 m);
# the slider is a 0.1 x 0.05 x 0.05 m block of 0.5 kg sliding along the world
# x axis (prismatic joint), pinned to the rod's far end.
#
# The pin between rod and slider closes the loop, so it is an
# in_plane_revolute (2 rows): the crank hinge, the rod hinge and the
# prismatic joint already keep everything in the plane, and a spatial
# revolute there would add 3 dependent rows. 3 bodies: 36 coordinates,
# 18 director rows + 5 + 5 + 5 + 2 joint rows = 35 independent rows, 1 DOF.
#
# Initial state: crank at theta = 60 deg turning at 5 rad/s; the rod angle
# phi = atan2(-r sin theta, x_P - r cos theta) and the slider position
# x_P = r cos theta + sqrt(l^2 - r^2 sin^2 theta) are solved, and their rates
# follow from the time derivative of the loop (z: r cos(theta) dtheta +
# l cos(phi) dphi = 0).
name: slider_crank
description: >-
  Slider-crank (r = 0.2 m, l = 0.6 m, slider 0.5 kg on the x axis) under
  gravity, crank at 60 deg turning at 5 rad/s.

bodies:
  - name: crank
    type: rigid_body
    mass: 0.2                                     # kg
    centre_of_mass: [0.1, 0, 0]                   # m, body frame: midpoint
    inertia: {ixx: 1.0e-07, iyy: 0.0006666666666666669, izz: 0.0006666666666666669}
    position: [0.0, 0.0, 0.0]                     # m: the crank pivot
    orientation: {rpy: [0, -1.0471975511965976, 0]}       # theta = 60 deg
    angular_velocity: [0.0, -5.0, 0.0]            # rad/s: dtheta/dt = 5
  - name: rod
    type: rigid_body
    mass: 0.6
    centre_of_mass: [0.3, 0, 0]
    inertia: {ixx: 3.0e-07, iyy: 0.018, izz: 0.018}
    position: [0.10000000000000003, 0.0, 0.17320508075688773]   # m: crank tip r (cos, 0, sin)
    orientation: {rpy: [0, 0.29284277172857553, 0]}       # phi = -0.29284277172857553
    velocity: [-0.8660254037844386, 0.0, 0.5000000000000001]    # m/s: crank tip
    angular_velocity: [0.0, 0.8703882797784896, 0.0]      # rad/s: dphi/dt = -0.8703882797784896
  - name: slider
    type: rigid_body
    mass: 0.5
    inertia: {ixx: 0.00020833333333333337, iyy: 0.0005208333333333334, izz: 0.0005208333333333334}
    position: [0.6744562646538028, 0.0, 0.0]      # m: x_P, the pin at the slider's centre
    velocity: [-1.0167810760733205, 0.0, 0.0]     # m/s: dx_P/dt

joints:
  - name: crank_pivot
    type: revolute
    bodies: [world, crank]
    anchor: [0.0, 0.0, 0.0]                       # world coordinates at t = 0
    axis: [0, -1, 0]
  - name: crank_pin
    type: revolute
    bodies: [crank, rod]
    frame_A: {position: [0.2, 0, 0], axis: [0, -1, 0]}    # crank tip
    frame_B: {position: [0.0, 0, 0], axis: [0, -1, 0]}    # rod's near end
  - name: slide
    type: prismatic
    bodies: [world, slider]
    frame_A: {position: [0, 0, 0], axis: [1, 0, 0]}       # the slide line: the world x axis
    frame_B: {position: [0, 0, 0], axis: [1, 0, 0]}       # displacement = slider x
  - name: wrist_pin
    type: in_plane_revolute                       # loop closure: in-plane rows only
    bodies: [rod, slider]
    frame_A: {position: [0.6, 0, 0], axis: [0, -1, 0]}    # rod's far end
    frame_B: {position: [0.0, 0, 0], axis: [0, -1, 0]}

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]               # m/s^2

simulation:
  scheme: endpoint
  dt: 0.001                                       # s
  duration: 10.0                                  # s
  energy_scale: 3.924                             # J, g sum m_i L_i over the rods = 9.81 (0.04 + 0.36)
