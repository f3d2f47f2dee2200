# For the other PPO schemes: does shared-sat (the per-UAV actor with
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
answer: |
  Paired over the same seeds' evaluation episodes (`python studies/learning_curves.py
  --study shared-sat-epochs`):

  | scheme | 10 epochs [95 %] | 3 epochs [95 %] | 3 − 10 epochs [95 %] | last 20 % of training, 3 / 10 | wall time per run, 3 / 10 (s) |
  |---|---|---|---|---|---|
  | shared-sat | {{ ci @summary x=10 scheme=shared-sat }} | {{ ci @summary x=3 scheme=shared-sat }} | {{ ci ../benchmarks/shared_sat_epochs_paired.csv n_epochs=3 metric=mean_satisfaction col=difference fmt=+.3f }} | {{ cell ../benchmarks/shared_sat_epochs_summary.csv n_epochs=3 col=late_satisfaction }} / {{ cell ../benchmarks/shared_sat_epochs_summary.csv n_epochs=10 col=late_satisfaction }} | {{ cell ../benchmarks/shared_sat_epochs_summary.csv n_epochs=3 col=wall_time_s fmt=.0f }} / {{ cell ../benchmarks/shared_sat_epochs_summary.csv n_epochs=10 col=wall_time_s fmt=.0f }} |

  The per-UAV actor of shared-sat learns less per step at 3 epochs (its curves part early)
  and about as much per wall-clock minute, so proposed's gain from fewer epochs does not
  carry over: the epochs are a per-scheme default, 3 for proposed and 10 for shared-sat.
