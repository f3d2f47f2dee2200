# imitation-sat cloned heuristic-sat into SPEC's flat [256, 128] actor and scored 0.682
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
