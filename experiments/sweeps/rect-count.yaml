# Fig. 10: mean satisfaction vs the number of rectangular obstacles J.
figure: fig10
label: rectangular obstacles J
key: obstacles.n_rectangles
values: [0, 2, 4, 6, 8, 10]
schemes: [proposed, pure-ppo, ddpg, equal-bf, fixed, heuristic, proposed-sat, proposed-shared]
seeds: [0, 1, 2]
presets:
  smoke: {values: [0, 4], seeds: [0], schemes: [proposed, fixed, heuristic]}
  quick: {values: [0, 4, 8], seeds: [0], set: {training.total_steps: 50000}}
