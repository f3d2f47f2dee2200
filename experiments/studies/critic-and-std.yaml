# The PPO review's second and fourth findings, on validation episodes with 3 seeds: the
# critic shares each update's epochs with the actor (its explained variance swings with
# the rollout window), and evaluation plays a mean action that never met its own energy
# use in training (sampling scores better and flies faster). One change per point
# against proposed's defaults (point 0), 200 K steps each: point 1 gives the critic 20
# epochs per update against the actor's 10 (training.ppo.value_epochs: 10 value-only
# epochs after the joint ones), point 2 schedules the acceleration entries' std from
# 0.37 down to 0.05 over the run instead of learning it (training.ppo.motion_std_final),
# so that late in training the mean action is what flies. Point 0 is
# association-frozen's point 0 (the same config and seeds). Run:
#   uavsim sweep experiments/studies/critic-and-std.yaml --preset quick --results results/quick
title: "proposed with more critic epochs, and with a scheduled motion std"
label: "change to PPO"
split: validation
points:
  - {x: 0, label: "none (proposed)", set: {}}
  - {x: 1, label: "20 critic epochs per update", set: {training.ppo.value_epochs: 20}}
  - {x: 2, label: "motion std 0.37 → 0.05", set: {training.ppo.motion_std_final: 0.05}}
schemes: [proposed]
seeds: [0, 1, 2]
presets:
  smoke: {seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 200000}}
