# Four 0.5 kg particles hanging in a vertical chain from a world point, each
# link a spring with a damper (k = 40 N/m, rest length 0.5 m, c = 0.3 N s/m),
# under gravity; started on the vertical at the rest lengths, the bottom mass
# pushed sideways. It sags, swings and settles: the energy decreases in every
# step by exactly the dampers' discrete work.
name: spring_mass_damper_chain
description: >-
  Vertical chain of four particles joined by spring-dampers to a world point,
  under gravity, released with a sideways push on the bottom mass.

bodies:
  - {name: m1, type: particle, mass: 0.5, position: [0, 0, -0.5]}
  - {name: m2, type: particle, mass: 0.5, position: [0, 0, -1.0]}
  - {name: m3, type: particle, mass: 0.5, position: [0, 0, -1.5]}
  - {name: m4, type: particle, mass: 0.5, position: [0, 0, -2.0], velocity: [0.8, 0.3, 0]}

effects:
  - {name: link1, type: spring, bodies: [world, m1], point_A: [0, 0, 0], stiffness: 40, rest_length: 0.5, damping: 0.3}
  - {name: link2, type: spring, bodies: [m1, m2], stiffness: 40, rest_length: 0.5, damping: 0.3}
  - {name: link3, type: spring, bodies: [m2, m3], stiffness: 40, rest_length: 0.5, damping: 0.3}
  - {name: link4, type: spring, bodies: [m3, m4], stiffness: 40, rest_length: 0.5, damping: 0.3}
  - type: gravity
    acceleration: [0, 0, -9.81]

simulation:
  dt: 0.001
  duration: 10.0
  energy_scale: 24.525        # J: m g times the chain's length, 4 x 0.5 x 9.81 x 1.25
