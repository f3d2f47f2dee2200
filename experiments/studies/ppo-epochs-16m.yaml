# Fourth follow-up of ppo-epochs.yaml: at 3 epochs per update `proposed`
# was still rising at 8 M steps (ppo-epochs-8m.yaml, criterion +0.006 to +0.020, 0.667
# [0.631, 0.702] against heuristic's 0.821). Does doubling the budget again close the gap,
# or plateau? A pilot of 2 seeds (the CPU of one session: about 2.4 CPU-h), new runs (the
# linear lr decays over the budget); seed 2 was added in a later session (about 1.2 CPU-h),
# so that the plateau budget of the next regeneration rests on 3 seeds.
# Run: uavsim sweep experiments/studies/ppo-epochs-16m.yaml --preset quick --results results/benchmarks --workers 2
# The learning curves and the figure: python studies/learning_curves.py --study ppo-epochs-16m
label: epochs per PPO update
title: "3 epochs per update, to 16 M steps"
points:
  - {x: 3, label: "3 epochs, to 16 M steps", set: {training.ppo.n_epochs: 3}}
schemes: [proposed]
seeds: [0, 1, 2]
presets:
  smoke: {seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 16000000}}
answer: |
  proposed at 3 epochs per update, trained for 16 M steps, scores
  {{ ci @summary x=3 scheme=proposed }}, with
  {{ max @csv col=viol_boundary fmt=.2f }} boundary and
  {{ max @csv col=viol_obstacle fmt=.2f }} obstacle violations per episode at most (per
  seed), and every UAV still fails ({{ avg @csv col=uav_failures fmt=.1f }} per episode,
  the first near slot {{ avg @csv col=first_failure_slot fmt=.0f }}). Over the last
  20 % of training the curve averages {{ cell ../benchmarks/ppo_epochs_16m_summary.csv n_epochs=3 col=late_satisfaction }}
  (seeds {{ cell ../benchmarks/ppo_epochs_16m_summary.csv n_epochs=3 col=late_min }} to
  {{ cell ../benchmarks/ppo_epochs_16m_summary.csv n_epochs=3 col=late_max }}); the median approx KL per
  update is {{ median ../benchmarks/sweeps/ppo-epochs-16m/proposed/x3-s*/diagnostics.csv col=approx_kl fmt=.3f }} and the critic's explained variance
  {{ median ../benchmarks/sweeps/ppo-epochs-16m/proposed/x3-s*/diagnostics.csv col=explained_variance fmt=.2f }}. A run took
  {{ cell ../benchmarks/ppo_epochs_16m_summary.csv n_epochs=3 col=wall_time_s fmt=.0f }} s on average.
  `python studies/learning_curves.py --study ppo-epochs-16m` draws the curves
  (`results/benchmarks/ppo_epochs_16m.png`) and checks the plateau criterion per seed.
