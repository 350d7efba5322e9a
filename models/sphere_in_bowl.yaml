# A solid sphere rolling in the paper's bowl z = (x^2 + y^2) / 2 (radius of
# curvature R = 1 m at the bottom), released at rest 2 cm (of the contact
# point) off the bottom. The gap is the centre's distance to the paraboloid
# minus the radius, through the closest point (a Newton solve in the gap
# function; joints/offset_surface.hpp), so the centre moves on the surface
# parallel to the bowl at r, of curvature radius R - r = 0.9 m at the
# bottom. With mu = 0.5 the sphere rolls: small oscillations at
# sqrt(5 g / (7 (R - r))) = 2.790 rad/s (period 2.252 s), where a sphere
# sliding without friction swings at sqrt(g / (R - r)) = 3.302 rad/s
# (1.903 s). Rolling does no work: the energy stays exact.
name: sphere_in_bowl
description: >-
  Solid sphere (m = 1 kg, r = 0.1 m) rolling without slipping in the
  paraboloid bowl z = (x^2 + y^2)/2, released at rest near the bottom.

bodies:
  - name: ball
    type: rigid_body
    mass: 1.0                                        # kg
    inertia: {ixx: 0.004, iyy: 0.004, izz: 0.004}    # kg m^2: 2/5 m r^2
    # m: the centre at r along the bowl's normal from the contact point (0.02, 0, 0.0002)
    position: [0.018000399880039986, 0.0, 0.10018000599800073]

joints:
  - name: bowl
    type: surface_contact
    body: ball
    radius: 0.1                                      # m
    surface: {type: paraboloid, a: 0.5, b: 0.5}      # z = a x^2 + b y^2, 1/m
    side: 1                                          # inside the bowl
    friction: 0.5                                    # Coulomb's mu

effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]                  # m/s^2

simulation:
  scheme: endpoint
  dt: 0.001                                          # s
  duration: 4.5                                      # s: two periods
  energy_scale: 1.0                                  # J
