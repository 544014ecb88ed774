name: paper-hp-real-plant
description: "The paper's task with H_p against a plant that behaves like a vehicle: thrusters with a 0.1 s lag and a rate limit of 100 N/s, a heavier plant with damping the controller does not know, sensor noise, a control rate of 50 Hz, and T4 stuck from t = 154 s (docs/plant.md)."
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
plant:                              # docs/plant.md: the vehicle the simulation moves
  vehicle:                          # RSM (vehicles/rsm.yaml) with thrusters that respond
    name: RSM with lagging thrusters
    source: "vehicles/rsm.yaml; thruster response assumed for the example"
    mass: 18.7
    center_of_gravity: [0, 0, 0.0125]
    center_of_buoyancy: [0, 0, 0]
    inertia: {shape: cylinder, length: 0.6, radius: 0.1}
    added_mass: [-1.88, -18.8, -18.8, 0, -0.564, -0.564]
    damping:
      quadratic: [-20.4, -156, -156, -0.388, -8.41, -8.41]
    buoyancy: {volume: 0.01884955592153876}
    thrusters:
      - {name: T1, position: [-0.3, -0.2, 0], direction: [1, 0, 0], time_constant: 0.1, rate_limit: 100}
      - {name: T2, position: [-0.3, 0.2, 0], direction: [1, 0, 0], time_constant: 0.1, rate_limit: 100}
      - {name: T3, position: [0, -0.2, 0], direction: [0, 0, 1], time_constant: 0.1, rate_limit: 100}
      - {name: T4, position: [0, 0.2, 0], direction: [0, 0, 1], time_constant: 0.1, rate_limit: 100}
  perturb:
    mass: 1.02                      # 2 % heavier (and so 2 % more weight) than the controller knows
    quadratic_damping: 1.1          # 10 % more drag
    extra_linear_damping: [-1, -2, -2, 0, -0.1, -0.1]
faults:
  - {thruster: T4, at: 154, force: 3}     # T4 stuck at 3 N (about its mean) from t = 154 s, 3.7 s before the end
sensors:
  noise:
    eta: [0.005, 0.005, 0.005, 0.002, 0.002, 0.002]   # [m, rad]
    nu: [0.005, 0.005, 0.005, 0.002, 0.002, 0.002]    # [m/s, rad/s]
  seed: 1
  delay: 0
environment:
  current: {speed: 0, direction_deg: 0}
initial:
  E_offset: [0, 0, 0]
  attitude_deg: [0, 0, 0]
  nu: auto
simulation:
  dt: 0.01
  control_every: 2                # the controller at 50 Hz, the plant at 100 Hz
  duration: auto                    # the trajectory's own, 157.70 s
