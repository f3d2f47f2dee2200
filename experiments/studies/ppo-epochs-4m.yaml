# Second follow-up of ppo-epochs.yaml: at 3 epochs per update `proposed`
# was still rising at 2 M steps (ppo-epochs-plateau.yaml, criterion +0.013 to +0.030). Does
# it plateau by 4 M, and where? 3 seeds, new runs (the linear lr decays over the budget).
# Run: uavsim sweep experiments/studies/ppo-epochs-4m.yaml --preset quick --results results/benchmarks
# The learning curves and the figure: python studies/learning_curves.py --study ppo-epochs-4m
label: epochs per PPO update
title: "3 epochs per update, to 4 M steps"
points:
  - {x: 3, label: "3 epochs, to 4 M steps", set: {training.ppo.n_epochs: 3}}
schemes: [proposed]
seeds: [0, 1, 2]
presets:
  smoke: {seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 4000000}}
answer: |
  proposed at 3 epochs per update, trained for 4 M steps, scores
  {{ ci @summary x=3 scheme=proposed }}, with
  {{ max @csv col=viol_boundary fmt=.2f }} boundary and
  {{ max @csv col=viol_obstacle fmt=.2f }} obstacle violations per episode at most (per
  seed), and every UAV still fails ({{ avg @csv col=uav_failures fmt=.1f }} per episode,
  the first near slot {{ avg @csv col=first_failure_slot fmt=.0f }}). Over the last
  20 % of training the curve averages {{ cell ../benchmarks/ppo_epochs_4m_summary.csv n_epochs=3 col=late_satisfaction }}
  (seeds {{ cell ../benchmarks/ppo_epochs_4m_summary.csv n_epochs=3 col=late_min }} to
  {{ cell ../benchmarks/ppo_epochs_4m_summary.csv n_epochs=3 col=late_max }}); the median approx KL per
  update is {{ median ../benchmarks/sweeps/ppo-epochs-4m/proposed/x3-s*/diagnostics.csv col=approx_kl fmt=.3f }} and the critic's explained variance
  {{ median ../benchmarks/sweeps/ppo-epochs-4m/proposed/x3-s*/diagnostics.csv col=explained_variance fmt=.2f }}. A run took
  {{ cell ../benchmarks/ppo_epochs_4m_summary.csv n_epochs=3 col=wall_time_s fmt=.0f }} s on average.
  `python studies/learning_curves.py --study ppo-epochs-4m` draws the curves
  (`results/benchmarks/ppo_epochs_4m.png`) and checks the plateau criterion per seed.
