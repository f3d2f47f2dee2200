# Fig. 6: mean satisfaction vs the number of UDs K (layout seed 2018 for every K),
# K = 10–50.
figure: fig6
label: number of UDs $K$
key: users.n_users
values: [10, 20, 30, 40, 50]
schemes: [proposed, pure-ppo, ddpg, equal-bf, fixed, heuristic, proposed-sat, proposed-shared, random]
seeds: [0, 1, 2]
presets:
  smoke: {values: [10, 20], seeds: [0], schemes: [proposed, fixed, heuristic, random]}
  # quick: every point, 3 training seeds of every scheme. PLACEHOLDER budget: 150000 steps per
  # learning run until the learning study fixes the plateau (issue 11, item 3).
  quick: {seeds: [0, 1, 2], set: {training.total_steps: 150000}}
