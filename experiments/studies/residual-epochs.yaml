# For the other PPO schemes: 3 epochs per update learn more than 10 for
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
answer: |
  Paired over the same seeds' evaluation episodes (`python studies/learning_curves.py
  --study residual-epochs`):

  | scheme | 10 epochs [95 %] | 3 epochs [95 %] | 3 − 10 epochs [95 %] | last 20 % of training, 3 / 10 | wall time per run, 3 / 10 (s) |
  |---|---|---|---|---|---|
  | residual-sat | {{ ci @summary x=10 scheme=residual-sat }} | {{ ci @summary x=3 scheme=residual-sat }} | {{ ci ../benchmarks/residual_epochs_paired.csv n_epochs=3 metric=mean_satisfaction col=difference fmt=+.3f }} | {{ cell ../benchmarks/residual_epochs_summary.csv n_epochs=3 col=late_satisfaction }} / {{ cell ../benchmarks/residual_epochs_summary.csv n_epochs=10 col=late_satisfaction }} | {{ cell ../benchmarks/residual_epochs_summary.csv n_epochs=3 col=wall_time_s fmt=.0f }} / {{ cell ../benchmarks/residual_epochs_summary.csv n_epochs=10 col=wall_time_s fmt=.0f }} |

  residual-sat moves little from heuristic-sat at its lr of 3e-5 whatever the epochs, and
  3 epochs train faster; its failures and violations do not change. The 10-epoch point is
  the committed `results/quick/runs/residual-sat-s*` retrained, byte for byte.
