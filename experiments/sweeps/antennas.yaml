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
schemes: [proposed, residual-sat, pure-ppo, ddpg, equal-bf, fixed, heuristic, heuristic-sat, random]
seeds: [0, 1, 2]
presets:
  smoke: {points: [4, 9], seeds: [0], schemes: [proposed, fixed, heuristic, random]}
  # quick (issue 11): every point; 3 training seeds of proposed and residual-sat (the
  # learned scheme of issue 10), 1 of the paper's other learned baselines (pure-ppo, ddpg,
  # equal-bf; their cost), 1 of each scheme that does not learn (seeds change nothing for
  # them); 150 K steps per PPO run (the plateau criterion of docs/model.md §6 holds there
  # under the linear learning-rate schedule) and DDPG at utd 0.05, to keep the whole quick
  # reproduction near 8 CPU-hours (uavsim reproduce --preset quick --dry-run).
  quick:
    seeds: [0, 1, 2]
    scheme_seeds: {pure-ppo: [0], ddpg: [0], equal-bf: [0], fixed: [0], heuristic: [0], heuristic-sat: [0], random: [0]}
    set: {training.total_steps: 150000, training.ddpg.utd_ratio: 0.05}
