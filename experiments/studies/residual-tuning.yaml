# What stops residual learning over heuristic-sat from improving on it.
# One change per point from the adopted residual-sat (lr 3e-5, motion and association
# corrections; x = 3 changes one thing from x = 2), 2 seeds, 300 K steps each (the budget
# of the pilots that chose lr 3e-5). x is only a label. Run:
#   uavsim sweep experiments/studies/residual-tuning.yaml --preset quick --results results/quick
label: "change to residual-sat"
title: "Tuning residual-sat: one change per point"
points:  # label: the point's name on the figure's x axis
  - {x: 0, label: "none (lr 3e-5)", set: {}}                                          # the adopted value
  - {x: 1, label: "lr 1e-4", set: {training.ppo.learning_rate: 1.0e-4}}
  - {x: 2, label: "lr 5e-4", set: {training.ppo.learning_rate: 5.0e-4}}               # the specification's lr
  - {x: 3, label: "lr 5e-4, KL stop 0.02", set: {training.ppo.learning_rate: 5.0e-4, training.ppo.target_kl: 0.02}}
  - {x: 4, label: "association only", set: {training.residual.motion: 0.0}}           # no motion corrections
schemes: [residual-sat]
seeds: [0, 1]
presets:
  smoke: {points: [0, 4], seeds: [0]}
  quick: {set: {training.total_steps: 300000}}
answer: |
  No setting improves on the base controller: small steps keep residual-sat where
  heuristic-sat is ({{ cell evaluation.csv scheme=heuristic-sat col=mean_satisfaction }}
  on the default scenario's test episodes), large ones drift below it.

  | change to residual-sat | satisfaction (2 seeds) | approx KL per update (median) | training curve (mean) |
  |---|---|---|---|
  | none (lr 3e-5) | {{ cell @summary x=0 scheme=residual-sat col=mean }} | {{ median sweeps/residual-tuning/residual-sat/x0-s*/diagnostics.csv col=approx_kl fmt=.3f }} | {{ avg sweeps/residual-tuning/residual-sat/x0-s*/curve.csv col=mean_satisfaction }} |
  | lr 1e-4 | {{ cell @summary x=1 scheme=residual-sat col=mean }} | {{ median sweeps/residual-tuning/residual-sat/x1-s*/diagnostics.csv col=approx_kl fmt=.3f }} | {{ avg sweeps/residual-tuning/residual-sat/x1-s*/curve.csv col=mean_satisfaction }} |
  | lr 5e-4 (the specification's) | {{ cell @summary x=2 scheme=residual-sat col=mean }} | {{ median sweeps/residual-tuning/residual-sat/x2-s*/diagnostics.csv col=approx_kl fmt=.3f }} | {{ avg sweeps/residual-tuning/residual-sat/x2-s*/curve.csv col=mean_satisfaction }} |
  | lr 5e-4, KL stop 0.02 | {{ cell @summary x=3 scheme=residual-sat col=mean }} | {{ median sweeps/residual-tuning/residual-sat/x3-s*/diagnostics.csv col=approx_kl fmt=.3f }} | {{ avg sweeps/residual-tuning/residual-sat/x3-s*/curve.csv col=mean_satisfaction }} |
  | association corrections only | {{ cell @summary x=4 scheme=residual-sat col=mean }} | {{ median sweeps/residual-tuning/residual-sat/x4-s*/diagnostics.csv col=approx_kl fmt=.3f }} | {{ avg sweeps/residual-tuning/residual-sat/x4-s*/curve.csv col=mean_satisfaction }} |

  The training curves sit below the evaluations, which is the cost of the exploration
  noise around a mean that stays near the zero correction. A residual policy has to find
  corrections worth a few thousandths of satisfaction from a reward whose per-slot noise
  (fading, urgency changes) is far larger. Violations per episode stay at most
  {{ max @csv col=viol_boundary fmt=.2f }} (boundary) and
  {{ max @csv col=viol_obstacle fmt=.2f }} (obstacle), failures at most
  {{ max @csv col=uav_failures fmt=.0f }}. The base lr of 3e-5 is kept.
