# One DDPG update ratio for every run (protocol v2): the default scenario trains ddpg at
# 0.25 gradient updates per env step (experiments/presets/quick.yaml), the sweeps at 0.05
# (for cost). The two on validation episodes, 3 seeds at the paper's 200 K steps, one
# change (training.ddpg.utd_ratio). Run:
#   uavsim sweep experiments/studies/ddpg-utd-validation.yaml --preset quick --results results/quick
title: "DDPG update-to-data ratio on validation episodes: 0.05 against 0.25"
label: "DDPG gradient updates per env step"
split: validation
points:
  - {x: 0.05, label: "0.05 (the sweeps)", set: {training.ddpg.utd_ratio: 0.05}}
  - {x: 0.25, label: "0.25 (the default scenario)", set: {training.ddpg.utd_ratio: 0.25}}
schemes: [ddpg]
seeds: [0, 1, 2]
presets:
  smoke: {seeds: [0], set: {training.n_envs: 2}}
  quick: {set: {training.total_steps: 200000}}
