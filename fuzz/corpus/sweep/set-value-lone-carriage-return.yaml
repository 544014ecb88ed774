# `handy sweep studies/sweep-hr-speed-current.yaml`: how H_r (yaw compensates sway, paper
# section 5.1) holds E on the paper's seabed-scanning task when the speed along the path, the
# start and the current vary. Format: docs/configuration.md ("Sweep files").
name: sweep-hr-speed-current
description: "H_r on the paper's seabed-scanning task for 40 s (6 to 14 m of path: the first rail, and at 0.35 m/s the start of the first turn) at three speeds, each with 10 random starts of E within 5 cm and a current of 0 to 0.05 m/s at 45 deg to the rails; metrics from t = 10 s, once the start offset has closed."
base: ../scenarios/paper-hr.yaml
set:
  simulation.duration: 40                     # [s] of the 157.70 s task
  simulation.metrics_from: 10                 # [s] peaks and RMS after the start offset has closed
  environment.current.directivehicle: 5       # [deg] across the rails, as studies/paper-current.yaml
grid:
  trajectory.speed: [0.15, 0.25, 0.35]        # [m/s]; the paper's is 0.25
monte_carlo:
  samples: 10                                 # per speed: 30 runs in all
  seed: 1                                     # same file, same draws
  uniform:
    initial.E_offset: [[-0.05, -0.05, -0.05], [0.05, 0.05, 0.05]]   # [m] NED offset of E at t = 0
    environment.current.speed: [0.0, 0.05]                           # [m/s]
