# Accuracy of each scheme against its step size on the reference model: the
# bowl over 6 step sizes (log spaced, halving) for the three fixed-step
# schemes, each recording its energy and constraint errors and where the
# particle is at 5 s (compare with the smallest step's row, or with
# `multibody-sim study`'s Richardson reference, for the trajectory error).
#   multibody-sim sweep models/sweeps/bowl_dt_scheme.yaml --out bowl.csv
model: ../bowl.yaml

parameters:
  - path: simulation.scheme
    values: [endpoint, midpoint, implicit]
  - path: simulation.dt
    range: {from: 0.02, to: 0.000625, count: 6, spacing: log}   # s: 0.02, 0.01, ... 0.000625

record:
  summary: [steps, energy_max, position_max, velocity_max, seconds_per_step]
  quantities:
    - {name: x_end_m, body: particle, position: x}
    - {name: y_end_m, body: particle, position: y}
    - {name: z_end_m, body: particle, position: z}
