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
  - {x: 0, label: "acceleration (SPEC)", set: {training.ppo.n_epochs: 3}}
  - {x: 1, label: "cruise, speed V* ± 50 %", set: {training.ppo.n_epochs: 3, action.motion_mode: cruise}}
  - {x: 2, label: "cruise at V*", set: {training.ppo.n_epochs: 3, action.motion_mode: cruise, action.cruise_speed_range: 0}}
schemes: [proposed]
seeds: [0, 1, 2]
presets:
  smoke: {points: [0, 1], seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 1000000}}
