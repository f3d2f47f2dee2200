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
answer: |
  One ratio for every quick run: 0.05 gradient updates per env step, the sweeps' ratio,
  is no worse than 0.25 for ddpg on validation episodes and costs a fraction of it, so
  protocol v2 trains ddpg at 0.05 on the default scenario too. On the same validation
  episodes, 3 seeds at 200 K steps:

  | point | satisfaction [95 %] | − 0.05 [95 %] | violations per episode, − 0.05 [95 %] | UAV failures per episode | slowest run's training (s) |
  |---|---|---|---|---|---|
  | 0.05 | {{ ci @summary x=0.05 scheme=ddpg }} | | | {{ avg @csv x=0.05 col=uav_failures fmt=.1f }} | {{ max sweeps/ddpg-utd-validation/ddpg/x0.05-s*/curve.csv col=wall_time_s fmt=.0f }} |
  | 0.25 | {{ ci @summary x=0.25 scheme=ddpg }} | {{ ci @points x=0.25 scheme=ddpg metric=mean_satisfaction }} | {{ ci @points x=0.25 scheme=ddpg metric=violations fmt=+.1f }} | {{ avg @csv x=0.25 col=uav_failures fmt=.1f }} | {{ max sweeps/ddpg-utd-validation/ddpg/x0.25-s*/curve.csv col=wall_time_s fmt=.0f }} |

  The interval of the difference covers 0 in satisfaction and in violations, so neither
  ratio is shown to learn more; 0.25's mean is the lower one, and it costs five times the
  gradient updates. The choice is therefore 0.05, for cost, with nothing
  measured against it. Neither ratio keeps a UAV alive.
