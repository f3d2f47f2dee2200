scene:
  x_max: 500.0
  y_max: 500.0
  h_min: 100.0
  h_max: 150.0
  duration: 200.0
  dt: 1.0
  n_uavs: 3
obstacles:
  h_obs: 120.0
  n_cylinders: 2
  cylinder_radius:
  - 20.0
  - 50.0
  n_rectangles: 3
  rect_half_side:
  - 20.0
  - 60.0
users:
  n_users: 30
  indoor_fraction: 0.2
  layout_seed: 2018
  layout: fixed
  classes:
  - name: low
    lam: 6.0
    target_mbps: 2.0
    prob: 0.5
  - name: medium
    lam: 8.0
    target_mbps: 3.0
    prob: 0.3
  - name: high
    lam: 12.0
    target_mbps: 4.0
    prob: 0.2
  switch_prob: 0.01
  shaping_c: 8.0
kinematics:
  a_max: 5.0
  v_max: 20.0
  d_min: 3.0
energy:
  p_blade: 59.03
  p_induced: 79.07
  v0: 3.6
  u_tip: 120.0
  drag_ratio: 0.6
  air_density: 1.225
  solidity: 0.05
  rotor_area: 0.503
  battery_j: 20000.0
  climb: none
  weight_n: 20.0
channel:
  rho_db: -30.0
  path_loss_exp: 2.2
  rician_k: 10.0
  block_loss_db: 10.0
  noise_dbm: -65.0
  bandwidth_hz: 1000000.0
  p_max_dbm: 30.0
  antennas_x: 4
  antennas_y: 4
  spectrum: orthogonal
  model: rician-upa
  options: {}
beamforming:
  method: zf-wf
  options: {}
  solver: exact
  tolerance: 1.0e-09
  regularization: 1.0e-10
  capacity: null
  free_anchor: none
reward:
  kappa0: 0.5
  kappa1: 0.2
  kappa2: 0.2
  kappa3: 0.2
  kappa4: 1.0
  kappa5: 0.02
  kappa6: 0.02
  d_safe: 10.0
  distance_unit: 10.0
  shaping: 0.5
  shaping_margin: 20.0
  shaping_gamma: 0.99
  energy_shaping: 0.0
  failure_cost: 0.0
  shaping_dead: drop
action:
  motion: true
  motion_mode: acceleration
  motion_options: {}
  cruise_speed_range: 0.5
  association: anchored
  assoc_scale_db: 10.0
training:
  total_steps: 200000
  n_envs: 64
  eval_episodes: 20
  eval_policy: mean
  checkpoint_every: 20000
  normalize_reward: true
  ppo:
    learning_rate: 0.0005
    gamma: 0.99
    batch_size: 256
    n_steps: 32
    n_epochs: 10
    gae_lambda: 0.95
    clip_range: 0.2
    target_kl: null
    lr_schedule: linear
    ent_coef: 0.0
    log_std_init: -1.0
    log_std_init_association: null
    use_sde: false
    net_arch:
    - 256
    - 128
    policy: mlp
    policy_options: {}
    per_uav_ids: true
    value_epochs: null
    motion_std_final: null
  ddpg:
    learning_rate: 0.0005
    gamma: 0.99
    batch_size: 256
    buffer_size: 50000
    learning_starts: 1000
    train_freq: 1
    utd_ratio: 0.25
    tau: 0.005
    ou_sigma: 0.2
    ou_theta: 0.15
    net_arch:
    - 256
    - 128
  residual:
    motion: 0.5
    association: 1.0
  curriculum:
    battery_start: 1.0
    until: 0.5
  plan_search:
    popsize: 16
    episodes: 16
    sigma_m: 10.0
    violation_cost: 0.01
    failure_cost: 0.05
  imitation:
    rounds: 5
    episodes: 64
    epochs: 20
    batch_size: 256
    learning_rate: 0.001
    log_std: -1.5
    critic_steps: 100000
    expert_rematch: true
heuristic:
  seed: 2018
  kmeans_iters: 10
  orbit_radius: 20.0
  orbit_spare: 1.05
  grid_half: 100.0
  grid_step: 10.0
  n_orbit_samples: 6
  ascent_sweeps: 2
  mc_top: 20
  mc_samples: 4
  restarts: 1
  obstacle_margin: 12.0
  boundary_margin: 10.0
  alt_margin: 4.0
  cruise_clearance: 10.0
  uav_separation: 10.0
  lookahead: 1.0
  arrive_tol: 8.0
  transit_decel: 2.0
  kz: 0.7
  vz_max: 6.0
  repulse_range: 15.0
  energy_reserve_j: 150.0
  altitude_edge: 3.0
  altitude_step: 1.0
  ceiling_margin: 2.0
  vertical_separation: 6.0
  footprint_standoff: 6.0
  repulse_speed: 4.0
  wall_margin: 1.5
  rematch: false
seed: 2
