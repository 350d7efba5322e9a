# A nut running down a vertical screw under gravity, frictionless: the screw
# joint's reference model. The nut (a ring of radius 0.1 m, I = m r^2 / 2
# about the axis) is on the world's z axis; the screw joint couples its
# descent d to its turning angle theta, d = pitch theta, so with
# L = (m pitch^2 + I) theta_dot^2 / 2 - m g pitch theta the motion is
# uniformly accelerated:
#
#   d(t) = a t^2 / 2,   a = -g m pitch^2 / (m pitch^2 + I)
#
# (here a = -0.0488 m/s^2: the nut turns about three times in the 2 s,
# passing theta = +-pi on each turn). tests/test_screw_joint.cpp checks the
# trajectory against this closed form.
name: screw_jack
description: a 2 kg nut released at rest on a vertical screw of pitch 5 mm/rad (31.4 mm per turn), falling and spinning under gravity for 2 s

bodies:
  - name: nut
    type: rigid_body
    mass: 2.0                                   # kg
    inertia: {ixx: 0.0051, iyy: 0.0051, izz: 0.01} # kg m^2, a ring of radius 0.1 m
    position: [0, 0, 0]                         # m, world: on the screw's axis
    orientation: {rpy: [0, 0, 0]}

joints:
  - name: thread
    type: screw
    bodies: [world, nut]
    anchor: [0, 0, 0]                           # m, world
    axis: [0, 0, 1]                             # the screw's axis, up
    pitch: 0.005                                # m/rad: the nut rises 5 mm per rad of positive turn

effects:
  - type: gravity
    acceleration: [0, 0, -9.81]                 # m/s^2

simulation:
  scheme: endpoint
  dt: 0.001                                     # s
  duration: 2.0                                 # s
  energy_scale: 1.915                           # J, m g |d(2 s)|: the potential energy released
