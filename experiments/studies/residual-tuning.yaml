# Issue 10, item 3: what stops residual learning over heuristic-sat from improving on it.
# One change per point from the adopted residual-sat (lr 3e-5, motion and association
# corrections; x = 3 changes one thing from x = 2), 2 seeds, 300 K steps each (the budget
# of the pilots that chose lr 3e-5). x is only a label. Run:
#   uavsim sweep experiments/studies/residual-tuning.yaml --preset quick --results results/quick
label: "change to residual-sat"
title: "Tuning residual-sat: one change per point"
points:  # label: the point's name on the figure's x axis
  - {x: 0, label: "none (lr 3e-5)", set: {}}                                          # the adopted value
  - {x: 1, label: "lr 1e-4", set: {training.ppo.learning_rate: 1.0e-4}}
  - {x: 2, label: "lr 5e-4", set: {training.ppo.learning_rate: 5.0e-4}}               # SPEC's lr
  - {x: 3, label: "lr 5e-4, KL stop 0.02", set: {training.ppo.learning_rate: 5.0e-4, training.ppo.target_kl: 0.02}}
  - {x: 4, label: "association only", set: {training.residual.motion: 0.0}}           # no motion corrections
schemes: [residual-sat]
seeds: [0, 1]
presets:
  smoke: {points: [0, 4], seeds: [0]}
  quick: {set: {training.total_steps: 300000}}
