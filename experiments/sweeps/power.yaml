# Fig. 8: mean satisfaction vs the maximum transmit power P_max per UAV; 20–40 dBm.
figure: fig8
label: $P_{\max}$ per UAV (dBm)
key: channel.p_max_dbm
values: [20, 25, 30, 35, 40]
schemes: [proposed, pure-ppo, ddpg, equal-bf, fixed, heuristic, proposed-sat, proposed-shared, random]
seeds: [0, 1, 2]
presets:
  smoke: {values: [25, 35], seeds: [0], schemes: [proposed, fixed, heuristic, random]}
  # quick: every point, 3 training seeds of every scheme. PLACEHOLDER budget: 150000 steps per
  # learning run until the learning study fixes the plateau (issue 11, item 3).
  quick: {seeds: [0, 1, 2], set: {training.total_steps: 150000}}
