# Re-check on validation episodes of plan-search's sweep budget: the quick sweeps fit it
# with 8 candidates × 8 episodes per generation over 150 K steps (x = 0), chosen by a
# pilot on the test episodes for being as good as the default scenario's 16 × 16 over
# 1,024,000 steps (x = 1), 3 seeds each, beside heuristic-sat. Run:
#   uavsim sweep experiments/studies/plan-search-budget-validation.yaml --preset quick --results results/quick
title: "Re-check on validation episodes: plan-search's sweep budget"
label: "plan-search budget"
split: validation
points:
  - {x: 0, label: "8 × 8, 150 K (sweeps)", set: {training.total_steps: 150000, training.plan_search.popsize: 8, training.plan_search.episodes: 8}}
  - {x: 1, label: "16 × 16, 1 M (default)", set: {training.total_steps: 1024000}}
schemes: [plan-search, heuristic-sat]
seeds: [0, 1, 2]
presets:
  quick: {scheme_seeds: {heuristic-sat: [0]}}
