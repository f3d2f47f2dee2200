# Fig. 8: mean satisfaction vs the maximum transmit power P_max per UAV.
figure: fig8
label: P_max per UAV (dBm)
key: channel.p_max_dbm
values: [20, 25, 30, 35, 40]
schemes: [proposed, pure-ppo, ddpg, equal-bf, fixed, heuristic, proposed-sat, proposed-shared]
seeds: [0, 1, 2]
presets:
  smoke: {values: [25, 35], seeds: [0], schemes: [proposed, fixed, heuristic]}
  quick: {values: [20, 30, 40], seeds: [0], set: {training.total_steps: 50000}}
