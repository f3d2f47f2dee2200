# uavsim default configuration: every default of the specification (docs/model.md §8) with its unit.
# Derived values (N_r = antennas_x·antennas_y, slots = duration/dt, linear noise and
# power) are computed by the code and must not be written here.
# Override any key from the command line: --set channel.p_max_dbm=35

scene:
  x_max: 500.0          # m, area width
  y_max: 500.0          # m, area depth
  h_min: 100.0          # m, lowest UAV altitude
  h_max: 150.0          # m, highest UAV altitude
  duration: 200.0       # s, mission length T (one episode)
  dt: 1.0               # s, slot length δt
  n_uavs: 3             # N

obstacles:
  h_obs: 120.0                  # m, height of every obstacle, strictly inside (h_min, h_max)
  n_cylinders: 2                # I
  cylinder_radius: [20.0, 50.0] # m, radius ~ U[low, high]
  n_rectangles: 3               # J
  rect_half_side: [20.0, 60.0]  # m, each half-side ~ U[low, high]

users:
  n_users: 30             # K
  indoor_fraction: 0.2    # fraction of UDs placed inside obstacles
  layout_seed: 2018       # seeds obstacles, UD positions and initial urgency
  layout: fixed           # fixed | per-episode (new layout every episode)
  classes:                # urgency classes: lam in 1/(Mbit/s), target in Mbit/s, prob drawn
    - {name: low, lam: 6.0, target_mbps: 2.0, prob: 0.5}
    - {name: medium, lam: 8.0, target_mbps: 3.0, prob: 0.3}
    - {name: high, lam: 12.0, target_mbps: 4.0, prob: 0.2}
  switch_prob: 0.01       # per UD and slot, probability of redrawing the class
  shaping_c: 8.0          # C of the satisfaction sigmoid (paper: C > 7)

kinematics:
  a_max: 5.0    # m/s², acceleration limit
  v_max: 20.0   # m/s, speed limit
  d_min: 3.0    # m, minimum UAV–UAV distance

energy:
  p_blade: 59.03     # W, blade-profile power P0
  p_induced: 79.07   # W, induced hover power Pi
  v0: 3.6            # m/s, mean rotor induced velocity in hover
  u_tip: 120.0       # m/s, rotor blade tip speed
  drag_ratio: 0.6    # d0, fuselage drag ratio
  air_density: 1.225 # kg/m³, ρ
  solidity: 0.05     # s, rotor solidity
  rotor_area: 0.503  # m², A
  battery_j: 20000.0 # J, E_UAV
  climb: none        # none | linear (adds W·max(v_z, 0): climbing costs, descending is free)
  weight_n: 20.0     # N, UAV weight W for climb: linear (Zeng et al. 2019)

channel:
  rho_db: -30.0          # dB, channel power gain at 1 m
  path_loss_exp: 2.2     # β
  rician_k: 10.0         # ς, linear Rician factor of an unblocked link
  block_loss_db: 10.0    # dB, extra loss of a link crossing an obstacle (NLoS)
  noise_dbm: -65.0       # dBm, σ² over the band
  bandwidth_hz: 1000000.0 # Hz, B0 per UAV
  p_max_dbm: 30.0        # dBm, P_max per UAV
  antennas_x: 4          # A_x
  antennas_y: 4          # A_y
  spectrum: orthogonal   # orthogonal | shared (co-channel UAVs interfere)
  model: rician-upa      # channel model: rician-upa (docs/model.md §8.4) or a registered plugin
  options: {}            # a plugin channel model's own parameters

beamforming:
  # zf-wf | zf-sat (satisfaction-aware power) | equal (constant-modulus beams steered to
  # each UD's line of sight, no CSI) | equal-ones (identical all-ones beams) | free (Pure-PPO)
  method: zf-wf
  solver: exact          # exact | bisection (Algorithm 1); equal to within tolerance
  tolerance: 1.0e-9      # ε / P_max of the bisection
  regularization: 1.0e-10 # δ of H Hᴴ + δI, relative to its mean diagonal
  options: {}            # a plugin beamformer's own parameters
  capacity: null         # K_n, UDs per UAV; null means N_r
  free_anchor: none      # free beams only: the zero action's beams (none, or steering: equal's)

