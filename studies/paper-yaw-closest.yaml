# The variant of the paper task closest to the paper's yaw figures (docs/paper-yaw.md): the
# controllers' model without the Munk moment, the plant with it; H_p, H_r, LOS and SMC as in
# studies/paper.yaml.   handy compare studies/paper-yaw-closest.yaml --out out/paper-yaw-closest --force
name: paper-yaw-closest
description: "H_p, H_r, LOS and SMC on the paper's task with the controllers' model without the Munk moment and the plant with it (docs/paper-yaw.md): the closest of the candidates to the paper's yaw figures, and still far from them."
base: ../scenarios/paper-yaw-model-munk.yaml
runs:
  - label: H_p
    set: {controller.solution: roll}
  - label: H_r
    set: {controller.solution: yaw}
  - label: LOS
    set:
      controller: {kind: los}
  - label: SMC
    set:
      controller: {kind: smc}
