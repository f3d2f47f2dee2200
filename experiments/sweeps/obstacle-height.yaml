# Fig. 9: mean satisfaction vs the obstacle height H_obs (strictly inside (H_min, H_max)).
figure: fig9
label: obstacle height H_obs (m)
key: obstacles.h_obs
values: [105, 115, 125, 135, 145]
schemes: [proposed, pure-ppo, ddpg, equal-bf, fixed, heuristic, proposed-sat, proposed-shared]
seeds: [0, 1, 2]
presets:
  smoke: {values: [105, 145], seeds: [0], schemes: [proposed, fixed, heuristic]}
  quick: {values: [105, 125, 145], seeds: [0], set: {training.total_steps: 50000}}
