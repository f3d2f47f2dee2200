# Fig. 10: mean satisfaction vs the number of rectangular obstacles J; J = 0–8.
figure: fig10
label: rectangular obstacles $J$
key: obstacles.n_rectangles
values: [0, 2, 4, 6, 8]
schemes: [proposed, pure-ppo, ddpg, equal-bf, fixed, heuristic, proposed-sat, proposed-shared, random]
seeds: [0, 1, 2]
presets:
  smoke: {values: [0, 4], seeds: [0], schemes: [proposed, fixed, heuristic, random]}
  # quick: every point, 3 training seeds of every scheme. PLACEHOLDER budget: 150000 steps per
  # learning run until the learning study fixes the plateau (issue 11, item 3).
  quick: {seeds: [0, 1, 2], set: {training.total_steps: 150000}}
