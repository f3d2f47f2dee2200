# quick: minutes per scheme on a 2-core laptop-class machine; the committed results.
training:
  total_steps: 100000     # 500 episodes of 200 slots (half the paper's budget)
  n_envs: 64
  eval_episodes: 20
  checkpoint_every: 20000
  ddpg:
    utd_ratio: 0.25       # one gradient update per 4 env steps (documented compromise)
