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
answer: |
  Nor is the delay of the energy signal what stops proposed. The shaping
  (`reward.energy_shaping`, model.md §2) charges power drawn above the budget that lasts
  to the end of the episode in the slot it is drawn, and a failure at once. Paired over
  the same seeds' evaluation episodes (`python studies/learning_curves.py --study
  energy-shaping`):

  | point | satisfaction [95 %] | − no shaping [95 %] | first failure, − no shaping (slots) [95 %] | UAV failures per episode | last 20 % of training |
  |---|---|---|---|---|---|
  | no energy shaping | {{ ci @summary x=0 scheme=proposed }} |  |  | {{ avg @csv x=0 col=uav_failures fmt=.1f }} | {{ cell ../benchmarks/energy_shaping_summary.csv energy_shaping=0 col=late_satisfaction }} |
  | w = 5 | {{ ci @summary x=5 scheme=proposed }} | {{ ci ../benchmarks/energy_shaping_paired.csv energy_shaping=5 metric=mean_satisfaction col=difference fmt=+.3f }} | {{ ci ../benchmarks/energy_shaping_paired.csv energy_shaping=5 metric=first_failure_slot col=difference fmt=+.1f }} | {{ avg @csv x=5 col=uav_failures fmt=.1f }} | {{ cell ../benchmarks/energy_shaping_summary.csv energy_shaping=5 col=late_satisfaction }} |
  | w = 20 | {{ ci @summary x=20 scheme=proposed }} | {{ ci ../benchmarks/energy_shaping_paired.csv energy_shaping=20 metric=mean_satisfaction col=difference fmt=+.3f }} | {{ ci ../benchmarks/energy_shaping_paired.csv energy_shaping=20 metric=first_failure_slot col=difference fmt=+.1f }} | {{ avg @csv x=20 col=uav_failures fmt=.1f }} | {{ cell ../benchmarks/energy_shaping_summary.csv energy_shaping=20 col=late_satisfaction }} |

  Every UAV still fails in every episode, and no later. At w = 20 three UAVs drawing
  115 W (the 8 M-step policies' mean, `results/benchmarks/energy_gap.csv`) lose about
  0.05 reward per slot to the shaping, a tenth of the satisfaction they earn, so the
  signal is not too weak to see. Being potential-based, it cannot change the optimal
  policy, only how soon the critic's errors about the battery stop misleading the
  advantages. That it changes nothing suggests that the critic already prices the
  battery about as well as the shaping would, and that what is missing is a policy that
  finds the cruise: accelerations with Gaussian noise on them, chosen slot by slot,
  rarely hold the max-endurance speed for long (the PPO review later measured this:
  sampled policies fly faster and fail later than their mean). The w = 0 point is
  ppo-epochs' 3-epoch point, byte for byte (the option off changes no bit).
