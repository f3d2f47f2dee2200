# After the energy-gap analysis (docs/model.md §6, studies/energy_gap.py): `proposed`
# never learns the energy-optimal cruise; every UAV fails near slot 170. Is the discount
# why? A UAV's speed early in the episode costs satisfaction only ~150 slots later, which
# γ = 0.99 weighs by 0.22 (γ = 0.999: 0.86). A diagnostic, not a candidate default: SPEC §7
# fixes γ = 0.99. One change per point, the discount (the learner's and the boundary
# shaping's, which must match it), at 3 epochs per update (the recommended setting;
# the 0.99 point is ppo-epochs' 3-epoch point retrained), 3 seeds × 1 M steps.
# Run: uavsim sweep experiments/studies/ppo-gamma.yaml --preset quick --results results/benchmarks --workers 2
label: discount γ of PPO (and of the boundary shaping)
title: "discount γ at 3 epochs per update"
points:
  - {x: 0.99, label: "γ 0.99 (SPEC)", set: {training.ppo.n_epochs: 3}}
  - {x: 0.995, label: "γ 0.995", set: {training.ppo.n_epochs: 3, training.ppo.gamma: 0.995, reward.shaping_gamma: 0.995}}
  - {x: 0.999, label: "γ 0.999", set: {training.ppo.n_epochs: 3, training.ppo.gamma: 0.999, reward.shaping_gamma: 0.999}}
schemes: [proposed]
seeds: [0, 1, 2]
presets:
  smoke: {points: [0.99, 0.999], seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 1000000}}
