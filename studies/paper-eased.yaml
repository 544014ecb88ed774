# What eased junctions change on the paper's seabed-scanning task (docs/conventions.md section 4):
# H_p, H_r, LOS and SMC with the paper's semicircular turns (the curvature jumps at each
# rail/turn junction) and with eased turns (trajectory.junctions: eased: easements of 1 m, the
# curvature and its rate continuous, same rails, spacing and speed). The table of docs/trajectory.md
# comes from this study.
#   handy compare studies/paper-eased.yaml --out out/paper-eased --force
#   /usr/bin/python3 scripts/junction_effects.py out/paper-eased
# Format: docs/configuration.md, "Study files".
name: paper-eased
description: "H_p, H_r, LOS and SMC on the paper task with semicircular turns (arc) and with eased junctions (sin^2 easements of 1 m, the same rails, spacing and speed)."
base: ../scenarios/paper-hp.yaml
runs:
  - label: H_p-arc
    set: {controller.solution: roll}
  - label: H_p-eased
    set: {controller.solution: roll, trajectory.junctions: eased}
  - label: H_r-arc
    set: {controller.solution: yaw}
  - label: H_r-eased
    set: {controller.solution: yaw, trajectory.junctions: eased}
  - label: LOS-arc
    set:
      controller: {kind: los}
  - label: LOS-eased
    set:
      controller: {kind: los}
      trajectory.junctions: eased
  - label: SMC-arc
    set:
      controller: {kind: smc}
  - label: SMC-eased
    set:
      controller: {kind: smc}
      trajectory.junctions: eased
