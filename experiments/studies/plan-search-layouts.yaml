# Does plan-search's gain over heuristic-sat hold on other layouts, or
# only on the default one? Five fixed layouts (users.layout_seed; 2018 is the default
# scenario's), heuristic-sat and plan-search trained per layout (2 seeds × 1 M steps),
# paired over the same 20 evaluation episodes in NAME.paired.csv. x is the layout seed.
# Run: uavsim sweep experiments/studies/plan-search-layouts.yaml --preset quick
label: "layout seed (users.layout_seed)"
key: users.layout_seed
values: [2018, 1, 2, 3, 4]
schemes: [heuristic-sat, plan-search]
seeds: [0, 1]
presets:
  smoke: {values: [2018, 1], seeds: [0]}
  quick: {set: {training.total_steps: 1024000}, scheme_seeds: {heuristic-sat: [0]}}
answer: |
  plan-search scores above heuristic-sat on every layout, by more away from the default
  one, where the heuristic's planning model (fading-averaged link scores
  over a few orbit points) is furthest from what the simulator rewards. Paired over the
  same evaluation episodes:

  | layout seed | heuristic-sat | plan-search | plan-search − heuristic-sat |
  |---|---|---|---|
  | 2018 (default) | {{ cell @summary x=2018 scheme=heuristic-sat col=mean }} | {{ cell @summary x=2018 scheme=plan-search col=mean }} | {{ ci @paired x=2018 scheme=plan-search }} |
  | 1 | {{ cell @summary x=1 scheme=heuristic-sat col=mean }} | {{ cell @summary x=1 scheme=plan-search col=mean }} | {{ ci @paired x=1 scheme=plan-search }} |
  | 2 | {{ cell @summary x=2 scheme=heuristic-sat col=mean }} | {{ cell @summary x=2 scheme=plan-search col=mean }} | {{ ci @paired x=2 scheme=plan-search }} |
  | 3 | {{ cell @summary x=3 scheme=heuristic-sat col=mean }} | {{ cell @summary x=3 scheme=plan-search col=mean }} | {{ ci @paired x=3 scheme=plan-search }} |
  | 4 | {{ cell @summary x=4 scheme=heuristic-sat col=mean }} | {{ cell @summary x=4 scheme=plan-search col=mean }} | {{ ci @paired x=4 scheme=plan-search }} |

  Violations per episode stay at most {{ max @csv col=viol_boundary fmt=.2f }} (boundary)
  and {{ max @csv col=viol_obstacle fmt=.2f }} (obstacle) in every run, failures at most
  {{ max @csv col=uav_failures fmt=.0f }}. plan-search has 2 seeds per layout, so its rows
  print no interval (protocol v2 gives every learned scheme 3 seeds). At
  layout 2018 the study's runs are the default scenario's `runs/plan-search-s0` and `-s1`
  (the same config). What plan-search learns is a constant correction of the orbit centres
  per layout, found by searching against the simulator, not a policy that reacts to the
  state: each layout needs its own search (unseen-layouts compares a policy that carries
  over).
