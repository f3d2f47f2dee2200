# Fig. 6: mean satisfaction vs the number of UDs K (layout seed 2018 for every K),
# K = 10–50.
figure: fig6
label: number of UDs $K$
key: users.n_users
values: [10, 20, 30, 40, 50]
schemes: [proposed, residual-sat, plan-search, pure-ppo, ddpg, equal-bf, fixed, heuristic, heuristic-sat, random]
seeds: [0, 1, 2]
presets:
  smoke: {values: [10, 20], seeds: [0], schemes: [proposed, fixed, heuristic, random]}
  # quick (issue 11): every point; 3 training seeds of proposed and plan-search (the
  # learned scheme of issue 10), 1 of the paper's other learned baselines (pure-ppo, ddpg,
  # equal-bf; their cost), 1 of each scheme that does not learn (seeds change nothing for
  # them); 150 K steps per PPO run, issue 11's floor, and DDPG at utd 0.05, for cost
  # (uavsim reproduce --preset quick --dry-run). At 150 K `proposed` has not reached its
  # plateau (criterion +0.023 at the default point against < 0.01 at 1 M steps, and 0.484
  # against 0.531 mean satisfaction): the sweeps compare schemes at that budget.
  # residual-sat runs in --preset paper only: at 150 K steps × 3 seeds it stayed within
  # ±0.002 of heuristic-sat at all 30 sweep points (commit 22e58ad), for 1.9 CPU-h (--dry-run).
  quick:
    schemes: [proposed, plan-search, pure-ppo, ddpg, equal-bf, fixed, heuristic, heuristic-sat, random]
    seeds: [0, 1, 2]
    scheme_seeds: {pure-ppo: [0], ddpg: [0], equal-bf: [0], fixed: [0], heuristic: [0], heuristic-sat: [0], random: [0]}
    set: {training.total_steps: 150000, training.ddpg.utd_ratio: 0.05}
    # plan-search (issue 10's best learned scheme): 8 candidates × 8 fitting episodes per
    # generation, 11 generations in the 150 K steps (pilot, 2 seeds at the default point:
    # 0.954 and 0.955, against 0.955 for 16 × 16 × 20 generations; heuristic-sat 0.952)
    scheme_set: {plan-search: {training.plan_search.popsize: 8, training.plan_search.episodes: 8}}
  # paper: 3 seeds of every scheme at the paper's 200 K steps, and the learned schemes
  # that need more at the default scenario's paper budget (experiments/reproduce.yaml;
  # a test keeps the two the same)
  paper:
    scheme_set:
      proposed: {training.total_steps: 1000000}
      residual-sat: {training.total_steps: 1000000}
      plan-search: {training.total_steps: 1024000}
      pure-ppo: {training.total_steps: 500000}
