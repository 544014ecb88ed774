# The robustness study's thruster-lag axis (docs/robustness.md; run all three axes with
# scripts/robustness.py): every thruster of the plant answers its command with a first-order lag
# (thrusters[i].time_constant, docs/plant.md) of its own, drawn uniformly in [0.75 T, 1.25 T], at
# T = 0, 0.05, 0.1, 0.2, 0.3 s; the controllers do not know it. Format: docs/configuration.md
# ("Sweep files").
name: sweep-robustness-lag
description: "Thruster lag the controllers do not know on the paper's seabed-scanning task: at level T each of the plant's four thrusters with its own time constant drawn in [0.75 T, 1.25 T]; H_p and H_r with each inner loop, LOS and SMC; success: finished with E within 5 cm."
base: ../scenarios/paper-robustness.yaml
success_max_error: 0.05                 # [m]
grid:
  controller:
    - {kind: handy, solution: roll}
    - {kind: handy, solution: roll, inner_loop: sliding_mode}
    - {kind: handy, solution: roll, inner_loop: super_twisting}
    - {kind: handy, solution: yaw}
    - {kind: handy, solution: yaw, inner_loop: sliding_mode}
    - {kind: handy, solution: yaw, inner_loop: super_twisting}
    - {kind: los}
    - {kind: smc}
monte_carlo:
  samples: 100
  seed: 2
  common_draws: true
  levels: [0, 0.05, 0.1, 0.2, 0.3]      # [s] T
  uniform:                              # the time constant is l x (centre 0)
    plant.vehicle.thrusters[0].time_constant: [0.75, 1.25]
    plant.vehicle.thrusters[1].time_constant: [0.75, 1.25]
    plant.vehicle.thrusters[2].time_constant: [0.75, 1.25]
    plant.vehicle.thrusters[3].time_constant: [0.75, 1.25]
