# Names that are markup: the player page must show them as text and run
# nothing (tests/browser/player_test.mjs). Body names may not hold spaces,
# so the body's uses '/' where the model name has spaces.
name: "</script><img src=x onerror=alert(1)>"
description: "<!-- & </script><script>alert(2)</script> -->"
bodies:
  - name: "</script><img/src=x/onerror=alert(1)>"
    type: particle
    mass: 1.0
    position: [0.0, 0.0, 1.0]
    velocity: [0.5, 0.0, 2.0]
effects:
  - type: gravity
    acceleration: [0.0, 0.0, -9.81]
simulation:
  dt: 0.01
  duration: 1.0
