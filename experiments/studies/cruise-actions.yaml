# Beyond the paper (docs/model.md §6): the learned schemes' UAVs all fail because they fly
# too slowly (`proposed` at 8 M steps: 6.6 m/s on 115 W, where 20 kJ over 200 slots allow
# 100 W and the energy-optimal speed V* = 9.74 m/s draws 97.7 W). Neither a longer
# discount nor an energy shaping changed that. Does an action whose default is the cruise
# that lasts? `action.motion_mode: cruise` makes each UAV's motion action (turn, speed,
# climb) about a level flight at V*: the zero action holds it, a full turn is a lateral
# a_max (physics.kinematics.cruise_acceleration), the same kinematics underneath. One
# change per point, at 3 epochs per update (the recommended setting; the acceleration
# point is ppo-epochs' 3-epoch point retrained): the speed range ±50 % of V*, then the
# speed fixed at V* (turns and climbs only). 3 seeds × 1 M steps (~0.6 CPU-h per point).
# Run: uavsim sweep experiments/studies/cruise-actions.yaml --preset quick --results results/benchmarks --workers 2
# The learning curves and the figure: python studies/learning_curves.py --study cruise-actions
label: "motion action (0 = acceleration, 1 = cruise ±50 %, 2 = cruise at V*)"
title: "the motion action at 3 epochs per update"
points:
  - {x: 0, label: "acceleration (the specification's)", set: {training.ppo.n_epochs: 3}}
  - {x: 1, label: "cruise, speed V* ± 50 %", set: {training.ppo.n_epochs: 3, action.motion_mode: cruise}}
  - {x: 2, label: "cruise at V*", set: {training.ppo.n_epochs: 3, action.motion_mode: cruise, action.cruise_speed_range: 0}}
schemes: [proposed]
seeds: [0, 1, 2]
presets:
  smoke: {points: [0, 1], seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 1000000}}
answer: |
  Cruise actions do not help proposed. Paired over the same seeds' evaluation episodes
  (`python studies/learning_curves.py --study cruise-actions`):

  | motion action | satisfaction [95 %] | − acceleration [95 %] | UAV failures per episode, − acceleration | boundary violations per episode, − acceleration | first failure, − acceleration (slots) | last 20 % of training |
  |---|---|---|---|---|---|---|
  | acceleration (the specification's) | {{ ci @summary x=0 scheme=proposed }} |  |  |  |  | {{ cell ../benchmarks/cruise_actions_summary.csv motion_mode=0 col=late_satisfaction }} |
  | cruise, speed V* ± 50 % | {{ ci @summary x=1 scheme=proposed }} | {{ ci ../benchmarks/cruise_actions_paired.csv motion_mode=1 metric=mean_satisfaction col=difference fmt=+.3f }} | {{ ci ../benchmarks/cruise_actions_paired.csv motion_mode=1 metric=uav_failures col=difference fmt=+.1f }} | {{ ci ../benchmarks/cruise_actions_paired.csv motion_mode=1 metric=viol_boundary col=difference fmt=+.0f }} | {{ ci ../benchmarks/cruise_actions_paired.csv motion_mode=1 metric=first_failure_slot col=difference fmt=+.0f }} | {{ cell ../benchmarks/cruise_actions_summary.csv motion_mode=1 col=late_satisfaction }} |
  | cruise at V* | {{ ci @summary x=2 scheme=proposed }} | {{ ci ../benchmarks/cruise_actions_paired.csv motion_mode=2 metric=mean_satisfaction col=difference fmt=+.3f }} | {{ ci ../benchmarks/cruise_actions_paired.csv motion_mode=2 metric=uav_failures col=difference fmt=+.1f }} | {{ ci ../benchmarks/cruise_actions_paired.csv motion_mode=2 metric=viol_boundary col=difference fmt=+.0f }} | no failure | {{ cell ../benchmarks/cruise_actions_summary.csv motion_mode=2 col=late_satisfaction }} |

  With the speed held at V* no UAV ever fails, but the flat actor does not learn to steer
  a vehicle that turns at most 0.51 rad per slot (a 19 m radius) away from the walls:
  the boundary violations rise, the training curve stays flat from a higher start, and
  the critic fits the returns far worse (median explained variance
  {{ median ../benchmarks/sweeps/cruise-actions/proposed/x2-s*/diagnostics.csv col=explained_variance fmt=.2f }} against
  {{ median ../benchmarks/sweeps/cruise-actions/proposed/x0-s*/diagnostics.csv col=explained_variance fmt=.2f }} with accelerations). Where the speed is
  free it learns to slow down, and its UAVs fail again. The heuristic flies the cruise
  action within 0.01 of its own satisfaction with no violation and no failure
  (`tests/test_heuristic.py`): the action can express the cruise that lasts; the flat PPO
  actor does not find it in 1 M steps.
