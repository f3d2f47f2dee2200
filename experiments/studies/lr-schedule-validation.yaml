# Re-check on validation episodes of the ppo-tuning study's adopted change: the linear
# learning-rate schedule (x = 1) against the constant lr 5e-4 of its time (x = 0), for
# proposed at the study's own shape (64 envs × 32 steps, 10 epochs, 200 K steps), now
# with 3 seeds. The tuning study read its decision from the test episodes. Run:
#   uavsim sweep experiments/studies/lr-schedule-validation.yaml --preset quick --results results/quick
title: "Re-check on validation episodes: constant against linear learning rate (proposed)"
label: "learning-rate schedule"
split: validation
points:
  - {x: 0, label: "constant 5e-4", set: {training.ppo.lr_schedule: constant}}
  - {x: 1, label: "linear 5e-4 → 0", set: {training.ppo.lr_schedule: linear}}
schemes: [proposed]
seeds: [0, 1, 2]
set: {training.n_envs: 64, training.ppo.n_steps: 32}
presets:
  smoke: {seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 200000}}
