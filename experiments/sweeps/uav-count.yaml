# Fig. 5: mean satisfaction vs the number of UAVs N (K = 30); SPEC §9: N = 1–5.
figure: fig5
label: number of UAVs $N$
key: scene.n_uavs
values: [1, 2, 3, 4, 5]
schemes: [proposed, pure-ppo, ddpg, equal-bf, fixed, heuristic, proposed-sat, proposed-shared, random]
seeds: [0, 1, 2]
presets:
  smoke: {values: [2, 3], seeds: [0], schemes: [proposed, fixed, heuristic, random]}
  # quick: every point, 3 training seeds of every scheme. PLACEHOLDER budget: 150000 steps per
  # learning run until the learning study fixes the plateau (issue 11, item 3).
  quick: {seeds: [0, 1, 2], set: {training.total_steps: 150000}}
