# Re-check on validation episodes of the ppo-epochs study (read from test episodes before
# the split existed): proposed at 10 epochs (its default) against 3 epochs, 3 seeds at its
# quick plateau budget of 1 M steps. One change (training.ppo.n_epochs). Decides the
# epoch count of proposed (and the schemes built on its learner) in protocol v2. Run:
#   uavsim sweep experiments/studies/ppo-epochs-validation.yaml --preset quick --results results/quick
title: "Re-check on validation episodes: 10 against 3 PPO epochs (proposed, 1 M steps)"
label: "epochs per PPO update"
split: validation
points:
  - {x: 10, label: "10 epochs (default)", set: {training.ppo.n_epochs: 10}}
  - {x: 3, label: "3 epochs", set: {training.ppo.n_epochs: 3}}
schemes: [proposed]
seeds: [0, 1, 2]
presets:
  smoke: {seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 1000000}}
