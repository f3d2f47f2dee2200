# The paper's `proposed` given its best chance within model.md §8.7. One change
# per point to what §7 leaves open (the flat [256, 128] MLP, the action, ZF water-filling,
# lr 5e-4, γ, minibatch 256, GAE and clip stay), 64 envs × 32 steps, 2 seeds, 200 K steps.
# x is only a label. Diagnostics (approx KL, clip fraction, explained variance) are in each
# run's diagnostics.csv. Run:
#   uavsim sweep experiments/studies/ppo-tuning.yaml --preset quick --results results/quick
label: "change to proposed"
title: "PPO tuning of proposed: one change per point"
points:  # label: the point's name on the figure's x axis
  - {x: 0, label: "none", set: {}}                                          # 10 epochs, no KL stop
  - {x: 1, label: "KL stop 0.05", set: {training.ppo.target_kl: 0.05}}     # stop an update's epochs past KL 0.05
  - {x: 2, label: "KL stop 0.015", set: {training.ppo.target_kl: 0.015}}   # … past KL 0.015
  - {x: 3, label: "3 epochs", set: {training.ppo.n_epochs: 3}}             # 3 epochs per update
  - {x: 4, label: "initial std 0.61", set: {training.ppo.log_std_init: -0.5}}  # instead of 0.37
  - {x: 5, label: "linear lr", set: {training.ppo.lr_schedule: linear}}    # lr 5e-4 decaying linearly to 0
  - {x: 6, label: "entropy bonus", set: {training.ppo.ent_coef: 0.01}}     # entropy coefficient 0.01
  # round 2, on top of the best of round 1 (x = 5): fewer epochs, for throughput
  - {x: 7, label: "linear lr, 3 epochs", set: {training.ppo.lr_schedule: linear, training.ppo.n_epochs: 3}}
schemes: [proposed]
seeds: [0, 1]
# the study's reference is the lr schedule of its time (constant); x = 5 chose linear, now the default
set: {training.n_envs: 64, training.ppo.n_steps: 32, training.ppo.lr_schedule: constant}
presets:
  smoke: {points: [0, 1], seeds: [0], set: {training.n_envs: 2, training.ppo.n_steps: 40}}
  quick: {set: {training.total_steps: 200000}}
