# Issue 9, item 4, follow-up of ppo-epochs.yaml: at 3 epochs per update `proposed` had not
# plateaued by 1 M steps (criterion +0.011 to +0.030). Where does it plateau, and at what
# level? 3 epochs trained for 2 M steps (3 seeds; new runs, not continuations: the linear lr
# decays over the whole budget), for the budget of the regeneration that would adopt 3 epochs.
# Run: uavsim sweep experiments/studies/ppo-epochs-plateau.yaml --preset quick --results results/benchmarks
# The learning curves and the figure: python studies/learning_curves.py --study ppo-epochs-plateau
label: epochs per PPO update
title: "3 epochs per update, to 2 M steps"
points:
  - {x: 3, label: "3 epochs, to 2 M steps", set: {training.ppo.n_epochs: 3}}
schemes: [proposed]
seeds: [0, 1, 2]
presets:
  smoke: {seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 2000000}}