reward:
  kappa0: 0.5       # per violating UAV-slot
  kappa1: 0.2       # per (boundary overshoot / distance_unit)²
  kappa2: 0.2       # per (cylinder depth / distance_unit)²
  kappa3: 0.2       # per (rectangle depth / distance_unit)²
  kappa4: 1.0       # UAV–UAV proximity, times exp(-d/d_min) when d < d_min
  kappa5: 0.02      # bonus near a cylinder holding an associated UD, times exp(-gap/d_safe)
  kappa6: 0.02      # same for a rectangle
  d_safe: 10.0      # m
  distance_unit: 10.0 # m
  shaping: 0.5        # potential-based shaping near the box faces, F = γΦ(s') − Φ(s) (0: off)
  shaping_margin: 20.0 # m, band along each face (at most a quarter of the box side)
  shaping_gamma: 0.99 # γ of the shaping; set it to the learner's discount
  energy_shaping: 0.0 # potential-based shaping on each UAV's energy shortfall, same γ (0: off; beyond the paper)
  failure_cost: 0.0  # reward cost per UAV that fails in the slot (0: off; beyond the paper)
  shaping_dead: drop # a failed UAV's boundary-potential term: drop (0 from its failure on) or keep

action:
  motion: true             # false: UAVs stay where they start (fixed scheme)
  motion_mode: acceleration # acceleration (a/a_max, the specification's) | velocity (tracked v_cmd/v_max)
                           # | cruise (turn, speed, climb about level flight at V*)
  motion_options: {}       # a plugin motion action's own parameters
  cruise_speed_range: 0.5  # cruise: speed V*·(1 ± this); 0 fixes it at V*
  association: anchored    # anchored (gain dB + adjustment) | raw (policy only) | gain (no adjustment)
  assoc_scale_db: 10.0     # dB, ± range of the policy's association adjustment

training:
  total_steps: 200000      # env steps over all envs (1,000 episodes of 200 slots)
  n_envs: 64               # scenarios stepped together by the batched env (the rollout-shape study)
  eval_episodes: 20        # evaluation episodes (seeds disjoint from training)
  checkpoint_every: 20000  # env steps between checkpoints
  normalize_reward: true   # scale rewards by a running return std (SB3 VecNormalize)
  ppo:
    learning_rate: 0.0005
    gamma: 0.99
    batch_size: 256
    n_steps: 32            # rollout length per env (n_steps·n_envs divisible by batch_size)
    n_epochs: 10
    gae_lambda: 0.95
    clip_range: 0.2
    target_kl: null        # early-stop an update's epochs past this KL (null: never)
    lr_schedule: linear    # constant | linear (learning_rate decays linearly to 0 over the run; the ppo-tuning study)
    ent_coef: 0.0
    log_std_init: -1.0     # initial log std of the Gaussian policy (std 0.37 of the ±1 range)
    log_std_init_association: null  # initial log std of the association adjustments (null: same)
    use_sde: false         # generalised state-dependent exploration (gSDE) instead of white noise
    net_arch: [256, 128]
    policy: mlp            # mlp (the paper) | per-uav (one actor shared by every UAV)
    policy_options: {}     # a plugin network's own parameters
    per_uav_ids: true      # per-uav: the UAV index is an input (breaks UAV symmetry)
    value_epochs: null     # beyond the paper: critic epochs per update (null: n_epochs; more: value-only epochs after them)
    motion_std_final: null # beyond the paper: the acceleration std scheduled linearly from exp(log_std_init) to this (null: learned)
  ddpg:
    learning_rate: 0.0005
    gamma: 0.99
    batch_size: 256
    buffer_size: 50000
    learning_starts: 1000
    train_freq: 1          # slots (per env) between update phases
    utd_ratio: 1.0         # update-to-data ratio: gradient updates per env step collected
    tau: 0.005
    ou_sigma: 0.2
    ou_theta: 0.15
    net_arch: [256, 128]
  residual:                # schemes that learn a correction to a base controller
    motion: 0.5            # scale of the ±1 acceleration correction (of a_max)
    association: 1.0       # scale of the ±1 association-score correction (of assoc_scale_db)
  curriculum:              # beyond the paper; evaluation always uses energy.battery_j
    battery_start: 1.0     # training episodes start with this × battery_j (1: no curriculum) …
    until: 0.5             # … moving linearly to 1 over this fraction of total_steps
  plan_search:             # plan-search only (beyond the paper): CMA-ES over heuristic-sat's orbit centres
    popsize: 16            # candidates per generation
    episodes: 16           # fitting episodes, the same for every candidate (common random numbers)
    sigma_m: 10.0          # initial step of the search, metres
    violation_cost: 0.01   # score = mean satisfaction − this × violating UAV-slots per episode …
    failure_cost: 0.05     # … − this × failed UAVs per episode
  eval_policy: mean        # a Gaussian policy evaluates by its mean action | sample (as in training)
  imitation:               # imitation-sat only (beyond the paper): warm start by cloning heuristic-sat
    rounds: 5              # data rounds: the first flown by the expert, the rest DAgger (by the clone)
    episodes: 64           # episodes per round (whole batches of n_envs)
    epochs: 20             # passes of the cloning loss over all data so far, per round
    batch_size: 256
    learning_rate: 0.001   # Adam's, for the cloning loss
    log_std: -1.5          # the Gaussian's log std while cloning and at the start of PPO
    critic_steps: 100000   # PPO env steps with the actor frozen (the critic learns first)
    expert_rematch: true   # the expert matches hover points to the UAVs every slot (heuristic.rematch)

