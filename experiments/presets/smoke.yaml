# smoke: seconds per scheme, for CI and for checking an install. Not a result.
scene:
  duration: 20.0          # s: 20-slot episodes
training:
  total_steps: 320        # env steps over all envs
  n_envs: 2
  eval_episodes: 2
  checkpoint_every: 160
  ppo:
    n_steps: 40
    batch_size: 40
    n_epochs: 2
  ddpg:
    buffer_size: 1000
    learning_starts: 40
    batch_size: 32
    utd_ratio: 0.25
  plan_search:            # plan-search: 2 generations of 4 candidates × 2 episodes
    popsize: 4
    episodes: 2
