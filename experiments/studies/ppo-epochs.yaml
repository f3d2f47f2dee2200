# Issue 9, item 4: would fewer PPO epochs buy throughput without learning less? SPEC §7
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
