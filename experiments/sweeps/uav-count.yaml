# Fig. 5: mean satisfaction vs the number of UAVs N (K = 30).
figure: fig5
label: number of UAVs N
key: scene.n_uavs
values: [1, 2, 3, 4, 5, 6]
schemes: [proposed, pure-ppo, ddpg, equal-bf, fixed, heuristic, proposed-sat, proposed-shared]
seeds: [0, 1, 2]
presets:
  smoke: {values: [2, 3], seeds: [0], schemes: [proposed, fixed, heuristic]}
  quick: {values: [1, 3, 5], seeds: [0], set: {training.total_steps: 50000}}
