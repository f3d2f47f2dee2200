# Issue 9, item 4, for the other PPO schemes: 3 epochs per update learn more than 10 for
# `proposed` (ppo-epochs.yaml), but a new default changes every PPO scheme. Does
# residual-sat (residual PPO over heuristic-sat) learn as well at 3 epochs? 3 training
# seeds at its budget of the quick reproduction (1 M steps); the 10-epoch point is the
# current default (10). Run:
#   uavsim sweep experiments/studies/residual-epochs.yaml --preset quick --results results/benchmarks
# The learning curves and the paired table: python studies/learning_curves.py --study residual-epochs
label: epochs per PPO update
title: "epochs per update at the same budget"
key: training.ppo.n_epochs
values: [10, 3]
schemes: [residual-sat]
seeds: [0, 1, 2]
presets:
  smoke: {values: [10, 3], seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 1000000}}
