# After the energy-gap analysis (docs/model.md §6, studies/energy_gap.py): `proposed`
# never learns the energy-optimal cruise; every UAV fails near slot 170. Is the discount
# why? A UAV's speed early in the episode costs satisfaction only ~150 slots later, which
# γ = 0.99 weighs by 0.22 (γ = 0.999: 0.86). A diagnostic, not a candidate default: model.md §8.7
# fixes γ = 0.99. One change per point, the discount (the learner's and the boundary
# shaping's, which must match it), at 3 epochs per update (the recommended setting;
# the 0.99 point is ppo-epochs' 3-epoch point retrained), 3 seeds × 1 M steps.
# Run: uavsim sweep experiments/studies/ppo-gamma.yaml --preset quick --results results/benchmarks --workers 2
label: discount γ of PPO (and of the boundary shaping)
title: "discount γ at 3 epochs per update"
points:
  - {x: 0.99, label: "γ 0.99 (the specification's)", set: {training.ppo.n_epochs: 3}}
  - {x: 0.995, label: "γ 0.995", set: {training.ppo.n_epochs: 3, training.ppo.gamma: 0.995, reward.shaping_gamma: 0.995}}
  - {x: 0.999, label: "γ 0.999", set: {training.ppo.n_epochs: 3, training.ppo.gamma: 0.999, reward.shaping_gamma: 0.999}}
schemes: [proposed]
seeds: [0, 1, 2]
presets:
  smoke: {points: [0.99, 0.999], seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 1000000}}
answer: |
  The discount is not what stops proposed. Paired over the same seeds' evaluation
  episodes (`python studies/learning_curves.py --study ppo-gamma` writes the paired table
  and `results/benchmarks/ppo_gamma.png`):

  | point | satisfaction [95 %] | − γ 0.99 [95 %] | first failure, − γ 0.99 (slots) [95 %] | UAV failures per episode | last 20 % of training |
  |---|---|---|---|---|---|
  | γ 0.99 (the specification's) | {{ ci @summary x=0.99 scheme=proposed }} |  |  | {{ avg @csv x=0.99 col=uav_failures fmt=.1f }} | {{ cell ../benchmarks/ppo_gamma_summary.csv gamma=0.99 col=late_satisfaction }} |
  | γ 0.995 | {{ ci @summary x=0.995 scheme=proposed }} | {{ ci ../benchmarks/ppo_gamma_paired.csv gamma=0.995 metric=mean_satisfaction col=difference fmt=+.3f }} | {{ ci ../benchmarks/ppo_gamma_paired.csv gamma=0.995 metric=first_failure_slot col=difference fmt=+.1f }} | {{ avg @csv x=0.995 col=uav_failures fmt=.1f }} | {{ cell ../benchmarks/ppo_gamma_summary.csv gamma=0.995 col=late_satisfaction }} |
  | γ 0.999 | {{ ci @summary x=0.999 scheme=proposed }} | {{ ci ../benchmarks/ppo_gamma_paired.csv gamma=0.999 metric=mean_satisfaction col=difference fmt=+.3f }} | {{ ci ../benchmarks/ppo_gamma_paired.csv gamma=0.999 metric=first_failure_slot col=difference fmt=+.1f }} | {{ avg @csv x=0.999 col=uav_failures fmt=.1f }} | {{ cell ../benchmarks/ppo_gamma_summary.csv gamma=0.999 col=late_satisfaction }} |

  Every UAV still fails in every episode, no sooner or later, and the learning curves
  coincide: a longer horizon alone does not make the critic price the battery within 1 M
  steps. A diagnostic only, since the specification fixes γ = 0.99. The γ 0.99 point is
  ppo-epochs' 3-epoch point, byte for byte.
