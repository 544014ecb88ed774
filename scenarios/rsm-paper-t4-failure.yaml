name: rsm-paper-t4-failure
description: "The paper's task with H_p; T4 (mid-hull, starboard, vertical) dies at t = 60 s, at the start of the second rail, and the controller, told of it 0.5 s later, switches to the best task left to T1-T3: surge and sway of E, yaw compensating sway (heave and roll only together: the paper task has no solution). docs/reconfiguration.md"
vehicle: ../vehicles/rsm.yaml
controller:
  kind: handy
  solution: roll
  task: [surge, sway, heave, yaw]   # the seabed-scanning task (paper section 2.1)
  tracking_point: [0.2, 0, 0.2]     # [m] E, Table 1
  K: 8                              # [1/s] Table 1
  Kp: 8                             # [1/s] Table 1
  Ki: 2                             # [1/s^2] Table 1
  exact_H: false                    # Algorithm 1
  reconfiguration:                  # docs/reconfiguration.md
    policy: best                    # switch to the best candidate for T1-T3
    detection_delay: 0.5            # [s] from the failure to the controller being told
    transition: 1                   # [s] decay of the bumpless command offset
    integral: carry                 # chi kept on the DOFs controlled before and after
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
faults:
  - {thruster: T4, at: 60, force: 0}   # T4 dead from t = 60 s
environment:
  current: {speed: 0, direction_deg: 0}
initial:
  E_offset: [0, 0, 0]
  attitude_deg: [0, 0, 0]
  nu: auto
simulation:
  dt: 0.01
  duration: auto                    # the trajectory's own, 157.70 s
