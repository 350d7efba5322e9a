# Which starting angles make the double pendulum flip, and when: a 4 x 4
# grid of the two hinge angles (released at rest), each run 10 s, recording
# the time the second rod first folds over the first (|hinge2| passes pi:
# the joint angle is unwrapped, so a flip is not a jump to -pi) and the time
# the first rod first passes upright (hinge1 is measured from the horizontal
# +x axis, hanging straight down is -pi/2, upright +pi/2).
#   multibody-sim sweep models/sweeps/double_pendulum_angles.yaml --out angles.csv
#   mpirun -n 4 multibody-sim sweep models/sweeps/double_pendulum_angles.yaml --out angles.csv
model: ../double_pendulum_by_joint_angles.yaml

set:                                    # every run
  initial.joint_velocities.hinge1: 0.0  # rad/s: released at rest
  initial.joint_velocities.hinge2: 0.0
  simulation.duration: 10.0             # s

parameters:                             # the grid: every hinge1 with every hinge2
  - path: initial.joint_positions.hinge1
    values: [-0.5, 0.0, 0.5, 1.0]       # rad from the horizontal
  - path: initial.joint_positions.hinge2
    values: [-2.0, -1.0, 1.0, 2.0]      # rad, rod2 relative to rod1

record:
  summary: [steps, energy_max, position_max]
  quantities:
    - name: flip_time                   # s; empty: no flip within 10 s
      joint: hinge2
      first_time_abs_above: 3.141592653589793
    - name: upright_time                # s; empty: rod1 never passes upright
      joint: hinge1
      first_time_above: 1.5707963267948966
    - name: hinge2_end                  # rad, unwrapped: counts the turns
      joint: hinge2
