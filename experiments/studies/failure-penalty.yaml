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
answer: |
  A pilot with one seed (the other two were stopped for time; the command above finishes
  them): neither change moves anything in this seed. Against proposed's defaults, the failure cost
  changes satisfaction by {{ ci @points x=1 scheme=proposed metric=mean_satisfaction }}
  and keeping a failed UAV's potential by
  {{ ci @points x=2 scheme=proposed metric=mean_satisfaction }}. Every UAV still fails
  at every point ({{ avg @csv x=0 col=uav_failures fmt=.0f }},
  {{ avg @csv x=1 col=uav_failures fmt=.0f }} and {{ avg @csv x=2 col=uav_failures fmt=.0f }}
  per episode), the first near slot {{ avg @csv x=0 col=first_failure_slot fmt=.0f }},
  {{ avg @csv x=1 col=first_failure_slot fmt=.0f }} and
  {{ avg @csv x=2 col=first_failure_slot fmt=.0f }}. A cost charged at the failure slot
  arrives as late as the satisfaction the failure loses, so it adds no earlier signal;
  what is missing at 200 K steps is a policy that flies the sustainable cruise at all,
  which a penalty at the failure slot does not teach (energy-shaping and cruise-actions
  studied the earlier signal and the action). Neither option is adopted.
