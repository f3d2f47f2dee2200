# Curricula: does a curriculum over the battery let the paper's
# `proposed` learn to save energy (docs/model.md §6: every UAV still fails, the energy
# signal arrives only after slot ~145)? One change per point, 2 seeds × 500 K steps.
# Training episodes start with battery_start × energy.battery_j, moving linearly to 1 over
# the first half of training; evaluation always uses the full battery. x is only a label.
# Run: uavsim sweep experiments/studies/battery-curriculum.yaml --preset quick --results results/quick
label: "battery curriculum"
title: "Battery curriculum for proposed: one change per point"
points:  # label: the point's name on the figure's x axis
  - {x: 0, label: "none", set: {}}                                                   # no curriculum
  - {x: 1, label: "2× battery first", set: {training.curriculum.battery_start: 2.0}}  # no failures early
  - {x: 2, label: "½ battery first", set: {training.curriculum.battery_start: 0.5}}   # failures mid-episode, an early energy signal
schemes: [proposed]
seeds: [0, 1]
presets:
  smoke: {points: [0, 2], seeds: [0]}
  quick: {set: {training.total_steps: 500000}}
answer: |
  A curriculum over the battery does not teach proposed to save energy. Evaluated with
  the full battery (each run's means over the same 20 episodes):

  | point | satisfaction (2 seeds) | UAV failures per episode | first failure (slot) | violations per episode (boundary / obstacle) |
  |---|---|---|---|---|
  | none | {{ cell @summary x=0 scheme=proposed col=mean }} | {{ avg @csv x=0 col=uav_failures fmt=.1f }} | {{ avg @csv x=0 col=first_failure_slot fmt=.0f }} | {{ avg @csv x=0 col=viol_boundary fmt=.1f }} / {{ avg @csv x=0 col=viol_obstacle fmt=.1f }} |
  | 2× battery first | {{ cell @summary x=1 scheme=proposed col=mean }} | {{ avg @csv x=1 col=uav_failures fmt=.1f }} | {{ avg @csv x=1 col=first_failure_slot fmt=.0f }} | {{ avg @csv x=1 col=viol_boundary fmt=.1f }} / {{ avg @csv x=1 col=viol_obstacle fmt=.1f }} |
  | ½ battery first | {{ cell @summary x=2 scheme=proposed col=mean }} | {{ avg @csv x=2 col=uav_failures fmt=.1f }} | {{ avg @csv x=2 col=first_failure_slot fmt=.0f }} | {{ avg @csv x=2 col=viol_boundary fmt=.1f }} / {{ avg @csv x=2 col=viol_obstacle fmt=.1f }} |

  Starting with half the battery gives an early energy signal (failures mid-episode), and
  delays the failures a few slots, but does not prevent them: every UAV still fails.
  With two seeds per point no difference prints an interval; the curriculum is an option
  (`training.curriculum`), off by default.
