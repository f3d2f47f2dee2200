# Issue 11: the sweeps train `proposed` for 150 K steps, below its 1 M-step plateau on the
# default scenario. Do the paper's trends for it (C3, C5-C8) hold at the plateau budget?
# The two end points of each paper sweep (Figs. 5-10), one change per point from the
# default scenario, `proposed` at 1 M steps, 2 seeds; compare with the sweeps' 150 K runs
# at the same points (results/quick/sweeps/NAME.summary.csv). x is only a label. Run:
#   uavsim sweep experiments/studies/proposed-points.yaml --preset quick
label: "change to the default scenario (see the file)"
points:
  - {x: 1, set: {scene.n_uavs: 1}}                                      # N = 1
  - {x: 2, set: {scene.n_uavs: 5}}                                      # N = 5
  - {x: 3, set: {users.n_users: 10}}                                    # K = 10
  - {x: 4, set: {users.n_users: 50}}                                    # K = 50
  - {x: 5, set: {channel.antennas_x: 2, channel.antennas_y: 2}}         # N_r = 4
  - {x: 6, set: {channel.antennas_x: 6, channel.antennas_y: 6}}         # N_r = 36
  - {x: 7, set: {channel.p_max_dbm: 20}}                                # P_max = 20 dBm
  - {x: 8, set: {channel.p_max_dbm: 40}}                                # P_max = 40 dBm
  - {x: 9, set: {obstacles.h_obs: 105}}                                 # H_obs = 105 m
  - {x: 10, set: {obstacles.h_obs: 145}}                                # H_obs = 145 m
  - {x: 11, set: {obstacles.n_rectangles: 0}}                           # J = 0
  - {x: 12, set: {obstacles.n_rectangles: 8}}                           # J = 8
schemes: [proposed]
seeds: [0, 1]
presets:
  smoke: {points: [1, 11], seeds: [0]}
  quick: {set: {training.total_steps: 1000000}}
