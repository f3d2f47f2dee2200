# After shared-sat-cruise (docs/model.md §6): with the cruise at V* no UAV of shared-sat
# fails and its curve is still rising at 500 K steps. The same scheme and action to 1 M
# steps, 3 seeds; compared with the heuristic over the same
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
answer: |
  To 1 M steps shared-sat with the cruise at V* scores {{ ci @summary x=2 scheme=shared-sat }}
  (seeds {{ min @csv col=mean_satisfaction }} to {{ max @csv col=mean_satisfaction }}); at
  most {{ max @csv col=uav_failures fmt=.1f }} UAV failures per episode, and at most
  {{ max @csv col=viol_boundary fmt=.2f }} boundary, {{ max @csv col=viol_obstacle fmt=.2f }}
  obstacle and {{ max @csv col=viol_collision fmt=.2f }} collision violations per episode
  (per seed). The last 20 % of training average
  {{ cell ../benchmarks/shared_sat_cruise_1m_summary.csv motion_mode=2 col=late_satisfaction }}. It is the best
  purely neural policy before the imitation studies, still below heuristic
  ({{ cell evaluation.csv scheme=heuristic col=mean_satisfaction }} on the default scenario)
  and far below heuristic-sat ({{ cell evaluation.csv scheme=heuristic-sat col=mean_satisfaction }}),
  whose zf-sat beams it shares.
