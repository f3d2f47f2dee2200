# paper: the paper's budget, 1,000 episodes of 200 slots (SPEC §7).
training:
  total_steps: 200000
  n_envs: 64
  eval_episodes: 20
  checkpoint_every: 20000
  ddpg:
    utd_ratio: 1.0
