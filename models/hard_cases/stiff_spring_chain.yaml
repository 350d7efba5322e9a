# Hard case: three particles (m = 0.01 kg) in a line along x, tied to the
# world and to each other by springs of k = 1e6 N/m (k/m = 1e8, periods of
# 0.3 to 1.4 ms), stepped at dt = 0.01 s, up to 30 times the fastest period.
# The motion stays on the x axis, where the springs are linear.
name: stiff_spring_chain
description: >-
  Stiff spring chain world-p1-p2-p3, k/m = 1e8, dt = 0.01 s far above the periods.

bodies:
  - {name: p1, type: particle, mass: 0.01, position: [1.001, 0, 0]}
  - {name: p2, type: particle, mass: 0.01, position: [2.0, 0, 0], velocity: [0.5, 0, 0]}
  - {name: p3, type: particle, mass: 0.01, position: [2.9995, 0, 0]}

effects:
  - {name: s1, type: spring, bodies: [world, p1], point_A: [0, 0, 0], stiffness: 1.0e6, rest_length: 1.0}
  - {name: s2, type: spring, bodies: [p1, p2], stiffness: 1.0e6, rest_length: 1.0}
  - {name: s3, type: spring, bodies: [p2, p3], stiffness: 1.0e6, rest_length: 1.0}

simulation:
  scheme: endpoint
  dt: 0.01                                        # s
  duration: 10.0                                  # s
