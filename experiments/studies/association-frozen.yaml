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
answer: |
  Removing the adjustments calms PPO but does not save the batteries. Against proposed's
  defaults, satisfaction changes by {{ ci @points x=1 scheme=proposed metric=mean_satisfaction }}
  ({{ ci @summary x=1 scheme=proposed }} against {{ ci @summary x=0 scheme=proposed }}) and
  violations per episode by {{ ci @points x=1 scheme=proposed metric=violations fmt=+.1f }}.
  The medians of SB3's diagnostics over every update and seed (`RUN/diagnostics.csv`) go
  from approx KL {{ median sweeps/association-frozen/proposed/x0-s*/diagnostics.csv col=approx_kl fmt=.2f }}
  to {{ median sweeps/association-frozen/proposed/x1-s*/diagnostics.csv col=approx_kl fmt=.3f }},
  clip fraction {{ median sweeps/association-frozen/proposed/x0-s*/diagnostics.csv col=clip_fraction fmt=.2f }}
  to {{ median sweeps/association-frozen/proposed/x1-s*/diagnostics.csv col=clip_fraction fmt=.2f }}
  and explained variance {{ median sweeps/association-frozen/proposed/x0-s*/diagnostics.csv col=explained_variance fmt=.2f }}
  to {{ median sweeps/association-frozen/proposed/x1-s*/diagnostics.csv col=explained_variance fmt=.2f }}:
  the 90 association dimensions are what made the KL and clip fraction look alarming.
  Every UAV still fails ({{ avg @csv x=1 col=uav_failures fmt=.0f }} per episode, the first
  near slot {{ avg @csv x=1 col=first_failure_slot fmt=.0f }}), and both points stay far
  below heuristic-sat's {{ ci sweeps/imitation-warmstart.validation.summary.csv x=0 scheme=heuristic-sat }}
  on the same validation episodes (imitation-warmstart's reference). The change is
  undecided in satisfaction at this budget and is not adopted. Its point 0 is byte for
  byte lr-schedule-validation's linear point (the same config and seeds).
