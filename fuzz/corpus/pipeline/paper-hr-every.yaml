name: paper-hr-every
description: "The paper's seabed-scanning task with H_r: yaw compensates sway, roll stays controlled at E (paper Fig. 5)."
vehicle: ../vehicles/rsm.yaml
controller:
  kind: handy
  solution: yaw
  task: [surge, sway, heave, yaw]   # the seabed-scanning task (paper section 2.1)
  tracking_point: [0.2, 0, 0.2]     # [m] E, Table 1
  K: 8                              # [1/s] Table 1
  Kp: 8                             # [1/s] Table 1
  Ki: 2                             # [1/s^2] Table 1
  exact_H: false                    # Algorithm 1
trajectory:                         # docs/conventions.md section 4
  kind: seabed_scan
  rails: 3
  rail_length: 10
  turn_radius: 1.5
  speed: 0.25
  depth: 2
  start: [0, 0]
  heading_deg: 0
  first_turn: starboard
  ramp_time: 0
environment:
  current: {speed: 0, direction_deg: 0}
initial:
  E_offset: [0, 0, 0]
  attitude_deg: [0, 0, 0]
  nu: auto
simulation:
  dt: 0.01
  duration: auto                    # the trajectory's own, 157.70 s
output:
  every: 7        # rows 0, 7, 14, ... and the last
  max_samples: 100
