# A block thrown up an incline with Coulomb friction (docs/theory.md, Coulomb
# friction). The slope rises at a = 20 degrees along +x; mu = 0.5 > tan a =
# 0.364, so the block can rest on it. Thrown up the slope at v0 = 3 m/s it
# slides against gravity and friction, decelerating at g (sin a + mu cos a) =
# 7.9644 m/s^2, stops after v0^2 / (2 g (sin a + mu cos a)) = 0.56501 m at
# t = 0.37668 s, and sticks there (the friction force m g sin a it then
# needs is inside the cone mu m g cos a). Friction takes 5.2085 J of the
# 9 J: the summary's `friction` line; no step gains energy.
# The block is a point mass (a particle): it slides without turning.
name: box_on_incline
description: >-
  Block (m = 2 kg) thrown at 3 m/s up a 20-degree incline with Coulomb
  friction mu = 0.5: slides, stops at 0.565 m and sticks.

bodies:
  - name: block
    type: particle
    mass: 2.0                                        # kg
    position: [0.0, 0.0, 0.0]                        # m: on the slope
    velocity: [2.8190778623577253, 0.0, 1.0260604299770062]  # m/s: 3 m/s up the slope

joints:
  - name: slope
    type: plane_contact
    body: block
    plane_point: [0, 0, 0]                           # m
    normal: [-0.3420201433256687, 0.0, 0.9396926207859084]  # (-sin a, 0, cos a)
    friction: 0.5                                    # Coulomb's mu

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]                  # m/s^2

simulation:
  scheme: endpoint
  dt: 0.001                                          # s
  duration: 1.0                                      # s: stopped after 0.377 s
  energy_scale: 9.0                                  # J, the initial kinetic energy
