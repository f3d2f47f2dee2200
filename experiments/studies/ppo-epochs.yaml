# Would fewer PPO epochs buy throughput without learning less? model.md §8.7
# leaves the epochs open. `proposed` on its defaults (64 envs × 32 steps, minibatch 256,
# linear lr) at 10 (the default), 5, 3, 2 and 1 epochs per update, 3 training seeds each,
# at its plateau budget of the quick reproduction (1 M steps). The 10-epoch point is the
# committed results/quick/runs/proposed-s{0,1,2} retrained (same config, same numbers).
# Points 2 and 1 came later (after the approx KL of 0.17 per update at 3 epochs): a rerun
# keeps the finished points' runs and trains only the new ones.
# Run: uavsim sweep experiments/studies/ppo-epochs.yaml --preset quick --results results/benchmarks
# The learning curves and the figure: python studies/learning_curves.py --study ppo-epochs
# Throughput of each epoch count: python benchmarks/training_fps.py --scan-epochs 5 3 2 1
label: epochs per PPO update
title: "epochs per update at the same budget"
points:
  - {x: 10, label: "10 epochs (default)", set: {training.ppo.n_epochs: 10}}
  - {x: 5, label: "5 epochs", set: {training.ppo.n_epochs: 5}}
  - {x: 3, label: "3 epochs", set: {training.ppo.n_epochs: 3}}
  - {x: 2, label: "2 epochs", set: {training.ppo.n_epochs: 2}}
  - {x: 1, label: "1 epoch", set: {training.ppo.n_epochs: 1}}
schemes: [proposed]
seeds: [0, 1, 2]
presets:
  smoke: {points: [10, 3], seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 1000000}}
answer: |
  Paired against 10 epochs over the same seeds' evaluation episodes
  (`python studies/learning_curves.py --study ppo-epochs` writes the paired table, the
  training curves' summary and `results/benchmarks/ppo_epochs.png`):

  | epochs | satisfaction [95 %] | − 10 epochs [95 %] | boundary violations per episode, − 10 epochs | UAV failures per episode | last 20 % of training | approx KL (median) | explained variance (median) | wall time per run (s) |
  |---|---|---|---|---|---|---|---|---|
  | 10 (default) | {{ ci @summary x=10 scheme=proposed }} |  |  | {{ avg @csv x=10 col=uav_failures fmt=.1f }} | {{ cell ../benchmarks/ppo_epochs_summary.csv n_epochs=10 col=late_satisfaction }} | {{ median ../benchmarks/sweeps/ppo-epochs/proposed/x10-s*/diagnostics.csv col=approx_kl fmt=.2f }} | {{ median ../benchmarks/sweeps/ppo-epochs/proposed/x10-s*/diagnostics.csv col=explained_variance fmt=.2f }} | {{ cell ../benchmarks/ppo_epochs_summary.csv n_epochs=10 col=wall_time_s fmt=.0f }} |
  | 5 | {{ ci @summary x=5 scheme=proposed }} | {{ ci ../benchmarks/ppo_epochs_paired.csv n_epochs=5 metric=mean_satisfaction col=difference fmt=+.3f }} | {{ ci ../benchmarks/ppo_epochs_paired.csv n_epochs=5 metric=viol_boundary col=difference fmt=+.1f }} | {{ avg @csv x=5 col=uav_failures fmt=.1f }} | {{ cell ../benchmarks/ppo_epochs_summary.csv n_epochs=5 col=late_satisfaction }} | {{ median ../benchmarks/sweeps/ppo-epochs/proposed/x5-s*/diagnostics.csv col=approx_kl fmt=.2f }} | {{ median ../benchmarks/sweeps/ppo-epochs/proposed/x5-s*/diagnostics.csv col=explained_variance fmt=.2f }} | {{ cell ../benchmarks/ppo_epochs_summary.csv n_epochs=5 col=wall_time_s fmt=.0f }} |
  | 3 | {{ ci @summary x=3 scheme=proposed }} | {{ ci ../benchmarks/ppo_epochs_paired.csv n_epochs=3 metric=mean_satisfaction col=difference fmt=+.3f }} | {{ ci ../benchmarks/ppo_epochs_paired.csv n_epochs=3 metric=viol_boundary col=difference fmt=+.1f }} | {{ avg @csv x=3 col=uav_failures fmt=.1f }} | {{ cell ../benchmarks/ppo_epochs_summary.csv n_epochs=3 col=late_satisfaction }} | {{ median ../benchmarks/sweeps/ppo-epochs/proposed/x3-s*/diagnostics.csv col=approx_kl fmt=.2f }} | {{ median ../benchmarks/sweeps/ppo-epochs/proposed/x3-s*/diagnostics.csv col=explained_variance fmt=.2f }} | {{ cell ../benchmarks/ppo_epochs_summary.csv n_epochs=3 col=wall_time_s fmt=.0f }} |
  | 2 | {{ ci @summary x=2 scheme=proposed }} | {{ ci ../benchmarks/ppo_epochs_paired.csv n_epochs=2 metric=mean_satisfaction col=difference fmt=+.3f }} | {{ ci ../benchmarks/ppo_epochs_paired.csv n_epochs=2 metric=viol_boundary col=difference fmt=+.1f }} | {{ avg @csv x=2 col=uav_failures fmt=.1f }} | {{ cell ../benchmarks/ppo_epochs_summary.csv n_epochs=2 col=late_satisfaction }} | {{ median ../benchmarks/sweeps/ppo-epochs/proposed/x2-s*/diagnostics.csv col=approx_kl fmt=.2f }} | {{ median ../benchmarks/sweeps/ppo-epochs/proposed/x2-s*/diagnostics.csv col=explained_variance fmt=.2f }} | {{ cell ../benchmarks/ppo_epochs_summary.csv n_epochs=2 col=wall_time_s fmt=.0f }} |
  | 1 | {{ ci @summary x=1 scheme=proposed }} | {{ ci ../benchmarks/ppo_epochs_paired.csv n_epochs=1 metric=mean_satisfaction col=difference fmt=+.3f }} | {{ ci ../benchmarks/ppo_epochs_paired.csv n_epochs=1 metric=viol_boundary col=difference fmt=+.1f }} | {{ avg @csv x=1 col=uav_failures fmt=.1f }} | {{ cell ../benchmarks/ppo_epochs_summary.csv n_epochs=1 col=late_satisfaction }} | {{ median ../benchmarks/sweeps/ppo-epochs/proposed/x1-s*/diagnostics.csv col=approx_kl fmt=.2f }} | {{ median ../benchmarks/sweeps/ppo-epochs/proposed/x1-s*/diagnostics.csv col=explained_variance fmt=.2f }} | {{ cell ../benchmarks/ppo_epochs_summary.csv n_epochs=1 col=wall_time_s fmt=.0f }} |

  Down to 3 epochs, fewer epochs learn more per env step, as the overshoot that ppo-tuning
  found predicts, and have not plateaued at 1 M steps; below 3 the trend turns: the
  critic's fit suffers (explained variance) and the simulator dominates the step, so they
  save little wall time. Every UAV still fails at every point. 3 epochs is the
  recommendation for proposed; ppo-epochs-validation re-checks it on validation episodes
  for protocol v2, and ppo-epochs-plateau, -4m, -8m and -16m follow it to longer budgets.
  The 10-epoch point is the committed `results/quick/runs/proposed-s*` retrained, byte
  for byte.
