name: paper-yaw-model-munk
description: "The paper's seabed-scanning task with H_r, the controller's model without the Munk moment and the plant with it: of the choices the paper leaves open (docs/paper-yaw.md), the one closest to its yaw figures by the distance fixed there, and still far from them (H_r 14.96 deg against 25, H_p 0.47 deg against about 12.5; H_r below LOS's and SMC's yaw errors only for SMC)."
vehicle:                            # the controller's model: vehicles/rsm.yaml without the Munk moment
  name: RSM without the Munk moment (controller's model)
  source: "vehicles/rsm.yaml with munk_moment: false (MSS zeroes the Munk moment); docs/paper-yaw.md"
  mass: 18.7
  center_of_gravity: [0, 0, 0.0125]
  center_of_buoyancy: [0, 0, 0]
  inertia: {shape: cylinder, length: 0.6, radius: 0.1}
  added_mass: [-1.88, -18.8, -18.8, 0, -0.564, -0.564]
  damping:
    linear: [0, 0, 0, 0, 0, 0]
    quadratic: [-20.4, -156, -156, -0.388, -8.41, -8.41]
  gravity: 9.81
  water_density: 1025
  weight: auto
  buoyancy: {volume: 0.01884955592153876}
  munk_moment: false                # the only difference from the plant
  thrusters:
    - {name: T1, position: [-0.3, -0.2, 0], direction: [1, 0, 0]}
    - {name: T2, position: [-0.3, 0.2, 0], direction: [1, 0, 0]}
    - {name: T3, position: [0, -0.2, 0], direction: [0, 0, 1]}
    - {name: T4, position: [0, 0.2, 0], direction: [0, 0, 1]}
plant:
  vehicle: ../vehicles/rsm.yaml     # the plant keeps the Munk moment (docs/conventions.md section 3)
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
