# Fig. 6: mean satisfaction vs the number of UDs K (layout seed 2018 for every K).
figure: fig6
label: number of UDs K
key: users.n_users
values: [10, 20, 30, 40, 50]
schemes: [proposed, pure-ppo, ddpg, equal-bf, fixed, heuristic, proposed-sat, proposed-shared]
seeds: [0, 1, 2]
presets:
  smoke: {values: [10, 20], seeds: [0], schemes: [proposed, fixed, heuristic]}
  quick: {values: [10, 30, 50], seeds: [0], set: {training.total_steps: 50000}}
