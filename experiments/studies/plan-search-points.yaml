# Does plan-search's gain over heuristic-sat hold away from the default
# parameters? The two end points of each paper sweep (Figs. 5–10), one change per point
# from the default scenario; heuristic-sat and plan-search (2 seeds × 1 M steps, as on the
# default scenario), paired over the same 20 evaluation episodes in NAME.paired.csv.
# x is only a label. Run:
#   uavsim sweep experiments/studies/plan-search-points.yaml --preset quick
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
schemes: [heuristic-sat, plan-search]
seeds: [0, 1]
presets:
  smoke: {points: [1, 11], seeds: [0]}
  quick: {set: {training.total_steps: 1024000}, scheme_seeds: {heuristic-sat: [0]}}
answer: |
  Away from the default parameters plan-search never scores below heuristic-sat, and
  its lead is largest where the scenario is hardest for the heuristic's plan (few
  antennas, low power, low obstacles, many rectangles). Paired over the same evaluation
  episodes:

  | change | heuristic-sat | plan-search | plan-search − heuristic-sat |
  |---|---|---|---|
  | N = 1 | {{ cell @summary x=1 scheme=heuristic-sat col=mean }} | {{ cell @summary x=1 scheme=plan-search col=mean }} | {{ ci @paired x=1 scheme=plan-search }} |
  | N = 5 | {{ cell @summary x=2 scheme=heuristic-sat col=mean }} | {{ cell @summary x=2 scheme=plan-search col=mean }} | {{ ci @paired x=2 scheme=plan-search }} |
  | K = 10 | {{ cell @summary x=3 scheme=heuristic-sat col=mean }} | {{ cell @summary x=3 scheme=plan-search col=mean }} | {{ ci @paired x=3 scheme=plan-search }} |
  | K = 50 | {{ cell @summary x=4 scheme=heuristic-sat col=mean }} | {{ cell @summary x=4 scheme=plan-search col=mean }} | {{ ci @paired x=4 scheme=plan-search }} |
  | N_r = 4 | {{ cell @summary x=5 scheme=heuristic-sat col=mean }} | {{ cell @summary x=5 scheme=plan-search col=mean }} | {{ ci @paired x=5 scheme=plan-search }} |
  | N_r = 36 | {{ cell @summary x=6 scheme=heuristic-sat col=mean }} | {{ cell @summary x=6 scheme=plan-search col=mean }} | {{ ci @paired x=6 scheme=plan-search }} |
  | P_max = 20 dBm | {{ cell @summary x=7 scheme=heuristic-sat col=mean }} | {{ cell @summary x=7 scheme=plan-search col=mean }} | {{ ci @paired x=7 scheme=plan-search }} |
  | P_max = 40 dBm | {{ cell @summary x=8 scheme=heuristic-sat col=mean }} | {{ cell @summary x=8 scheme=plan-search col=mean }} | {{ ci @paired x=8 scheme=plan-search }} |
  | H_obs = 105 m | {{ cell @summary x=9 scheme=heuristic-sat col=mean }} | {{ cell @summary x=9 scheme=plan-search col=mean }} | {{ ci @paired x=9 scheme=plan-search }} |
  | H_obs = 145 m | {{ cell @summary x=10 scheme=heuristic-sat col=mean }} | {{ cell @summary x=10 scheme=plan-search col=mean }} | {{ ci @paired x=10 scheme=plan-search }} |
  | J = 0 | {{ cell @summary x=11 scheme=heuristic-sat col=mean }} | {{ cell @summary x=11 scheme=plan-search col=mean }} | {{ ci @paired x=11 scheme=plan-search }} |
  | J = 8 | {{ cell @summary x=12 scheme=heuristic-sat col=mean }} | {{ cell @summary x=12 scheme=plan-search col=mean }} | {{ ci @paired x=12 scheme=plan-search }} |

  Where heuristic-sat is already near 1 there is little left to find. Violations
  per episode stay at most {{ max @csv col=viol_boundary fmt=.2f }} (boundary) and
  {{ max @csv col=viol_obstacle fmt=.2f }} (obstacle) in every run, failures at most
  {{ max @csv col=uav_failures fmt=.0f }}. heuristic-sat does not learn (one run per
  point) and plan-search has 2 seeds, so no row prints an interval; protocol v2 gives
  every learned scheme 3 seeds.
