# The robustness study's sensor-noise axis (docs/robustness.md; run all three axes with
# scripts/robustness.py): Gaussian noise on the state the controllers are given (sensors.noise,
# docs/plant.md), at level l the standard deviations l x (5 mm, 0.115 deg) on eta and
# l x (5 mm/s, 0.115 deg/s) on nu, l = 0, 0.5, 1, 2, 4; each run its own noise
# (RunSeed(sensors.seed, run index)). Format: docs/configuration.md ("Sweep files").
name: sweep-robustness-noise
description: "Sensor noise on the paper's seabed-scanning task: at level l standard deviations of l x 5 mm on x, y, z, l x 2 mrad on roll, pitch and yaw, l x 5 mm/s and l x 2 mrad/s on the velocities; each run its own noise; H_p and H_r with each inner loop, LOS and SMC; success: finished with E within 5 cm."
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
  seed: 3
  levels: [0, 0.5, 1, 2, 4]             # l
  uniform:                              # low = high: the standard deviations are l x these (centre 0)
    sensors.noise.eta: [[0.005, 0.005, 0.005, 0.002, 0.002, 0.002], [0.005, 0.005, 0.005, 0.002, 0.002, 0.002]]   # [m, rad]
    sensors.noise.nu: [[0.005, 0.005, 0.005, 0.002, 0.002, 0.002], [0.005, 0.005, 0.005, 0.002, 0.002, 0.002]]    # [m/s, rad/s]