heuristic:                 # the heuristic controller (heuristic, heuristic-sat, plan-search, residual-sat, imitation-sat)
  seed: 2018               # the planner's own generator: k-means++ restarts, Monte-Carlo fading
  kmeans_iters: 10
  orbit_radius: 20.0       # m, guidance radius, raised to ≥ orbit_spare·v*²/a_max (19.9 m)
  orbit_spare: 1.05        # centripetal headroom of the orbit at v*
  grid_half: 100.0         # m, candidate orbit centres within ± this of the cluster centre …
  grid_step: 10.0          # … every this many metres
  n_orbit_samples: 6       # orbit points averaged when scoring a candidate
  ascent_sweeps: 2         # coordinate-ascent sweeps over the UAVs
  mc_top: 20               # candidates re-scored by Monte Carlo (0: i.i.d. model only)
  mc_samples: 4            # fading draws per orbit point in the Monte-Carlo score
  restarts: 1              # k-means seeds tried; the best modelled plan wins
  obstacle_margin: 12.0    # m, orbit clearance from footprints below H_obs + alt_margin
  boundary_margin: 10.0    # m, orbit clearance from the area edges
  alt_margin: 4.0          # m, altitudes this far above H_obs count as above the obstacles
  cruise_clearance: 10.0   # m, transit altitude above H_obs when the path is blocked
  uav_separation: 10.0     # m, extra horizontal gap between two orbits at similar height
  lookahead: 1.0           # slots ahead at which the guidance field is evaluated
  arrive_tol: 8.0          # m, |r − R| below this latches the orbit phase
  transit_decel: 2.0       # m/s², used to slow down towards the orbit
  kz: 0.7                  # 1/s, altitude-hold gain
  vz_max: 6.0              # m/s, vertical speed limit of the altitude hold
  repulse_range: 15.0      # m, UAV–UAV repulsion starts below this distance
  energy_reserve_j: 150.0  # J kept back when choosing the transit speed
  altitude_edge: 3.0       # m, orbit and cruise altitudes keep this far inside (H_min, H_max)
  altitude_step: 1.0       # m, the "above the obstacles" altitude: clear altitude + this …
  ceiling_margin: 2.0      # m, … but at least this far below H_max
  vertical_separation: 6.0 # m, two orbits this far apart in height never conflict
  footprint_standoff: 6.0  # m, a climbing UAV slows to stop this far from a footprint
  repulse_speed: 4.0       # m/s, repulsion velocity between two UAVs at zero distance
  wall_margin: 1.5         # m, commanded velocities let a UAV stop this far short of a face
  rematch: false           # match hover points to the UAVs every slot, not only at the start

seed: 0   # training seed (< 2**32): policy init, UAV starts, fading, urgency changes
