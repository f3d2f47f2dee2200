# Diagnosis (beyond the paper): why trained `proposed` keeps ~140 boundary violations
# per episode. One change to the default setting per point, everything else as is;
# x is only a label. Run: uavsim sweep experiments/studies/ppo-violations.yaml --preset quick
# → results/quick/sweeps/ppo-violations.csv (viol_boundary, viol_obstacle per episode).
label: "change to proposed"
title: "Where proposed's violations come from: one change per point"
points:  # label: the point's name on the figure's x axis
  - {x: 0, label: "none", set: {}}                                           # the default
  - {x: 1, label: "no association dims", set: {action.association: gain}}   # 9-dim action
  - {x: 2, label: "4× scenarios per rollout", set: {training.n_envs: 32, training.ppo.n_steps: 64}}
  - {x: 3, label: "exploration std 0.14", set: {training.ppo.log_std_init: -2.0}}  # instead of 0.37
  - {x: 4, label: "one UAV", set: {scene.n_uavs: 1}}                         # no cross-UAV credit
  - {x: 5, label: "no boundary shaping", set: {reward.shaping: 0.0}}         # without the boundary shaping
  - {x: 6, label: "one actor for all UAVs", set: {training.ppo.policy: per-uav, training.ppo.per_uav_ids: false}}
  - {x: 7, label: "one actor + UAV index", set: {training.ppo.policy: per-uav}}  # UAV index as an input
schemes: [proposed]
seeds: [0]
presets:
  smoke: {points: [0, 7]}
answer: |
  One seed at the quick preset's 100 K steps, 20 evaluation episodes per point:

  | change to proposed | satisfaction | boundary / obstacle / collision violations per episode |
  |---|---|---|
  | none (the default) | {{ cell @summary x=0 scheme=proposed col=mean }} | {{ cell @csv x=0 col=viol_boundary fmt=.1f }} / {{ cell @csv x=0 col=viol_obstacle fmt=.1f }} / {{ cell @csv x=0 col=viol_collision fmt=.1f }} |
  | no association dimensions | {{ cell @summary x=1 scheme=proposed col=mean }} | {{ cell @csv x=1 col=viol_boundary fmt=.1f }} / {{ cell @csv x=1 col=viol_obstacle fmt=.1f }} / {{ cell @csv x=1 col=viol_collision fmt=.1f }} |
  | 32 envs × 64 steps | {{ cell @summary x=2 scheme=proposed col=mean }} | {{ cell @csv x=2 col=viol_boundary fmt=.1f }} / {{ cell @csv x=2 col=viol_obstacle fmt=.1f }} / {{ cell @csv x=2 col=viol_collision fmt=.1f }} |
  | exploration std 0.14 | {{ cell @summary x=3 scheme=proposed col=mean }} | {{ cell @csv x=3 col=viol_boundary fmt=.1f }} / {{ cell @csv x=3 col=viol_obstacle fmt=.1f }} / {{ cell @csv x=3 col=viol_collision fmt=.1f }} |
  | one UAV | {{ cell @summary x=4 scheme=proposed col=mean }} | {{ cell @csv x=4 col=viol_boundary fmt=.1f }} / {{ cell @csv x=4 col=viol_obstacle fmt=.1f }} / {{ cell @csv x=4 col=viol_collision fmt=.1f }} |
  | no boundary shaping | {{ cell @summary x=5 scheme=proposed col=mean }} | {{ cell @csv x=5 col=viol_boundary fmt=.1f }} / {{ cell @csv x=5 col=viol_obstacle fmt=.1f }} / {{ cell @csv x=5 col=viol_collision fmt=.1f }} |
  | one actor shared by every UAV | {{ cell @summary x=6 scheme=proposed col=mean }} | {{ cell @csv x=6 col=viol_boundary fmt=.1f }} / {{ cell @csv x=6 col=viol_obstacle fmt=.1f }} / {{ cell @csv x=6 col=viol_collision fmt=.1f }} |
  | … with the UAV index as an input | {{ cell @summary x=7 scheme=proposed col=mean }} | {{ cell @csv x=7 col=viol_boundary fmt=.1f }} / {{ cell @csv x=7 col=viol_obstacle fmt=.1f }} / {{ cell @csv x=7 col=viol_collision fmt=.1f }} |

  On this one seed the boundary violations point to the flat actor over three UAVs: with
  one UAV, or one actor per UAV's view, they (nearly) vanish, and the shared actor needs
  the UAV index, or identical UAVs fly into each other. That is `proposed-shared`, whose
  violations on the default scenario are in `results/quick/evaluation.md`. One seed
  decides nothing; the study only points where to look.
