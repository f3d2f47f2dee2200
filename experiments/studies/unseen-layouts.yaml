# Does a neural policy carry over to maps it has never seen? imitation-sat's per-UAV clone
# (the imitation-shared study's x = 0: training.ppo.policy per-uav, the clone itself) is
# trained on a new layout every episode (users.layout: per-episode, each layout seed drawn
# from [0, 2^63), so the five fixed layouts of the evaluation are never trained on, but
# with probability ~1e-15), 3 seeds. studies/unseen_layouts.py then evaluates every
# trained run on the fixed layouts of x = layout seed (2018, the default scenario's, and
# 1–4, those of plan-search-layouts) beside heuristic and heuristic-sat, which plan each
# map without training, and plan-search, fitted per map (plan-search-layouts' runs),
# over the same test episodes. Run:
#   uavsim sweep experiments/studies/unseen-layouts.yaml --preset quick --results results/quick
#   python studies/unseen_layouts.py
title: "imitation-sat's per-UAV clone trained across layouts"
label: "training layouts"
points:
  - {x: 0, label: "a new layout every episode", set: {users.layout: per-episode}}
schemes: [imitation-sat]
seeds: [0, 1, 2]
set: {training.ppo.policy: per-uav, training.total_steps: 2048}
presets:
  smoke:
    seeds: [0]
    set: {training.imitation.rounds: 2, training.imitation.episodes: 2, training.n_envs: 2, training.ppo.n_steps: 40, training.total_steps: 80}
