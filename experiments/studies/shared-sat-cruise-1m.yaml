# After shared-sat-cruise (docs/model.md §6): with the cruise at V* no UAV of shared-sat
# fails and its curve is still rising at 500 K steps. The same scheme and action to 1 M
# steps (issue 10 allows 2 M), 3 seeds; compared with the heuristic over the same
# evaluation episodes by studies/energy_gap.py. Run:
#   uavsim sweep experiments/studies/shared-sat-cruise-1m.yaml --preset quick --results results/benchmarks --workers 2
# The learning curves and the figure: python studies/learning_curves.py --study shared-sat-cruise-1m
label: "motion action (2 = cruise at V*), to 1 M steps"
title: "shared-sat with the cruise at V*, to 1 M steps"
points:
  - {x: 2, label: "cruise at V*, to 1 M steps", set: {action.motion_mode: cruise, action.cruise_speed_range: 0}}
schemes: [shared-sat]
seeds: [0, 1, 2]
presets:
  smoke: {seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 1000000}}
