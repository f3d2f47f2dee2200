# The sweeps train `proposed` for 150 K steps, below its 1 M-step plateau on the
# default scenario. Do the paper's trends for it (C3, C5-C8) hold at the plateau budget?
# The two end points of each paper sweep (Figs. 5-10), one change per point from the
# default scenario, `proposed` at 1 M steps, 2 seeds; compare with the sweeps' 150 K runs
# at the same points (results/quick/sweeps/NAME.summary.csv). x is only a label. Run:
#   uavsim sweep experiments/studies/proposed-points.yaml --preset quick
label: "change to the default scenario (see the file)"
points:
  - {x: 1, label: "N = 1", set: {scene.n_uavs: 1}}
  - {x: 2, label: "N = 5", set: {scene.n_uavs: 5}}
  - {x: 3, label: "K = 10", set: {users.n_users: 10}}
  - {x: 4, label: "K = 50", set: {users.n_users: 50}}
  - {x: 5, label: "N_r = 4", set: {channel.antennas_x: 2, channel.antennas_y: 2}}
  - {x: 6, label: "N_r = 36", set: {channel.antennas_x: 6, channel.antennas_y: 6}}
  - {x: 7, label: "P_max = 20 dBm", set: {channel.p_max_dbm: 20}}
  - {x: 8, label: "P_max = 40 dBm", set: {channel.p_max_dbm: 40}}
  - {x: 9, label: "H_obs = 105 m", set: {obstacles.h_obs: 105}}
  - {x: 10, label: "H_obs = 145 m", set: {obstacles.h_obs: 145}}
  - {x: 11, label: "J = 0", set: {obstacles.n_rectangles: 0}}
  - {x: 12, label: "J = 8", set: {obstacles.n_rectangles: 8}}
schemes: [proposed]
seeds: [0, 1]
presets:
  smoke: {points: [1, 11], seeds: [0]}
  quick: {set: {training.total_steps: 1000000}}
answer: |
  proposed trains for 150 K steps in the paper sweeps, below its 1 M-step plateau. At the
  12 sweep end points the longer budget moves its satisfaction by a few hundredths either
  way, and no sweep's end-to-end direction changes:

  | change | 1 M steps (2 seeds) | the sweep's 150 K steps (3 seeds) |
  |---|---|---|
  | N = 1 | {{ cell @summary x=1 scheme=proposed col=mean }} | {{ ci sweeps/uav-count.summary.csv x=1 scheme=proposed }} |
  | N = 5 | {{ cell @summary x=2 scheme=proposed col=mean }} | {{ ci sweeps/uav-count.summary.csv x=5 scheme=proposed }} |
  | K = 10 | {{ cell @summary x=3 scheme=proposed col=mean }} | {{ ci sweeps/ud-count.summary.csv x=10 scheme=proposed }} |
  | K = 50 | {{ cell @summary x=4 scheme=proposed col=mean }} | {{ ci sweeps/ud-count.summary.csv x=50 scheme=proposed }} |
  | N_r = 4 | {{ cell @summary x=5 scheme=proposed col=mean }} | {{ ci sweeps/antennas.summary.csv x=4 scheme=proposed }} |
  | N_r = 36 | {{ cell @summary x=6 scheme=proposed col=mean }} | {{ ci sweeps/antennas.summary.csv x=36 scheme=proposed }} |
  | P_max = 20 dBm | {{ cell @summary x=7 scheme=proposed col=mean }} | {{ ci sweeps/power.summary.csv x=20 scheme=proposed }} |
  | P_max = 40 dBm | {{ cell @summary x=8 scheme=proposed col=mean }} | {{ ci sweeps/power.summary.csv x=40 scheme=proposed }} |
  | H_obs = 105 m | {{ cell @summary x=9 scheme=proposed col=mean }} | {{ ci sweeps/obstacle-height.summary.csv x=105 scheme=proposed }} |
  | H_obs = 145 m | {{ cell @summary x=10 scheme=proposed col=mean }} | {{ ci sweeps/obstacle-height.summary.csv x=145 scheme=proposed }} |
  | J = 0 | {{ cell @summary x=11 scheme=proposed col=mean }} | {{ ci sweeps/rect-count.summary.csv x=0 scheme=proposed }} |
  | J = 8 | {{ cell @summary x=12 scheme=proposed col=mean }} | {{ ci sweeps/rect-count.summary.csv x=8 scheme=proposed }} |

  The paper's trends for proposed (C3, C5–C8) do not come from the short budget, as far
  as two seeds at the end points can tell; protocol v2 trains every sweep run of a
  learned scheme with 3 seeds at a budget that passes the plateau test, or says which
  runs do not.