answer: |
  Why the paper's PPO stops improving, read from SB3's diagnostics (`RUN/diagnostics.csv`,
  medians over every update of both seeds; `uavsim plot diagnostics RUN` draws one run)
  and the final evaluations (means over both seeds and 20 episodes):

  | change to proposed | satisfaction (2 seeds) | approx KL | clip fraction | explained variance | std | boundary / obstacle violations per episode | return per episode |
  |---|---|---|---|---|---|---|---|
  | none (constant lr 5e-4, 10 epochs) | {{ cell @summary x=0 scheme=proposed col=mean }} | {{ median sweeps/ppo-tuning/proposed/x0-s*/diagnostics.csv col=approx_kl fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x0-s*/diagnostics.csv col=clip_fraction fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x0-s*/diagnostics.csv col=explained_variance fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x0-s*/diagnostics.csv col=std fmt=.2f }} | {{ avg @csv x=0 col=viol_boundary fmt=.0f }} / {{ avg @csv x=0 col=viol_obstacle fmt=.0f }} | {{ avg @csv x=0 col=return fmt=.0f }} |
  | KL stop at 0.05 | {{ cell @summary x=1 scheme=proposed col=mean }} | {{ median sweeps/ppo-tuning/proposed/x1-s*/diagnostics.csv col=approx_kl fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x1-s*/diagnostics.csv col=clip_fraction fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x1-s*/diagnostics.csv col=explained_variance fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x1-s*/diagnostics.csv col=std fmt=.2f }} | {{ avg @csv x=1 col=viol_boundary fmt=.0f }} / {{ avg @csv x=1 col=viol_obstacle fmt=.0f }} | {{ avg @csv x=1 col=return fmt=.0f }} |
  | KL stop at 0.015 | {{ cell @summary x=2 scheme=proposed col=mean }} | {{ median sweeps/ppo-tuning/proposed/x2-s*/diagnostics.csv col=approx_kl fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x2-s*/diagnostics.csv col=clip_fraction fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x2-s*/diagnostics.csv col=explained_variance fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x2-s*/diagnostics.csv col=std fmt=.2f }} | {{ avg @csv x=2 col=viol_boundary fmt=.0f }} / {{ avg @csv x=2 col=viol_obstacle fmt=.0f }} | {{ avg @csv x=2 col=return fmt=.0f }} |
  | 3 epochs | {{ cell @summary x=3 scheme=proposed col=mean }} | {{ median sweeps/ppo-tuning/proposed/x3-s*/diagnostics.csv col=approx_kl fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x3-s*/diagnostics.csv col=clip_fraction fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x3-s*/diagnostics.csv col=explained_variance fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x3-s*/diagnostics.csv col=std fmt=.2f }} | {{ avg @csv x=3 col=viol_boundary fmt=.0f }} / {{ avg @csv x=3 col=viol_obstacle fmt=.0f }} | {{ avg @csv x=3 col=return fmt=.0f }} |
  | initial std 0.61 | {{ cell @summary x=4 scheme=proposed col=mean }} | {{ median sweeps/ppo-tuning/proposed/x4-s*/diagnostics.csv col=approx_kl fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x4-s*/diagnostics.csv col=clip_fraction fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x4-s*/diagnostics.csv col=explained_variance fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x4-s*/diagnostics.csv col=std fmt=.2f }} | {{ avg @csv x=4 col=viol_boundary fmt=.0f }} / {{ avg @csv x=4 col=viol_obstacle fmt=.0f }} | {{ avg @csv x=4 col=return fmt=.0f }} |
  | lr 5e-4 decaying linearly to 0 | {{ cell @summary x=5 scheme=proposed col=mean }} | {{ median sweeps/ppo-tuning/proposed/x5-s*/diagnostics.csv col=approx_kl fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x5-s*/diagnostics.csv col=clip_fraction fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x5-s*/diagnostics.csv col=explained_variance fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x5-s*/diagnostics.csv col=std fmt=.2f }} | {{ avg @csv x=5 col=viol_boundary fmt=.0f }} / {{ avg @csv x=5 col=viol_obstacle fmt=.0f }} | {{ avg @csv x=5 col=return fmt=.0f }} |
  | entropy bonus 0.01 | {{ cell @summary x=6 scheme=proposed col=mean }} | {{ median sweeps/ppo-tuning/proposed/x6-s*/diagnostics.csv col=approx_kl fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x6-s*/diagnostics.csv col=clip_fraction fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x6-s*/diagnostics.csv col=explained_variance fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x6-s*/diagnostics.csv col=std fmt=.2f }} | {{ avg @csv x=6 col=viol_boundary fmt=.0f }} / {{ avg @csv x=6 col=viol_obstacle fmt=.0f }} | {{ avg @csv x=6 col=return fmt=.0f }} |
  | linear lr and 3 epochs (round 2) | {{ cell @summary x=7 scheme=proposed col=mean }} | {{ median sweeps/ppo-tuning/proposed/x7-s*/diagnostics.csv col=approx_kl fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x7-s*/diagnostics.csv col=clip_fraction fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x7-s*/diagnostics.csv col=explained_variance fmt=.2f }} | {{ median sweeps/ppo-tuning/proposed/x7-s*/diagnostics.csv col=std fmt=.2f }} | {{ avg @csv x=7 col=viol_boundary fmt=.0f }} / {{ avg @csv x=7 col=viol_obstacle fmt=.0f }} | {{ avg @csv x=7 col=return fmt=.0f }} |

  1. **Each update overshoots.** At the specification's lr 5e-4 with 10 epochs of 8
     minibatches the policy moves by a large approx KL per update (typical PPO runs stay
     near 0.01–0.02), and most samples leave the clip range, so most of each update's
     gradient is clipped away and the 99-dimensional Gaussian random-walks. (The
     association-frozen study later showed that the 90 association dimensions carry most
     of that KL.)
  2. **A KL stop cures the overshoot but starves learning:** SB3 stops the value updates
     with the policy's, so few of an update's epochs run, the critic's explained variance
     falls and the policy learns less. (critic-and-std gives the critic its own epochs.)
  3. **Not an entropy collapse:** the action std stays near its initial value in every
     setting; only the entropy bonus moves it up, without a better score.
  4. **Violation penalties dominate the return:** the episode's satisfaction sum is far
     above its return at the default. The linear schedule, which shrinks the late
     updates, cuts the boundary violations and gives the best satisfaction.
  5. **The energy signal arrives late and weakly:** every UAV of every setting still fails
     (at least {{ min @csv col=uav_failures fmt=.1f }} failures per episode in every run,
     of 3 UAVs): the policy never learns the energy-optimal cruise, whose
     reward only shows late in the episode, as lost satisfaction.

  The linear schedule is adopted as the default (`training.ppo.lr_schedule: linear`,
  re-checked on validation episodes by lr-schedule-validation); the specification's fixed
  values (lr 5e-4, γ, minibatch 256, nets, GAE, clip) are kept.
