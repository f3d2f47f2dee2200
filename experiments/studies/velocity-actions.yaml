# Velocity-command actions: can the paper's `proposed` learn the
# energy-optimal cruise (docs/model.md §6: every UAV still fails) when its motion action is
# a velocity command over the unchanged kinematics instead of an acceleration? One change,
# 2 seeds × 500 K steps. x is only a label. Run:
#   uavsim sweep experiments/studies/velocity-actions.yaml --preset quick --results results/quick
label: "motion action"
title: "Velocity-command actions for proposed"
points:  # label: the point's name on the figure's x axis
  - {x: 0, label: "acceleration", set: {}}                              # the specification's acceleration action
  - {x: 1, label: "velocity command", set: {action.motion_mode: velocity}}  # tracked by the kinematics
schemes: [proposed]
seeds: [0, 1]
presets:
  smoke: {seeds: [0]}
  quick: {set: {training.total_steps: 500000}}
answer: |
  Velocity commands, tracked by the unchanged kinematics, do not help proposed find the
  battery's cruise either (each run's means over the same 20 episodes):

  | point | satisfaction (2 seeds) | UAV failures per episode | first failure (slot) | violations per episode (boundary / obstacle) |
  |---|---|---|---|---|
  | acceleration | {{ cell @summary x=0 scheme=proposed col=mean }} | {{ avg @csv x=0 col=uav_failures fmt=.1f }} | {{ avg @csv x=0 col=first_failure_slot fmt=.0f }} | {{ avg @csv x=0 col=viol_boundary fmt=.1f }} / {{ avg @csv x=0 col=viol_obstacle fmt=.1f }} |
  | velocity command | {{ cell @summary x=1 scheme=proposed col=mean }} | {{ avg @csv x=1 col=uav_failures fmt=.1f }} | {{ avg @csv x=1 col=first_failure_slot fmt=.0f }} | {{ avg @csv x=1 col=viol_boundary fmt=.1f }} / {{ avg @csv x=1 col=viol_obstacle fmt=.1f }} |

  With two seeds per point no difference prints an interval. `action.motion_mode:
  velocity` stays an option; the cruise action (cruise-actions, shared-sat-cruise) is
  the motion action that carries the speed.
