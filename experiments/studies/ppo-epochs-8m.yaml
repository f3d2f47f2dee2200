# Issue 9, item 4, third follow-up of ppo-epochs.yaml: at 3 epochs per update `proposed`
# was still rising at 4 M steps (ppo-epochs-4m.yaml, criterion +0.018 to +0.024). Does it
# plateau by 8 M, and where? The budget the next full regeneration needs if it adopts 3
# epochs. 3 seeds, new runs (the linear lr decays over the budget).
# Run: uavsim sweep experiments/studies/ppo-epochs-8m.yaml --preset quick --results results/benchmarks
# The learning curves and the figure: python studies/learning_curves.py --study ppo-epochs-8m
label: epochs per PPO update
title: "3 epochs per update, to 8 M steps"
points:
  - {x: 3, label: "3 epochs, to 8 M steps", set: {training.ppo.n_epochs: 3}}
schemes: [proposed]
seeds: [0, 1, 2]
presets:
  smoke: {seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 8000000}}
