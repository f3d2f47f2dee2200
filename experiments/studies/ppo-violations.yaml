# Diagnosis (beyond the paper): why trained `proposed` keeps ~140 boundary violations
# per episode. One change to the default setting per point, everything else as is;
# x is only a label. Run: uavsim sweep experiments/studies/ppo-violations.yaml --preset quick
# → results/quick/sweeps/ppo-violations.csv (viol_boundary, viol_obstacle per episode).
label: "change to proposed (0 = none)"
points:
  - {x: 0, set: {}}                                            # the default
  - {x: 1, set: {action.association: gain}}                    # no association dims (9-dim action)
  - {x: 2, set: {training.n_envs: 32, training.ppo.n_steps: 64}}  # 4× more scenarios per rollout
  - {x: 3, set: {training.ppo.log_std_init: -2.0}}             # exploration std 0.14 instead of 0.37
  - {x: 4, set: {scene.n_uavs: 1}}                             # one UAV (no cross-UAV credit)
  - {x: 5, set: {reward.shaping: 0.0}}                         # without the boundary shaping
  - {x: 6, set: {training.ppo.policy: per-uav, training.ppo.per_uav_ids: false}}  # one actor shared by every UAV
  - {x: 7, set: {training.ppo.policy: per-uav}}                # the same, UAV index as an input
schemes: [proposed]
seeds: [0]
presets:
  smoke: {points: [0, 7]}
