# Why does pure-ppo learn nothing, and does the zero action's meaning matter? Trained for
# 500 K steps its satisfaction stays at 0.02, what random actions in its action space
# give, because a random complex matrix per UAV points every beam in a random direction
# (SINR ≪ 1 for every UD) and the observation carries no channel state from which to
# find better ones. The paper's Pure-PPO embeds the beams in the action "without any
# prior knowledge or beamforming optimization"; the specification anchors the policy's
# association scores to the channel gain for the same reason (a raw score is not
# learnable). Point 1 anchors the beams the same way: the action is added to each served
# UD's line-of-sight steering vector before the power scaling
# (beamforming.free_anchor: steering), so the zero action is equal's geometric beams and
# the policy reshapes a beam instead of having to find one; still no ZF and no
# water-filling. One change against pure-ppo's defaults (point 0), 3 seeds × 500 K steps
# (pure-ppo's quick budget), validation episodes, beside random actions in the same
# action space (random with free beams: what an untrained policy scores).
# Run:
#   uavsim sweep experiments/studies/pure-ppo-beams.yaml --preset quick --results results/quick
title: "pure-ppo: free beams, and free beams anchored to the line of sight"
label: "free beams"
split: validation
points:
  - {x: 0, label: "the action is the matrix (paper)", set: {}}
  - {x: 1, label: "the action reshapes LoS steering", set: {beamforming.free_anchor: steering}}
schemes: [pure-ppo, random]
seeds: [0, 1, 2]
presets:
  smoke:
    seeds: [0]
    set: {training.n_envs: 2, training.ppo.n_steps: 40}
    scheme_set: {random: {beamforming.method: free}}
  quick:
    set: {training.total_steps: 500000}
    scheme_seeds: {random: [0]}
    scheme_set: {random: {beamforming.method: free}}
answer: |
  pure-ppo learns nothing beyond random actions. With the paper's free beams it scores
  {{ ci @summary x=0 scheme=pure-ppo }} after 500 K steps, and uniformly random actions in
  the same action space score {{ ci @summary x=0 scheme=random }}. Its policy is pinned
  against the box ({{ avg @csv x=0 scheme=pure-ppo col=viol_boundary fmt=.0f }} boundary
  violations per episode) and its action std never leaves its initial value (from
  {{ min sweeps/pure-ppo-beams/pure-ppo/x0-s*/diagnostics.csv col=std fmt=.4f }} to
  {{ max sweeps/pure-ppo-beams/pure-ppo/x0-s*/diagnostics.csv col=std fmt=.4f }} over every
  update of every seed): the KL stop that keeps the log-ratio over its 1,635 dimensions finite ends each
  update early (SB3's n_updates in `RUN/diagnostics.csv`), and a random direction for each of 16 antennas leaves every UD at SINR ≪ 1,
  where no small change of one beam changes any satisfaction.

  Anchoring the beams to the line of sight changes it by
  {{ ci @points x=1 scheme=pure-ppo metric=mean_satisfaction }}, to
  {{ ci @summary x=1 scheme=pure-ppo }}, against {{ ci @summary x=1 scheme=random }} for
  uniformly random actions with the same anchor (wider noise than the policy's). The
  gain is the anchor's (equal's geometric beams), not learning: the training curve starts
  at {{ avg sweeps/pure-ppo-beams/pure-ppo/x1-s*/curve.csv episode=1 col=mean_satisfaction }}
  in its first logged episode and ends at
  {{ avg sweeps/pure-ppo-beams/pure-ppo/x1-s*/curve.csv episode=39 col=mean_satisfaction }}
  (means over seeds), and every UAV still fails
  ({{ avg @csv x=1 scheme=pure-ppo col=uav_failures fmt=.0f }} per episode). The paper's
  Pure-PPO cannot be reproduced with its network and budget either way; the anchor is
  kept as an option (`beamforming.free_anchor`), not as pure-ppo's default.
