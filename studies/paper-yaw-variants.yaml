# The candidates of docs/paper-yaw.md section 1, fixed before running: each variant is the
# paper task of `base` with its `set` (dotted keys as --set), run with the four controllers.
# Run: /usr/bin/python3 scripts/paper_yaw.py (writes the table of docs/paper-yaw.md).
name: paper-yaw
base: ../scenarios/paper-hp.yaml
controllers:                       # label: the controller section of the run
  H_p: {kind: handy, solution: roll}
  H_r: {kind: handy, solution: yaw}
  LOS: {kind: los}
  SMC: {kind: smc}
variants:
  - label: baseline
    what: "handy's defaults"
    set: {}
  - label: lever-0.1
    what: "thrusters at y = +-0.1 m"
    set:
      vehicle.thrusters[0].position: [-0.3, -0.1, 0]
      vehicle.thrusters[1].position: [-0.3, 0.1, 0]
      vehicle.thrusters[2].position: [0, -0.1, 0]
      vehicle.thrusters[3].position: [0, 0.1, 0]
  - label: neutral
    what: "B = W = 183.447 N"
    set:
      vehicle.weight: 183.447
      vehicle.buoyancy: 183.447
  - label: no-munk
    what: "no Munk moment (controller and plant)"
    set:
      vehicle.munk_moment: false
  - label: limits-5
    what: "thrusters within +-5 N"
    set:
      vehicle.thrusters[0].min: -5
      vehicle.thrusters[0].max: 5
      vehicle.thrusters[1].min: -5
      vehicle.thrusters[1].max: 5
      vehicle.thrusters[2].min: -5
      vehicle.thrusters[2].max: 5
      vehicle.thrusters[3].min: -5
      vehicle.thrusters[3].max: 5
  - label: lag-0.1
    what: "0.1 s thruster lag (plant)"
    set:
      vehicle.thrusters[0].time_constant: 0.1
      vehicle.thrusters[1].time_constant: 0.1
      vehicle.thrusters[2].time_constant: 0.1
      vehicle.thrusters[3].time_constant: 0.1
  - label: model-munk
    what: "the controller's model without the Munk moment, the plant with it"
    set:
      vehicle.munk_moment: false
      plant.vehicle: ../vehicles/rsm.yaml
  - label: rate-10hz
    what: "controller at 10 Hz"
    set:
      simulation.control_every: 10
  - label: delay-50ms
    what: "the state of 50 ms before"
    set:
      sensors.delay: 5
  - label: c2
    what: "eased junctions"
    set:
      trajectory.junctions: eased
  - label: lever-0.1+no-munk
    what: "1 and 3"
    set:
      vehicle.thrusters[0].position: [-0.3, -0.1, 0]
      vehicle.thrusters[1].position: [-0.3, 0.1, 0]
      vehicle.thrusters[2].position: [0, -0.1, 0]
      vehicle.thrusters[3].position: [0, 0.1, 0]
      vehicle.munk_moment: false
  - label: lever-0.1+neutral
    what: "1 and 2"
    set:
      vehicle.thrusters[0].position: [-0.3, -0.1, 0]
      vehicle.thrusters[1].position: [-0.3, 0.1, 0]
      vehicle.thrusters[2].position: [0, -0.1, 0]
      vehicle.thrusters[3].position: [0, 0.1, 0]
      vehicle.weight: 183.447
      vehicle.buoyancy: 183.447
  - label: no-munk+c2
    what: "3 and 9"
    set:
      vehicle.munk_moment: false
      trajectory.junctions: eased
  - label: lever-0.1+limits-5+lag-0.1
    what: "1, 4 and 5"
    set:
      vehicle.thrusters[0].position: [-0.3, -0.1, 0]
      vehicle.thrusters[1].position: [-0.3, 0.1, 0]
      vehicle.thrusters[2].position: [0, -0.1, 0]
      vehicle.thrusters[3].position: [0, 0.1, 0]
      vehicle.thrusters[0].min: -5
      vehicle.thrusters[0].max: 5
      vehicle.thrusters[1].min: -5
      vehicle.thrusters[1].max: 5
      vehicle.thrusters[2].min: -5
      vehicle.thrusters[2].max: 5
      vehicle.thrusters[3].min: -5
      vehicle.thrusters[3].max: 5
      vehicle.thrusters[0].time_constant: 0.1
      vehicle.thrusters[1].time_constant: 0.1
      vehicle.thrusters[2].time_constant: 0.1
      vehicle.thrusters[3].time_constant: 0.1
  - label: lever-0.1+limits-5
    what: "1 and 4"
    set:
      vehicle.thrusters[0].position: [-0.3, -0.1, 0]
      vehicle.thrusters[1].position: [-0.3, 0.1, 0]
      vehicle.thrusters[2].position: [0, -0.1, 0]
      vehicle.thrusters[3].position: [0, 0.1, 0]
      vehicle.thrusters[0].min: -5
      vehicle.thrusters[0].max: 5
      vehicle.thrusters[1].min: -5
      vehicle.thrusters[1].max: 5
      vehicle.thrusters[2].min: -5
      vehicle.thrusters[2].max: 5
      vehicle.thrusters[3].min: -5
      vehicle.thrusters[3].max: 5
  - label: lever-0.1+no-munk+limits-5+lag-0.1+c2
    what: "1, 3, 4, 5 and 9"
    set:
      vehicle.thrusters[0].position: [-0.3, -0.1, 0]
      vehicle.thrusters[1].position: [-0.3, 0.1, 0]
      vehicle.thrusters[2].position: [0, -0.1, 0]
      vehicle.thrusters[3].position: [0, 0.1, 0]
      vehicle.munk_moment: false
      vehicle.thrusters[0].min: -5
      vehicle.thrusters[0].max: 5
      vehicle.thrusters[1].min: -5
      vehicle.thrusters[1].max: 5
      vehicle.thrusters[2].min: -5
      vehicle.thrusters[2].max: 5
      vehicle.thrusters[3].min: -5
      vehicle.thrusters[3].max: 5
      vehicle.thrusters[0].time_constant: 0.1
      vehicle.thrusters[1].time_constant: 0.1
      vehicle.thrusters[2].time_constant: 0.1
      vehicle.thrusters[3].time_constant: 0.1
      trajectory.junctions: eased
