# PPO rollout shape for throughput, at the same env-step budget.
# `proposed`, the old default (8 envs × 256 steps) against 64 envs × 32 steps (the same
# 2,048-step rollout, 10 epochs, minibatch 256), 3 training seeds, 200 K steps each.
# Run: uavsim sweep experiments/studies/rollout-shape.yaml --preset quick --results results/benchmarks
# The learning curves and the figure: python studies/learning_curves.py --study rollout-shape
label: envs per rollout
title: "rollout shape at the same budget"
points:
  - {x: 8, label: "old: 8 envs × 256 steps", set: {training.n_envs: 8, training.ppo.n_steps: 256}}
  - {x: 64, label: "new: 64 envs × 32 steps", set: {training.n_envs: 64, training.ppo.n_steps: 32}}
schemes: [proposed]
seeds: [0, 1, 2]
# the lr schedule of its time (constant; linear is the default since the tuning study)
set: {training.ppo.lr_schedule: constant}
presets:
  smoke: {seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 200000}}
