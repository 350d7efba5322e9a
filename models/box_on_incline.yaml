# A box thrown up an incline with Coulomb friction on its four bottom
# corners (docs/theory.md, Coulomb friction; several contacts on one body).
# The slope rises at a = 20 degrees along +x; mu = 0.5 > tan a = 0.364, so
# the box can rest on it. Thrown up the slope at v0 = 3 m/s it slides
# against gravity and friction, decelerating at g (sin a + mu cos a) =
# 7.9644 m/s^2, stops after v0^2 / (2 g (sin a + mu cos a)) = 0.56501 m at
# t = 0.37668 s, and sticks there (the friction force m g sin a it then
# needs is inside the cone mu m g cos a). Friction takes 5.2085 J of the
# 9 J: the summary's `friction` line; no step gains energy.
# Four corners on a plane are dependent rows (three normal degrees of
# freedom): the step solves for three and holds the fourth by dependency;
# friction at the corners, 5 cm below the centre, tips the normal forces
# back, and the box slides without turning.
name: box_on_incline
description: >-
  Box (m = 2 kg, 0.4 x 0.2 x 0.1 m) thrown at 3 m/s up a 20-degree incline,
  Coulomb friction mu = 0.5 at its four bottom corners: slides, stops at
  0.565 m and sticks.

bodies:
  - name: box
    type: rigid_body
    mass: 2.0                                        # kg
    inertia: {ixx: 0.008333333333333335, iyy: 0.02833333333333334, izz: 0.03333333333333334}  # kg m^2
    position: [-0.017101007166283436, 0.0, 0.04698463103929543]  # m: 5 cm above the slope
    orientation: {rpy: [0.0, -0.3490658503988659, 0.0]}  # rad: bottom face on the slope
    velocity: [2.8190778623577253, 0.0, 1.0260604299770062]  # m/s: 3 m/s up the slope

joints:
  - {name: corner_1, type: plane_contact, body: box, point: [0.2, 0.1, -0.05],
     normal: [-0.3420201433256687, 0.0, 0.9396926207859084], friction: 0.5}
  - {name: corner_2, type: plane_contact, body: box, point: [-0.2, 0.1, -0.05],
     normal: [-0.3420201433256687, 0.0, 0.9396926207859084], friction: 0.5}
  - {name: corner_3, type: plane_contact, body: box, point: [0.2, -0.1, -0.05],
     normal: [-0.3420201433256687, 0.0, 0.9396926207859084], friction: 0.5}
  - {name: corner_4, type: plane_contact, body: box, point: [-0.2, -0.1, -0.05],
     normal: [-0.3420201433256687, 0.0, 0.9396926207859084], friction: 0.5}

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]                  # m/s^2

simulation:
  scheme: endpoint
  dt: 0.001                                          # s
  duration: 1.0                                      # s: stopped after 0.377 s
  energy_scale: 9.0                                  # J, the initial kinetic energy
