# Issue 10, item 3: does plan-search's gain over heuristic-sat hold on other layouts, or
# only on the default one? Five fixed layouts (users.layout_seed; 2018 is the default
# scenario's), heuristic-sat and plan-search trained per layout (2 seeds × 1 M steps),
# paired over the same 20 evaluation episodes in NAME.paired.csv. x is the layout seed.
# Run: uavsim sweep experiments/studies/plan-search-layouts.yaml --preset quick
label: "layout seed (users.layout_seed)"
key: users.layout_seed
values: [2018, 1, 2, 3, 4]
schemes: [heuristic-sat, plan-search]
seeds: [0, 1]
presets:
  smoke: {values: [2018, 1], seeds: [0]}
  quick: {set: {training.total_steps: 1024000}, scheme_seeds: {heuristic-sat: [0]}}
