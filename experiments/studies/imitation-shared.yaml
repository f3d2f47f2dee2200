# imitation-sat cloned heuristic-sat into the specification's flat [256, 128] actor and scored 0.682
# against the expert's 0.957 (imitation-warmstart). Does the per-UAV actor shared by
# every UAV (training.ppo.policy: per-uav, with the UAV index; shared-sat's actor) clone
# it better, and the cruise action (action.motion_mode: cruise, speed within ±50 % of V*)
# on top of it, and does PPO fine-tuning from that clone keep or improve it? One change
# per point: x = 0 the per-UAV clone, x = 1 the same with cruise actions, x = 2 that
# clone fine-tuned (100 K critic + 100 K PPO steps). 3 seeds, validation episodes, beside
# heuristic-sat (the expert). Run:
#   uavsim sweep experiments/studies/imitation-shared.yaml --preset quick --results results/quick
title: "imitation-sat with the per-UAV actor and cruise actions"
label: "imitation-sat variant"
split: validation
points:
  - {x: 0, label: "per-UAV clone", set: {training.ppo.policy: per-uav, training.total_steps: 2048}}
  - {x: 1, label: "per-UAV clone, cruise actions", set: {training.ppo.policy: per-uav, action.motion_mode: cruise, training.total_steps: 2048}}
  - {x: 2, label: "per-UAV clone, cruise actions, fine-tuned", set: {training.ppo.policy: per-uav, action.motion_mode: cruise}}
schemes: [imitation-sat, heuristic-sat]
seeds: [0, 1, 2]
presets:
  smoke:
    points: [2]
    seeds: [0]
    set: {training.imitation.rounds: 2, training.imitation.episodes: 2, training.n_envs: 2, training.ppo.n_steps: 40}
  quick:
    set: {training.total_steps: 200000}
    scheme_seeds: {heuristic-sat: [0]}
answer: |
  The per-UAV actor clones the planner almost exactly, but not above it. The per-UAV
  clone scores {{ ci @summary x=0 scheme=imitation-sat }} against heuristic-sat's
  {{ ci @summary x=0 scheme=heuristic-sat }} on the same validation episodes, paired
  {{ ci @paired x=0 scheme=imitation-sat reference=heuristic-sat }}, where the specification's flat
  actor cloned it to {{ ci sweeps/imitation-warmstart.validation.summary.csv x=0 scheme=imitation-sat }}
  (imitation-warmstart). It is not yet the planner's equal in safety: a UAV fails in some
  episodes ({{ avg @csv x=0 scheme=imitation-sat col=uav_failures fmt=.2f }} failures per
  episode, the planner none) and it has {{ avg @csv x=0 scheme=imitation-sat col=viol_boundary fmt=.2f }}
  boundary and {{ avg @csv x=0 scheme=imitation-sat col=viol_obstacle fmt=.2f }} obstacle
  violations per episode.

  Cruise actions change the clone by
  {{ ci @points x=1 scheme=imitation-sat metric=mean_satisfaction }} (paired against
  heuristic-sat flying the same cruise action:
  {{ ci @paired x=1 scheme=imitation-sat reference=heuristic-sat }}), with fewer failures
  ({{ ci @points x=1 scheme=imitation-sat metric=uav_failures fmt=+.2f }}) and more
  violations ({{ ci @points x=1 scheme=imitation-sat metric=violations fmt=+.2f }}).
  Fine-tuning the cruise clone by PPO (100 K critic and 100 K PPO steps) ends at
  {{ ci @summary x=2 scheme=imitation-sat }} ({{ ci @points x=2 scheme=imitation-sat metric=mean_satisfaction }}
  against the per-UAV clone; its third seed was stopped for time): with two seeds, PPO from
  the clone looks to drift down, as residual-tuning's did, even with the critic trained
  first.

  The best neural policy without a planner at run time is therefore the per-UAV clone
  with acceleration actions and no fine-tuning. It does not meet the goal of a paired
  interval above heuristic-sat: imitation reproduces the expert, and nothing here adds
  to it.
