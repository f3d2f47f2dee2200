# imitation-sat (beyond the paper, issue "a neural policy that beats the planner"): does
# a policy cloned from heuristic-sat (behaviour cloning + 4 DAgger rounds, its critic
# trained first with the actor frozen for 100 K steps) hold the planner's score without
# the planner, and does PPO fine-tuning keep or improve it? Point 0 stops after one PPO
# rollout with the actor still frozen (the clone itself), point 1 fine-tunes it for the
# 100 K steps after the critic's 100 K.
# 3 seeds, validation episodes, beside heuristic-sat (the expert).
# Run:
#   uavsim sweep experiments/studies/imitation-warmstart.yaml --preset quick --results results/quick
title: "imitation-sat: the clone of heuristic-sat, and PPO fine-tuning from it"
label: "imitation-sat budget"
split: validation
points:
  - {x: 0, label: "the clone", set: {training.total_steps: 2048}}
  - {x: 1, label: "clone + 100 K critic + 100 K PPO steps", set: {}}
schemes: [imitation-sat, heuristic-sat]
seeds: [0, 1, 2]
presets:
  smoke:
    points: [1]
    seeds: [0]
    set: {training.imitation.rounds: 2, training.imitation.episodes: 2}
  quick:
    set: {training.total_steps: 200000}
    scheme_seeds: {heuristic-sat: [0]}
