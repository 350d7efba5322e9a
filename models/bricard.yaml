# An orthogonal Bricard linkage (the six-hinge loop of a kaleidocycle): six
# equal links of length L = 0.2 m closed by six revolute joints, each joint
# axis perpendicular to the next, twists alternating -90/+90 deg, no offsets
# along the axes. One link is the ground (the world), five bodies move.
# Grubler-Kutzbach counts 6 (6 - 1) - 6 x 5 = 0 degrees of freedom; Bricard's
# geometry makes one of the 30 joint rows dependent on the others at every
# configuration, so the loop moves with 1 dof: rank 29 of 30 joint rows,
# 5 x 6 - 29 = 1 (the set-up's rank check finds and drops the row).
#
# Start: every Denavit-Hartenberg joint angle at 90 deg, where the hexagon
# of joint points lies on the edges of a cube of side L:
# p1 = (0, 0, 0) axis z, p2 = (0, L, 0) axis -x, p3 = (0, L, -L) axis y,
# p4 = (-L, L, -L) axis z, p5 = (-L, 0, -L) axis -x, p6 = (-L, 0, 0) axis y.
# Link i (body) runs from p_i to p_(i+1); the ground link from p6 to p1.
# Along the motion the joint angles stay pairwise equal (odd joints, even
# joints: threefold symmetry) and sweep +-120 deg; the second smallest
# singular value of the 6 x 6 loop Jacobian stays above 0.35 rad^-1 m^0
# (no singular pose), so the loop turns over and over.
#
# Rates: the loop's one motion has joint rates (w, -w, w, -w, w, -w),
# w = 15 rad/s; body i turns at the sum of the rates of joints 1..i about
# their axes, and its origin (its joint p_i) moves with the joints before it.
# That kinetic energy (11.26 J) clears the 6.8 J potential range of the
# cycle under gravity. Each link is a rod of 0.5 kg, radius 0.01 m: m L^2/12
# across, m r^2/2 along; body frames are the world's axes, origin at p_i.
name: bricard
description: >-
  Orthogonal Bricard linkage: six equal links, six revolute joints, an
  overconstrained loop (Grubler count 0) that moves with one degree of
  freedom, turning over and over under gravity.

bodies:
  - name: link1                                   # p1 -> p2, along +y
    type: rigid_body
    mass: 0.5                                     # kg
    centre_of_mass: [0.0, 0.1, 0.0]               # m, body frame
    inertia: {ixx: 0.0016666666666666668, iyy: 2.5e-05, izz: 0.0016666666666666668}
    position: [0.0, 0.0, 0.0]                     # p1
    angular_velocity: [0.0, 0.0, 15.0]            # rad/s, world
  - name: link2                                   # p2 -> p3, along -z
    type: rigid_body
    mass: 0.5
    centre_of_mass: [0.0, 0.0, -0.1]
    inertia: {ixx: 0.0016666666666666668, iyy: 0.0016666666666666668, izz: 2.5e-05}
    position: [0.0, 0.2, 0.0]                     # p2
    velocity: [-3.0, 0.0, 0.0]                    # m/s, of p2
    angular_velocity: [15.0, 0.0, 15.0]
  - name: link3                                   # p3 -> p4, along -x
    type: rigid_body
    mass: 0.5
    centre_of_mass: [-0.1, 0.0, 0.0]
    inertia: {ixx: 2.5e-05, iyy: 0.0016666666666666668, izz: 0.0016666666666666668}
    position: [0.0, 0.2, -0.2]                    # p3
    velocity: [-3.0, 3.0, 0.0]
    angular_velocity: [15.0, 15.0, 15.0]
  - name: link4                                   # p4 -> p5, along -y
    type: rigid_body
    mass: 0.5
    centre_of_mass: [0.0, -0.1, 0.0]
    inertia: {ixx: 0.0016666666666666668, iyy: 2.5e-05, izz: 0.0016666666666666668}
    position: [-0.2, 0.2, -0.2]                   # p4
    velocity: [-3.0, 0.0, 3.0]
    angular_velocity: [15.0, 15.0, 0.0]
  - name: link5                                   # p5 -> p6, along +z
    type: rigid_body
    mass: 0.5
    centre_of_mass: [0.0, 0.0, 0.1]
    inertia: {ixx: 0.0016666666666666668, iyy: 0.0016666666666666668, izz: 2.5e-05}
    position: [-0.2, 0.0, -0.2]                   # p5
    velocity: [-3.0, 0.0, 0.0]
    angular_velocity: [0.0, 15.0, 0.0]

joints:
  - {name: j1, type: revolute, bodies: [world, link1], anchor: [0.0, 0.0, 0.0], axis: [0, 0, 1]}
  - {name: j2, type: revolute, bodies: [link1, link2], anchor: [0.0, 0.2, 0.0], axis: [-1, 0, 0]}
  - {name: j3, type: revolute, bodies: [link2, link3], anchor: [0.0, 0.2, -0.2], axis: [0, 1, 0]}
  - {name: j4, type: revolute, bodies: [link3, link4], anchor: [-0.2, 0.2, -0.2], axis: [0, 0, 1]}
  - {name: j5, type: revolute, bodies: [link4, link5], anchor: [-0.2, 0.0, -0.2], axis: [-1, 0, 0]}
  - {name: j6, type: revolute, bodies: [link5, world], anchor: [-0.2, 0.0, 0.0], axis: [0, 1, 0]}

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]

simulation:
  dt: 0.001
  duration: 10.0
  energy_scale: 18.0          # J: the kinetic energy plus the cycle's potential range
  initial_conditions: refuse  # the given state is consistent
