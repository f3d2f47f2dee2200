# Re-check on validation episodes of the ppo-epochs study (read from test episodes before
# the split existed): proposed at 10 epochs (its default) against 3 epochs, 3 seeds at its
# quick plateau budget of 1 M steps. One change (training.ppo.n_epochs). Decides the
# epoch count of proposed (and the schemes built on its learner) in protocol v2. Run:
#   uavsim sweep experiments/studies/ppo-epochs-validation.yaml --preset quick --results results/quick
title: "Re-check on validation episodes: 10 against 3 PPO epochs (proposed, 1 M steps)"
label: "epochs per PPO update"
split: validation
points:
  - {x: 10, label: "10 epochs (default)", set: {training.ppo.n_epochs: 10}}
  - {x: 3, label: "3 epochs", set: {training.ppo.n_epochs: 3}}
schemes: [proposed]
seeds: [0, 1, 2]
presets:
  smoke: {seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 1000000}}
answer: |
  3 epochs per update are no worse than 10 for proposed on validation episodes, with
  fewer violations, in about half the training time; protocol v2 adopts them as
  proposed's default. On the same validation episodes, 3 seeds at 1 M steps:

  | point | satisfaction [95 %] | − 10 epochs [95 %] | violations per episode, − 10 epochs [95 %] | UAV failures per episode | slowest run's training (s) |
  |---|---|---|---|---|---|
  | 10 epochs | {{ ci @summary x=10 scheme=proposed }} | | | {{ avg @csv x=10 col=uav_failures fmt=.1f }} | {{ max sweeps/ppo-epochs-validation/proposed/x10-s*/curve.csv col=wall_time_s fmt=.0f }} |
  | 3 epochs | {{ ci @summary x=3 scheme=proposed }} | {{ ci @points x=3 scheme=proposed metric=mean_satisfaction }} | {{ ci @points x=3 scheme=proposed metric=violations fmt=+.1f }} | {{ avg @csv x=3 col=uav_failures fmt=.1f }} | {{ max sweeps/ppo-epochs-validation/proposed/x3-s*/curve.csv col=wall_time_s fmt=.0f }} |

  The gain in satisfaction that ppo-epochs read from the test episodes is not confirmed
  here (the interval covers 0), but nothing speaks for 10 epochs: the violations fall,
  every UAV still fails under either (the battery problem of docs/model.md §6 is not an
  epoch count), and each update costs less. The decision follows the rule of
  lr-schedule-validation: no worse in satisfaction, better in violations. The other PPO
  schemes keep 10 epochs (baselines-epochs, residual-epochs and shared-sat-epochs found
  no gain for them).
