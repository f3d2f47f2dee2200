# The PPO review's third finding, on validation episodes with 3 seeds: a UAV's failure is
# felt only late, as the satisfaction its UDs lose afterwards, and a UAV that dies near a
# face of the box even gains shaping reward (its term of the boundary potential drops to
# 0). One change per point against proposed's defaults (point 0), 200 K steps each:
# point 1 charges reward.failure_cost 5 per UAV in the slot it fails (about the
# satisfaction reward its third of the UDs would earn over the last 25 slots, the
# horizon at which proposed's UAVs fail), point 2 keeps a failed UAV's term in the
# potential (reward.shaping_dead: keep), so that dying never pays. Point 0 is
# association-frozen's point 0 (the same config and seeds). Run:
#   uavsim sweep experiments/studies/failure-penalty.yaml --preset quick --results results/quick
title: "proposed with a failure penalty, and with dying no longer paid by the shaping"
label: "reward on a UAV failure"
split: validation
points:
  - {x: 0, label: "none (proposed)", set: {}}
  - {x: 1, label: "failure cost 5 per UAV", set: {reward.failure_cost: 5}}
  - {x: 2, label: "a failed UAV keeps its potential", set: {reward.shaping_dead: keep}}
schemes: [proposed]
seeds: [0, 1, 2]
presets:
  smoke: {seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 200000}}
