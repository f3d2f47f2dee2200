# imitation-sat (beyond the paper): does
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
answer: |
  A warm start by imitation into the specification's flat actor does not carry the planner's score.
  The clone (5 rounds of 64 episodes: 1 expert round, 4 DAgger rounds) scores
  {{ ci @summary x=0 scheme=imitation-sat }} against the expert's
  {{ ci @summary x=0 scheme=heuristic-sat }}: every UAV fails
  ({{ avg @csv x=0 scheme=imitation-sat col=uav_failures fmt=.0f }} per episode, the first
  near slot {{ avg @csv x=0 scheme=imitation-sat col=first_failure_slot fmt=.0f }}), with
  {{ min @csv x=0 scheme=imitation-sat col=viol_boundary fmt=.0f }}–{{ max @csv x=0 scheme=imitation-sat col=viol_boundary fmt=.0f }}
  boundary and {{ min @csv x=0 scheme=imitation-sat col=viol_obstacle fmt=.0f }}–{{ max @csv x=0 scheme=imitation-sat col=viol_obstacle fmt=.0f }}
  obstacle violations per episode across seeds. Fine-tuning changes it by
  {{ ci @points x=1 scheme=imitation-sat metric=mean_satisfaction }} in satisfaction and
  {{ ci @points x=1 scheme=imitation-sat metric=violations fmt=+.0f }} violations per episode.
  What each run's `warmstart.csv` shows: while the expert flies, the states are the
  planner's and its episodes keep its score with no failure; as soon as the clone flies
  (round 1) it fails every UAV, and the cloning loss on the growing DAgger data rises
  from the expert's states to the clone's own: the memoryless [256, 128] MLP cannot fit
  the expert's labels on the states it reaches itself. The planner's actions depend on a
  plan made at t = 0 (cluster centres, matched hover points, the latched orbit phase)
  that the observation does not carry. Re-matching the hover points every slot
  (`training.imitation.expert_rematch`, on) makes the labels a function of the state, but
  not one this network learns from 64 K samples. The per-UAV actor shared by every UAV
  is what the next study (imitation-shared) tries.
