# After cruise-actions (docs/model.md §6): `shared-sat`, the best purely learned scheme,
# stays 0.10 below `heuristic` with every UAV failing near slot 156. Does it last, and
# beat the heuristic, when its motion action is the cruise at the energy-optimal speed V*
# (`action.motion_mode: cruise`, speed fixed at V*: turns and climbs only), with which a
# UAV cannot empty its battery? One change (the motion action; shared-sat's own is a
# velocity command), 3 seeds × 500 K steps, shared-sat's quick budget. The x = 0 point is
# the committed quick run of shared-sat (results/quick/runs/shared-sat-sN, the same
# config), copied into the study instead of retrained:
#   for s in 0 1 2; do mkdir -p results/benchmarks/sweeps/shared-sat-cruise/shared-sat/x0-s$s && cp -a results/quick/runs/shared-sat-s$s/. results/benchmarks/sweeps/shared-sat-cruise/shared-sat/x0-s$s/; done
# Run: uavsim sweep experiments/studies/shared-sat-cruise.yaml --preset quick --results results/benchmarks --workers 2
# The learning curves and the figure: python studies/learning_curves.py --study shared-sat-cruise
label: "motion action (0 = velocity command, 2 = cruise at V*)"
title: "shared-sat's motion action"
points:
  - {x: 0, label: "velocity command (shared-sat)", set: {}}
  - {x: 2, label: "cruise at V*", set: {action.motion_mode: cruise, action.cruise_speed_range: 0}}
schemes: [shared-sat]
seeds: [0, 1, 2]
presets:
  smoke: {seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 500000}}
answer: |
  The cruise at V* does help shared-sat, the per-UAV actor. Paired over the same seeds'
  evaluation episodes (`python studies/learning_curves.py --study shared-sat-cruise`):
  {{ ci @summary x=2 scheme=shared-sat }} against {{ ci @summary x=0 scheme=shared-sat }}
  with velocity commands, {{ ci ../benchmarks/shared_sat_cruise_paired.csv motion_mode=2 metric=mean_satisfaction col=difference fmt=+.3f }}; UAV failures
  per episode change by {{ ci ../benchmarks/shared_sat_cruise_paired.csv motion_mode=2 metric=uav_failures col=difference fmt=+.1f }} (none is left) and
  boundary violations by {{ ci ../benchmarks/shared_sat_cruise_paired.csv motion_mode=2 metric=viol_boundary col=difference fmt=+.2f }}.
  `python studies/energy_gap.py` splits each policy's gap to heuristic into positioning
  and energy (`results/benchmarks/energy_gap_split.csv`): the cruise removes the energy
  part, and a positioning part is left. Its deterministic evaluation, not its training
  episodes, counts here: the last 20 % of training average
  {{ cell ../benchmarks/shared_sat_cruise_summary.csv motion_mode=0 col=late_satisfaction }} with velocity
  commands (stochastic actions) and {{ cell ../benchmarks/shared_sat_cruise_summary.csv motion_mode=2 col=late_satisfaction }}
  with the cruise. The x = 0 point is the committed quick runs, copied in.
