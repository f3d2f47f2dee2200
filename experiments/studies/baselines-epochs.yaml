# Issue 9, item 4, for the paper's other PPO schemes: do proposed-sat, proposed-shared
# and pure-ppo learn as well at 3 epochs per update as at the current default of 10?
# (proposed: ppo-epochs.yaml; residual-sat, shared-sat: their own studies.) 3 training
# seeds at their quick budgets (200 K steps; pure-ppo 500 K); compare the points in the
# sweep's own summary (mean over seeds and episodes with its 95 % interval). Run:
#   uavsim sweep experiments/studies/baselines-epochs.yaml --preset quick --results results/benchmarks
label: epochs per PPO update
title: "epochs per update at the same budget"
key: training.ppo.n_epochs
values: [10, 3]
schemes: [proposed-sat, proposed-shared, pure-ppo]
seeds: [0, 1, 2]
presets:
  smoke: {values: [10, 3], seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick:
    set: {training.total_steps: 200000}
    scheme_set: {pure-ppo: {training.total_steps: 500000}}
