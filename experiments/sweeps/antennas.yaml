# Fig. 7: mean satisfaction vs the number of antennas N_r = A_x·A_y (K = 30, N = 3),
# squares 4–36.
figure: fig7
label: antennas per UAV $N_r$
points:
  - {x: 4, set: {channel.antennas_x: 2, channel.antennas_y: 2}}
  - {x: 9, set: {channel.antennas_x: 3, channel.antennas_y: 3}}
  - {x: 16, set: {channel.antennas_x: 4, channel.antennas_y: 4}}
  - {x: 25, set: {channel.antennas_x: 5, channel.antennas_y: 5}}
  - {x: 36, set: {channel.antennas_x: 6, channel.antennas_y: 6}}
schemes: [proposed, pure-ppo, ddpg, equal-bf, fixed, heuristic, proposed-sat, proposed-shared, random]
seeds: [0, 1, 2]
presets:
  smoke: {points: [4, 9], seeds: [0], schemes: [proposed, fixed, heuristic, random]}
  # quick: every point, 3 training seeds of every scheme. PLACEHOLDER budget: 150000 steps per
  # learning run until the learning study fixes the plateau (issue 11, item 3).
  quick: {seeds: [0, 1, 2], set: {training.total_steps: 150000}}
