# Issue 9, item 4, for the other PPO schemes: does shared-sat (the per-UAV actor with
# velocity commands, purely learned) learn as well at 3 epochs per update as at 10?
# 3 training seeds at its budget of the quick reproduction (500 K steps); the 10-epoch
# point is the current default (10). Run:
#   uavsim sweep experiments/studies/shared-sat-epochs.yaml --preset quick --results results/benchmarks
# The learning curves and the paired table: python studies/learning_curves.py --study shared-sat-epochs
label: epochs per PPO update
title: "epochs per update at the same budget"
key: training.ppo.n_epochs
values: [10, 3]
schemes: [shared-sat]
seeds: [0, 1, 2]
presets:
  smoke: {values: [10, 3], seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 500000}}
