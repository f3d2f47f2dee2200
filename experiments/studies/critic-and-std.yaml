# The PPO review's second and fourth findings, on validation episodes with 3 seeds: the
# critic shares each update's epochs with the actor (its explained variance swings with
# the rollout window), and evaluation plays a mean action that never met its own energy
# use in training (sampling scores better and flies faster). One change per point
# against proposed's defaults (point 0), 200 K steps each: point 1 gives the critic 20
# epochs per update against the actor's 10 (training.ppo.value_epochs: 10 value-only
# epochs after the joint ones), point 2 schedules the acceleration entries' std from
# 0.37 down to 0.05 over the run instead of learning it (training.ppo.motion_std_final),
# so that late in training the mean action is what flies. Point 0 is
# association-frozen's point 0 (the same config and seeds). Run:
#   uavsim sweep experiments/studies/critic-and-std.yaml --preset quick --results results/quick
title: "proposed with more critic epochs, and with a scheduled motion std"
label: "change to PPO"
split: validation
points:
  - {x: 0, label: "none (proposed)", set: {}}
  - {x: 1, label: "20 critic epochs per update", set: {training.ppo.value_epochs: 20}}
  - {x: 2, label: "motion std 0.37 → 0.05", set: {training.ppo.motion_std_final: 0.05}}
schemes: [proposed]
seeds: [0, 1, 2]
presets:
  smoke: {seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 200000}}
answer: |
  Neither change helps proposed, and neither saves the batteries. Against proposed's
  defaults, on the same validation episodes:

  | point | satisfaction [95 %] | − none [95 %] | violations per episode, − none [95 %] | approx KL (median) | explained variance (median) | UAV failures per episode | first failure (slot) |
  |---|---|---|---|---|---|---|---|
  | none (proposed) | {{ ci @summary x=0 scheme=proposed }} | | | {{ median sweeps/critic-and-std/proposed/x0-s*/diagnostics.csv col=approx_kl fmt=.2f }} | {{ median sweeps/critic-and-std/proposed/x0-s*/diagnostics.csv col=explained_variance fmt=.2f }} | {{ avg @csv x=0 col=uav_failures fmt=.1f }} | {{ avg @csv x=0 col=first_failure_slot fmt=.0f }} |
  | 20 critic epochs per update | {{ ci @summary x=1 scheme=proposed }} | {{ ci @points x=1 scheme=proposed metric=mean_satisfaction }} | {{ ci @points x=1 scheme=proposed metric=violations fmt=+.1f }} | {{ median sweeps/critic-and-std/proposed/x1-s*/diagnostics.csv col=approx_kl fmt=.2f }} | {{ median sweeps/critic-and-std/proposed/x1-s*/diagnostics.csv col=explained_variance fmt=.2f }} | {{ avg @csv x=1 col=uav_failures fmt=.1f }} | {{ avg @csv x=1 col=first_failure_slot fmt=.0f }} |
  | motion std 0.37 → 0.05 | {{ ci @summary x=2 scheme=proposed }} | {{ ci @points x=2 scheme=proposed metric=mean_satisfaction }} | {{ ci @points x=2 scheme=proposed metric=violations fmt=+.1f }} | {{ median sweeps/critic-and-std/proposed/x2-s*/diagnostics.csv col=approx_kl fmt=.2f }} | {{ median sweeps/critic-and-std/proposed/x2-s*/diagnostics.csv col=explained_variance fmt=.2f }} | {{ avg @csv x=2 col=uav_failures fmt=.1f }} | {{ avg @csv x=2 col=first_failure_slot fmt=.0f }} |

  Twice the critic's epochs leave its explained variance (computed by SB3 on each
  rollout, before the update) where it was and change nothing else: the critic's fit is
  not what holds the policy back at this budget, so de-phasing the 64 scenarios' episode
  starts, which would matter only through the critic's windows, is not pursued. A motion
  std scheduled down to 0.05 makes the late rollouts play nearly the mean action, and the
  UAVs still fail at the same slot (the mean action draws more than the battery lasts
  for), while the boundary violations rise (less noise, no better steering). The speed the battery needs is not
  found by shrinking the noise around a mean that never had it. Neither option is adopted;
  both stay in the config (`training.ppo.value_epochs`, `training.ppo.motion_std_final`).
  Point 0 is byte for byte association-frozen's point 0.
