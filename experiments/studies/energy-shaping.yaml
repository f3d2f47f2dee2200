# After ppo-gamma (docs/model.md §6): the discount is not why `proposed` never learns a
# cruise that lasts; every UAV still fails near slot 170, drawing ~115 W against the
# 100 W that 20 kJ over 200 s allow. Does an energy signal the reward sees every slot
# help? `reward.energy_shaping` (beyond the paper) adds the potential-based term
# w·(γΦ_E(s′) − Φ_E(s)), Φ_E = −Σ_n each UAV's shortfall below the energy that the
# remaining slots need at the least propulsion power (1 for a failed UAV), so it leaves the
# optimal policy unchanged. One change per point, the weight w, at 3 epochs per update
# (the recommended setting; the w = 0 point is ppo-epochs' 3-epoch point retrained),
# 3 seeds × 1 M steps (about 0.6 CPU-h per point).
# Run: uavsim sweep experiments/studies/energy-shaping.yaml --preset quick --results results/benchmarks --workers 2
# The learning curves and the figure: python studies/learning_curves.py --study energy-shaping
label: weight of the energy shaping
title: "potential-based energy shaping at 3 epochs per update"
points:
  - {x: 0, label: "no energy shaping", set: {training.ppo.n_epochs: 3}}
  - {x: 5, label: "energy shaping w = 5", set: {training.ppo.n_epochs: 3, reward.energy_shaping: 5}}
  - {x: 20, label: "energy shaping w = 20", set: {training.ppo.n_epochs: 3, reward.energy_shaping: 20}}
schemes: [proposed]
seeds: [0, 1, 2]
presets:
  smoke: {points: [0, 20], seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 1000000}}
