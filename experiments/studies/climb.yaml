# Climb power as an option. The default scenario with energy.climb none
# (the paper's horizontal model fed the 3-D speed) against linear (+ W·max(v_z, 0),
# W = 20 N): the heuristic, its zf-sat variant and the learned residual-sat, 1 seed, and
# the best learned scheme, plan-search, 3 seeds searched as in the paper sweeps (8 × 8).
# Run: uavsim sweep experiments/studies/climb.yaml --preset quick  → results/quick/sweeps/climb.csv
label: "energy.climb (0 = none, 1 = linear)"
points:
  - {x: 0, set: {energy.climb: none}}
  - {x: 1, set: {energy.climb: linear}}
schemes: [heuristic, heuristic-sat, residual-sat, plan-search]
seeds: [0]
presets:
  smoke: {schemes: [heuristic]}
  quick:
    set: {training.total_steps: 150000}
    scheme_seeds: {plan-search: [0, 1, 2]}
    scheme_set: {plan-search: {training.plan_search.popsize: 8, training.plan_search.episodes: 8}}
