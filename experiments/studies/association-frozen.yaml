# The PPO review's first finding, on validation episodes with 3 seeds: proposed's 90
# association dimensions drift at random early in training and dominate approx KL and
# the clip fraction. Point 1 removes them (action.association: gain, the UAV-UD
# association by channel gain, as heuristic uses), leaving the 9 acceleration
# dimensions; one change against proposed's defaults (point 0), 200 K steps each. Run:
#   uavsim sweep experiments/studies/association-frozen.yaml --preset quick --results results/quick
title: "proposed with its association adjustments removed (acceleration action only)"
label: "association action"
split: validation
points:
  - {x: 0, label: "anchored adjustments (proposed)", set: {}}
  - {x: 1, label: "by gain (no adjustments)", set: {action.association: gain}}
schemes: [proposed]
seeds: [0, 1, 2]
presets:
  smoke: {seeds: [0]}
  quick: {set: {training.total_steps: 200000}}
