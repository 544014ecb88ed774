# The robustness study's model-error axis (docs/robustness.md; run all three axes with
# scripts/robustness.py): the plant's mass, inertia, added mass and quadratic damping each
# multiplied by its own factor drawn uniformly in [1 - l, 1 + l], and its centre of gravity moved
# by up to l x 1 cm per axis, at l = 0, 0.1, 0.2, 0.3, 0.5; the controllers keep the RSM of
# vehicles/rsm.yaml. Format: docs/configuration.md ("Sweep files").
name: sweep-robustness-model
description: "Model error between the controller and the plant on the paper's seabed-scanning task: at level l every factor on the plant's mass (and weight), inertia, added mass (6) and quadratic damping (6) drawn in [1 - l, 1 + l], the CG moved within +-l x 1 cm per axis; H_p and H_r with each inner loop, LOS and SMC; success: finished with E within 5 cm."
base: ../scenarios/paper-robustness.yaml
success_max_error: 0.05                 # [m] peak position error of E for a run to succeed
grid:
  controller:                           # a map replaces the whole section: the defaults are Table 1's (E, K, Kp, Ki)
    - {kind: handy, solution: roll}                                # H_p, eq. (12)
    - {kind: handy, solution: roll, inner_loop: sliding_mode}      # H_p, Yoerger and Slotine 1985
    - {kind: handy, solution: roll, inner_loop: super_twisting}    # H_p, Shtessel et al. 2010
    - {kind: handy, solution: yaw}                                 # H_r, eq. (12)
    - {kind: handy, solution: yaw, inner_loop: sliding_mode}
    - {kind: handy, solution: yaw, inner_loop: super_twisting}
    - {kind: los}                                                  # Breivik and Fossen 2005
    - {kind: smc}                                                  # Elmokadem et al. 2016
monte_carlo:
  samples: 100                          # per controller and level: 8 x 5 x 100 = 4000 runs
  seed: 1
  common_draws: true                    # every controller meets the same 30 plants at each level
  levels: [0, 0.1, 0.2, 0.3, 0.5]       # l
  uniform:                              # x; the value applied is centre + l x
    plant.perturb.mass: [-1, 1]
    plant.perturb.inertia: [-1, 1]
    plant.perturb.added_mass: [[-1, -1, -1, -1, -1, -1], [1, 1, 1, 1, 1, 1]]
    plant.perturb.quadratic_damping: [[-1, -1, -1, -1, -1, -1], [1, 1, 1, 1, 1, 1]]
    plant.perturb.cg_offset: [[-0.01, -0.01, -0.01], [0.01, 0.01, 0.01]]   # [m] per unit level
  centre:                               # factors around 1; the CG offset around 0
    plant.perturb.mass: 1
    plant.perturb.inertia: 1
    plant.perturb.added_mass: [1, 1, 1, 1, 1, 1]
    plant.perturb.quadratic_damping: [1, 1, 1, 1, 1, 1]
