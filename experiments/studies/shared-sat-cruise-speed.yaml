# After shared-sat-cruise (docs/model.md §6): held at V*, shared-sat's UAVs all
# last but cannot hover near their UDs (a positioning gap of 0.046 to heuristic), while
# with velocity commands they hover and fail. Does a free speed within ±50 % of V*
# (`action.cruise_speed_range: 0.5`, the cruise default) get both? One change against the
# study's x = 2 point, 3 seeds × 500 K steps (seed 0 first, as a pilot). Run:
#   uavsim sweep experiments/studies/shared-sat-cruise-speed.yaml --preset quick --results results/benchmarks
label: "motion action (1 = cruise, speed V* ± 50 %)"
points:
  - {x: 1, set: {action.motion_mode: cruise, action.cruise_speed_range: 0.5}}
schemes: [shared-sat]
seeds: [0, 1, 2]
presets:
  smoke: {set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 500000}}
answer: |
  With the speed free within ±50 % of V* no UAV fails either (at most
  {{ max @csv col=uav_failures fmt=.1f }} per episode; unlike proposed, the per-UAV actor does not
  slow down into failures), but it is no better than at V* (shared-sat-cruise):
  {{ ci @summary x=1 scheme=shared-sat }} (seeds {{ min @csv col=mean_satisfaction }} to
  {{ max @csv col=mean_satisfaction }}), with up to {{ max @csv col=viol_collision fmt=.1f }}
  collision violations per episode on one seed.
