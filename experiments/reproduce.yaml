# What `uavsim reproduce --preset P` trains and evaluates on the default scenario
# (Fig. 4a, 4b, 11 and the evaluation table). Seeds per scheme; `default` for the rest.
schemes: [proposed, pure-ppo, ddpg, equal-bf, proposed-sat, proposed-shared, fixed, heuristic, random]
presets:
  smoke:
    seeds: {proposed: [0, 1, 2], default: [0]}
  quick:
    seeds: {proposed: [0, 1, 2], proposed-shared: [0, 1, 2], pure-ppo: [0, 1], ddpg: [0, 1], default: [0]}
  paper:
    seeds: {default: [0, 1, 2]}
