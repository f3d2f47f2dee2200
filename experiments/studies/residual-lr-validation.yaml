# Re-check on validation episodes of residual-sat's learning rate (3e-5, chosen by
# pilots and the residual-tuning study on the test episodes) against 1e-4 and the specification's
# 5e-4, at the study's budget (300 K steps), 3 seeds, beside heuristic-sat (its base).
# Run:
#   uavsim sweep experiments/studies/residual-lr-validation.yaml --preset quick --results results/quick
title: "Re-check on validation episodes: residual-sat's learning rate"
label: "residual-sat learning rate"
split: validation
points:
  - {x: 0, label: "3e-5 (adopted)", set: {}}
  - {x: 1, label: "1e-4", set: {training.ppo.learning_rate: 1.0e-4}}
  - {x: 2, label: "5e-4 (the specification's)", set: {training.ppo.learning_rate: 5.0e-4}}
schemes: [residual-sat, heuristic-sat]
seeds: [0, 1, 2]
presets:
  smoke: {points: [0], seeds: [0]}
  quick:
    set: {training.total_steps: 300000}
    scheme_seeds: {heuristic-sat: [0]}
