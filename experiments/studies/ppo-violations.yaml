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
