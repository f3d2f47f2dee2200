# Fig. 9: mean satisfaction vs the obstacle height H_obs,
# strictly inside (H_min, H_max) = (100, 150) m.
figure: fig9
label: obstacle height $H_{\mathrm{obs}}$ (m)
key: obstacles.h_obs
values: [105, 115, 125, 135, 145]
schemes: [proposed, pure-ppo, ddpg, equal-bf, fixed, heuristic, proposed-sat, proposed-shared, random]
seeds: [0, 1, 2]
presets:
  smoke: {values: [105, 145], seeds: [0], schemes: [proposed, fixed, heuristic, random]}
  # quick: every point, 3 training seeds of every scheme. PLACEHOLDER budget: 150000 steps per
  # learning run until the learning study fixes the plateau (issue 11, item 3).
  quick: {seeds: [0, 1, 2], set: {training.total_steps: 150000}}
