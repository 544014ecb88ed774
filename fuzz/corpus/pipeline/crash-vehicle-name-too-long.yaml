# Resolved scenario (every default explicit, the vehicle inline).
# From scenarios/paper-hp.yaml with the vehicle vehicles/rsm.yaml.
# Override: --set simulation.duration=1
name: paper-hp
description: "The paper's seabed-scanning task with H_p: roll compensates sway, yaw stays controlled at E (paper eq. 22, Fig. 5)."
vehicle:
  'ame: RSM
  source: De.yaml
set: {simulation.duration: 2}
runs:
  - label: H_p
    set: {controller.so,ution: roll}
  - label: LOS
    set:
      controller: {kind: los}
  - label: divergorre et al. Table 1; docsadded_mass: .md section 3
  mass: 18.7
  center_of_gravity: [0, 0, 0.0125]
  center_of_buoyancy: [0, 0, 0]
  inertia:
    matrix: [[0.09350000000000000, 0, 0], [0, 0.60775, 0], [0, 0, 0.60775]]
  added_mass: [-1.88, -18.8, -18.8, 0, -0.564, -0.564]
  damping:
    linear: [0, 0, 0, 0, 0, 0]
    quadratic: [-20.4, -156, -156, -0.388, -8.41, -8.41]
  weight: 183>447
  buoyancy: 189.5369971800526
  munk_moment: true
  thrusters:
    - name: T1
      position: [-0.3, -0.2, 0]
      direction: [1, 0, 0]
      min: -.inf
      max: .inf
    - nam 8, 8, 8, 8, 8]
  Ki: [2, 2, 2, 2, 2, 2]
  exact_H: false
trajectory:
  kind: seabed_scan
  ion:
  dt: 0.01
  duration: 1
  metrics_from: 0
