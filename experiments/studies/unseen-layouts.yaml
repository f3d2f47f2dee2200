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
answer: |
  A clone of the planner trained across layouts does not carry it to maps it has not
  seen. On a new layout every test episode (the sweep's own evaluation) the clone scores
  {{ ci @summary x=0 scheme=imitation-sat }}, where on its own map the per-UAV clone
  scores {{ ci sweeps/imitation-shared.validation.summary.csv x=0 scheme=imitation-sat }}
  (imitation-shared, validation episodes). On the five fixed layouts of
  `studies/unseen_layouts.py` it is above heuristic on
  {{ count studies/unseen-layouts/paired.csv reference=heuristic verdict=above }} of them
  and below it on {{ count studies/unseen-layouts/paired.csv reference=heuristic verdict=below }};
  heuristic and heuristic-sat plan each map without training:

  | layout seed | imitation-sat (trained across layouts) | heuristic | heuristic-sat | − heuristic | − heuristic-sat |
  |---|---|---|---|---|---|
  | 2018 | {{ ci studies/unseen-layouts/summary.csv layout=2018 scheme=imitation-sat }} | {{ ci studies/unseen-layouts/summary.csv layout=2018 scheme=heuristic }} | {{ ci studies/unseen-layouts/summary.csv layout=2018 scheme=heuristic-sat }} | {{ ci studies/unseen-layouts/paired.csv layout=2018 scheme=imitation-sat reference=heuristic }} | {{ ci studies/unseen-layouts/paired.csv layout=2018 scheme=imitation-sat reference=heuristic-sat }} |
  | 1 | {{ ci studies/unseen-layouts/summary.csv layout=1 scheme=imitation-sat }} | {{ ci studies/unseen-layouts/summary.csv layout=1 scheme=heuristic }} | {{ ci studies/unseen-layouts/summary.csv layout=1 scheme=heuristic-sat }} | {{ ci studies/unseen-layouts/paired.csv layout=1 scheme=imitation-sat reference=heuristic }} | {{ ci studies/unseen-layouts/paired.csv layout=1 scheme=imitation-sat reference=heuristic-sat }} |
  | 2 | {{ ci studies/unseen-layouts/summary.csv layout=2 scheme=imitation-sat }} | {{ ci studies/unseen-layouts/summary.csv layout=2 scheme=heuristic }} | {{ ci studies/unseen-layouts/summary.csv layout=2 scheme=heuristic-sat }} | {{ ci studies/unseen-layouts/paired.csv layout=2 scheme=imitation-sat reference=heuristic }} | {{ ci studies/unseen-layouts/paired.csv layout=2 scheme=imitation-sat reference=heuristic-sat }} |
  | 3 | {{ ci studies/unseen-layouts/summary.csv layout=3 scheme=imitation-sat }} | {{ ci studies/unseen-layouts/summary.csv layout=3 scheme=heuristic }} | {{ ci studies/unseen-layouts/summary.csv layout=3 scheme=heuristic-sat }} | {{ ci studies/unseen-layouts/paired.csv layout=3 scheme=imitation-sat reference=heuristic }} | {{ ci studies/unseen-layouts/paired.csv layout=3 scheme=imitation-sat reference=heuristic-sat }} |
  | 4 | {{ ci studies/unseen-layouts/summary.csv layout=4 scheme=imitation-sat }} | {{ ci studies/unseen-layouts/summary.csv layout=4 scheme=heuristic }} | {{ ci studies/unseen-layouts/summary.csv layout=4 scheme=heuristic-sat }} | {{ ci studies/unseen-layouts/paired.csv layout=4 scheme=imitation-sat reference=heuristic }} | {{ ci studies/unseen-layouts/paired.csv layout=4 scheme=imitation-sat reference=heuristic-sat }} |

  Every UAV of the clone fails on every layout
  ({{ avg studies/unseen-layouts/summary.csv scheme=imitation-sat col=uav_failures fmt=.1f }}
  failures per episode over the five), the planners' none. plan-search, fitted per map,
  is in `paired.csv` beside them (2 seeds: too few for a verdict).

  The planner's actions on a map depend on a plan made at t = 0 from that map (cluster
  centres, hover points matched to the UAVs, the orbit phase); the observation carries
  the UDs' positions but no obstacle geometry and no plan, so one network must learn
  the whole planning step for every map from its cloned samples. A policy that must be
  retrained for each map is a planner: this one does not carry over, so learning adds
  nothing across maps here yet. What would: the plan (each UAV's hover point) or the
  obstacles in the observation, and more cloning data across maps.
