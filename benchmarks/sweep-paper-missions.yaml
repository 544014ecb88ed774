# `handy sweep benchmarks/sweep-paper-missions.yaml`: 1,000 copies of the paper mission, for
# measuring a sweep's throughput (README, "Speed"). Its one Monte Carlo key is drawn in [8, 8],
# Table 1's K, so every run is scenarios/paper-hp.yaml (15,770 steps, H_p) with the same metrics;
# set samples to 10000 for the 10,000-mission figure. Format: docs/configuration.md ("Sweep files").
name: sweep-paper-missions
description: "1,000 copies of the paper mission (H_p, Table 1, 157.70 s): throughput of a sweep."
base: ../scenarios/paper-hp.yaml
monte_carlo:
  samples: 1000
  seed: 1
  uniform:
    controller.K: [8, 8]    # [1/s] Table 1's: every run is the paper mission
