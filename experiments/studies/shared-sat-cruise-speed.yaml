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
