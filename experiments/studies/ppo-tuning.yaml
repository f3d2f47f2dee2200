# Issue 10, item 2: the paper's `proposed` given its best chance within SPEC §7. One change
# per point to what §7 leaves open (the flat [256, 128] MLP, the action, ZF water-filling,
# lr 5e-4, γ, minibatch 256, GAE and clip stay), 64 envs × 32 steps, 2 seeds, 200 K steps.
# x is only a label. Diagnostics (approx KL, clip fraction, explained variance) are in each
# run's diagnostics.csv. Run:
#   uavsim sweep experiments/studies/ppo-tuning.yaml --preset quick --results results/quick
label: "change to proposed"
title: "PPO tuning of proposed: one change per point"
points:  # label: the point's name on the figure's x axis
  - {x: 0, label: "none", set: {}}                                          # 10 epochs, no KL stop
  - {x: 1, label: "KL stop 0.05", set: {training.ppo.target_kl: 0.05}}     # stop an update's epochs past KL 0.05
  - {x: 2, label: "KL stop 0.015", set: {training.ppo.target_kl: 0.015}}   # … past KL 0.015
  - {x: 3, label: "3 epochs", set: {training.ppo.n_epochs: 3}}             # 3 epochs per update
  - {x: 4, label: "initial std 0.61", set: {training.ppo.log_std_init: -0.5}}  # instead of 0.37
  - {x: 5, label: "linear lr", set: {training.ppo.lr_schedule: linear}}    # lr 5e-4 decaying linearly to 0
  - {x: 6, label: "entropy bonus", set: {training.ppo.ent_coef: 0.01}}     # entropy coefficient 0.01
  # round 2, on top of the best of round 1 (x = 5): fewer epochs, for throughput
  - {x: 7, label: "linear lr, 3 epochs", set: {training.ppo.lr_schedule: linear, training.ppo.n_epochs: 3}}
schemes: [proposed]
seeds: [0, 1]
# the study's reference is the lr schedule of its time (constant); x = 5 chose linear, now the default
set: {training.n_envs: 64, training.ppo.n_steps: 32, training.ppo.lr_schedule: constant}
presets:
  smoke: {points: [0, 1], seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 200000}}
