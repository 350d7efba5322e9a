# Accuracy of the endpoint step against its step size and its order on the
# reference model: the bowl over 5 step sizes (log spaced, halving) at
# orders 2, 4, 6 and 8 (symmetric compositions of the endpoint step), each
# recording its energy and constraint errors and where the particle is at
# 5 s. Successive end positions of one order differ by about 2^-p of the
# previous difference when dt halves (p the order); energy and constraint
# errors stay at round-off at every order.
#   multibody-sim sweep models/sweeps/bowl_dt_order.yaml --out bowl_order.csv
model: ../bowl.yaml

parameters:
  - path: simulation.order
    values: [2, 4, 6, 8]
  - path: simulation.dt
    range: {from: 0.02, to: 0.00125, count: 5, spacing: log}   # s: 0.02, 0.01, ... 0.00125

record:
  summary: [steps, energy_max, position_max, seconds_per_step]
  quantities:
    - {name: x_end_m, body: particle, position: x}
    - {name: y_end_m, body: particle, position: y}
    - {name: z_end_m, body: particle, position: z}
