# Issue 10, item 3 (velocity-command actions): can the paper's `proposed` learn the
# energy-optimal cruise (docs/model.md §6: every UAV still fails) when its motion action is
# a velocity command over the unchanged kinematics instead of an acceleration? One change,
# 2 seeds × 500 K steps. x is only a label. Run:
#   uavsim sweep experiments/studies/velocity-actions.yaml --preset quick --results results/quick
label: "motion action"
title: "Velocity-command actions for proposed"
points:  # label: the point's name on the figure's x axis
  - {x: 0, label: "acceleration", set: {}}                              # SPEC's acceleration action
  - {x: 1, label: "velocity command", set: {action.motion_mode: velocity}}  # tracked by the kinematics
schemes: [proposed]
seeds: [0, 1]
presets:
  smoke: {seeds: [0]}
  quick: {set: {training.total_steps: 500000}}
