# How the four-bar's peak joint reactions change with the crank speed and the
# coupler's length: the crank's starting rate (a joint rate held while the
# loader makes the state consistent) times where the coupler's far joint C
# sits on it (its effective length b; the coupler's mass stays that of the
# 1 m rod). Each run 2 s; records the largest force each pivot carries.
#   multibody-sim sweep models/sweeps/fourbar_reactions.yaml --out fourbar.csv
model: ../S4_fourbar.yaml

set:
  initial.joint_positions.A: 1.0471975511965976   # rad: the crank at 60 deg
  simulation.duration: 2.0                        # s

parameters:
  - path: initial.joint_velocities.A              # rad/s, crank speed
    values: [1.0, 2.0, 4.0, 8.0]
  - path: joints[C].frame_A.position[0]           # m along the coupler: its length b
    range: {from: 0.9, to: 1.1, count: 3}

record:
  summary: [steps, energy_max, position_max, velocity_max]
  quantities:
    - {name: peak_A_N, reaction: A, force: magnitude, at: max}   # ground pivot of the crank
    - {name: peak_B_N, reaction: B, force: magnitude, at: max}   # crank - coupler
    - {name: peak_D_N, reaction: D, force: magnitude, at: max}   # ground pivot of the rocker
    - {name: rocker_end_rad, joint: D}                           # rocker angle at 2 s
