# For the paper's other PPO schemes: do proposed-sat, proposed-shared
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
answer: |
  Paired over the same seeds' evaluation episodes (`python studies/learning_curves.py
  --study baselines-epochs`):

  | scheme | 10 epochs [95 %] | 3 epochs [95 %] | 3 − 10 epochs [95 %] | last 20 % of training, 3 / 10 | wall time per run, 3 / 10 (s) |
  |---|---|---|---|---|---|
  | proposed-sat | {{ ci @summary x=10 scheme=proposed-sat }} | {{ ci @summary x=3 scheme=proposed-sat }} | {{ ci ../benchmarks/baselines_epochs_paired.csv scheme=proposed-sat n_epochs=3 metric=mean_satisfaction col=difference fmt=+.3f }} | {{ cell ../benchmarks/baselines_epochs_summary.csv scheme=proposed-sat n_epochs=3 col=late_satisfaction }} / {{ cell ../benchmarks/baselines_epochs_summary.csv scheme=proposed-sat n_epochs=10 col=late_satisfaction }} | {{ cell ../benchmarks/baselines_epochs_summary.csv scheme=proposed-sat n_epochs=3 col=wall_time_s fmt=.0f }} / {{ cell ../benchmarks/baselines_epochs_summary.csv scheme=proposed-sat n_epochs=10 col=wall_time_s fmt=.0f }} |
  | proposed-shared | {{ ci @summary x=10 scheme=proposed-shared }} | {{ ci @summary x=3 scheme=proposed-shared }} | {{ ci ../benchmarks/baselines_epochs_paired.csv scheme=proposed-shared n_epochs=3 metric=mean_satisfaction col=difference fmt=+.3f }} | {{ cell ../benchmarks/baselines_epochs_summary.csv scheme=proposed-shared n_epochs=3 col=late_satisfaction }} / {{ cell ../benchmarks/baselines_epochs_summary.csv scheme=proposed-shared n_epochs=10 col=late_satisfaction }} | {{ cell ../benchmarks/baselines_epochs_summary.csv scheme=proposed-shared n_epochs=3 col=wall_time_s fmt=.0f }} / {{ cell ../benchmarks/baselines_epochs_summary.csv scheme=proposed-shared n_epochs=10 col=wall_time_s fmt=.0f }} |
  | pure-ppo | {{ ci @summary x=10 scheme=pure-ppo }} | {{ ci @summary x=3 scheme=pure-ppo }} | {{ ci ../benchmarks/baselines_epochs_paired.csv scheme=pure-ppo n_epochs=3 metric=mean_satisfaction col=difference fmt=+.3f }} | {{ cell ../benchmarks/baselines_epochs_summary.csv scheme=pure-ppo n_epochs=3 col=late_satisfaction }} / {{ cell ../benchmarks/baselines_epochs_summary.csv scheme=pure-ppo n_epochs=10 col=late_satisfaction }} | {{ cell ../benchmarks/baselines_epochs_summary.csv scheme=pure-ppo n_epochs=3 col=wall_time_s fmt=.0f }} / {{ cell ../benchmarks/baselines_epochs_summary.csv scheme=pure-ppo n_epochs=10 col=wall_time_s fmt=.0f }} |

  At these budgets 3 and 10 epochs are undecided for the paper's other PPO schemes, as
  they were for proposed at 200 K steps, with the training curves of both a little lower
  at 3 (the per-UAV proposed-shared most); pure-ppo learns nothing either way
  (pure-ppo-beams).
