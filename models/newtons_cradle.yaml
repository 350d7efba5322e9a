# Newton's cradle: five equal steel balls, each a particle on a massless
# string (a distance joint to its anchor), touching in a row at rest, with
# elastic sphere contacts between neighbours (docs/theory.md, simultaneous
# impacts). The first ball is released from 0.3 rad; it meets the row at the
# bottom with v = 2 sqrt(g L) sin(0.15) = 0.51273 m/s, and the impulse runs
# through the row as four sequential elastic impacts, each exchanging two
# velocities: the first ball stops and the last leaves with v (the textbook
# outcome). A quarter period later it swings back and the impulse runs the
# other way. Every impact keeps the kinetic energy exactly and the balls'
# horizontal momentum (the strings are vertical at the impact).
name: newtons_cradle
description: >-
  Five balls (m = 0.1 kg, r = 0.02 m) on 0.3 m strings, elastic contacts
  between neighbours; the first released from 0.3 rad.

bodies:                          # hanging 1 m above the ground, strings from z = 1.3 m
  - {name: ball1, type: particle, mass: 0.1, position: [-0.08865606199840186, 0, 1.0133990532623182]}  # m: -L sin 0.3, 1 + L (1 - cos 0.3)
  - {name: ball2, type: particle, mass: 0.1, position: [0.04, 0, 1]}
  - {name: ball3, type: particle, mass: 0.1, position: [0.08, 0, 1]}
  - {name: ball4, type: particle, mass: 0.1, position: [0.12, 0, 1]}
  - {name: ball5, type: particle, mass: 0.1, position: [0.16, 0, 1]}

joints:
  - {name: string1, type: distance, bodies: [world, ball1], point_A: [0, 0, 1.3], length: 0.3}
  - {name: string2, type: distance, bodies: [world, ball2], point_A: [0.04, 0, 1.3], length: 0.3}
  - {name: string3, type: distance, bodies: [world, ball3], point_A: [0.08, 0, 1.3], length: 0.3}
  - {name: string4, type: distance, bodies: [world, ball4], point_A: [0.12, 0, 1.3], length: 0.3}
  - {name: string5, type: distance, bodies: [world, ball5], point_A: [0.16, 0, 1.3], length: 0.3}
  - {name: contact12, type: sphere_contact, bodies: [ball1, ball2], radius_A: 0.02, radius_B: 0.02, restitution: 1.0}
  - {name: contact23, type: sphere_contact, bodies: [ball2, ball3], radius_A: 0.02, radius_B: 0.02, restitution: 1.0}
  - {name: contact34, type: sphere_contact, bodies: [ball3, ball4], radius_A: 0.02, radius_B: 0.02, restitution: 1.0}
  - {name: contact45, type: sphere_contact, bodies: [ball4, ball5], radius_A: 0.02, radius_B: 0.02, restitution: 1.0}

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]   # m/s^2

simulation:
  scheme: endpoint
  dt: 0.0005                     # s: the projected energy also at round-off (1e-3 s: 1.6e-12)
  duration: 5.0                  # s: 9 collisions of the row, 36 impacts
  energy_scale: 0.0131445      # J, m g L (1 - cos 0.3) of the released ball
