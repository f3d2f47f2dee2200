# What `uavsim reproduce --preset P` trains and evaluates on the default scenario
# (Fig. 4a, 4b, 11 and the evaluation table). Seeds and step budgets per scheme;
# `default` for the rest. Budgets (issue 10): `proposed` to its plateau (1 M steps: the
# last 20 % of the curve above the preceding 20 % by < 0.01; at 500 K two of three seeds
# still rose by 0.022 and 0.011, results/quick/studies/proposed-500k), residual-sat to 1 M and
# its purely learned counterpart shared-sat to 500 K (quick); the other learning schemes
# at the paper's 200 K; plan-search to 1 M (20 CMA-ES generations of 16 candidates ×
# 16 fitting episodes × 200 slots).
schemes: [plan-search, residual-sat, proposed, shared-sat, pure-ppo, ddpg, proposed-sat, proposed-shared, equal-bf, fixed, heuristic, heuristic-sat, random]
presets:
  smoke:
    seeds: {proposed: [0, 1, 2], default: [0]}
  quick:
    seeds: {proposed: [0, 1, 2], pure-ppo: [0, 1], ddpg: [0, 1], equal-bf: [0], proposed-sat: [0, 1, 2], proposed-shared: [0, 1, 2], residual-sat: [0, 1, 2], shared-sat: [0, 1, 2], plan-search: [0, 1, 2], default: [0]}
    steps: {proposed: 1000000, pure-ppo: 500000, residual-sat: 1000000, shared-sat: 500000, plan-search: 1024000, default: 200000}
  paper:
    seeds: {default: [0, 1, 2]}
    steps: {proposed: 1000000, pure-ppo: 500000, residual-sat: 1000000, shared-sat: 1000000, plan-search: 1024000, default: 200000}
