"""Typed configuration (docs/model.md §8.1–8.7). Every default here is mirrored, with its unit, in
``experiments/default.yaml``; derived quantities are properties, never stored keys."""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from uavsim.registry import BEAMFORMERS, CHANNEL_MODELS, MOTION_ACTIONS, POLICY_NETWORKS

PosFloat = Annotated[float, Field(gt=0)]
NonNegFloat = Annotated[float, Field(ge=0)]
Range = Annotated[tuple[PosFloat, PosFloat], Field(strict=False)]


class _Strict(BaseModel):
    """Unknown keys, NaN/inf and type coercion (e.g. from strings) are rejected."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False, strict=True)


class SceneConfig(_Strict):
    x_max: PosFloat = 500.0
    y_max: PosFloat = 500.0
    h_min: PosFloat = 100.0
    h_max: PosFloat = 150.0
    duration: PosFloat = 200.0
    dt: PosFloat = 1.0
    n_uavs: Annotated[int, Field(ge=1, le=64)] = 3

    @model_validator(mode="after")
    def _check(self) -> SceneConfig:
        if self.h_min >= self.h_max:
            raise ValueError("scene.h_min must be below scene.h_max")
        if self.dt > self.duration:
            raise ValueError("scene.dt must not exceed scene.duration")
        slots = self.duration / self.dt
        if abs(slots - round(slots)) > 1e-9 * slots:
            raise ValueError(f"scene.duration / scene.dt = {slots:.4g} slots is not a whole number")
        return self

    @property
    def n_slots(self) -> int:
        """Slots per episode, T/δt (the paper's EL = 500 contradicts this; docs/model.md §8.1)."""
        return round(self.duration / self.dt)


class ObstacleConfig(_Strict):
    h_obs: PosFloat = 120.0
    n_cylinders: Annotated[int, Field(ge=0, le=50)] = 2
    cylinder_radius: Range = (20.0, 50.0)
    n_rectangles: Annotated[int, Field(ge=0, le=50)] = 3
    rect_half_side: Range = (20.0, 60.0)

    @field_validator("cylinder_radius", "rect_half_side", mode="before")
    @classmethod
    def _ordered(cls, v: object) -> tuple[float, float]:
        if not isinstance(v, list | tuple) or len(v) != 2:
            raise ValueError("must be a [low, high] pair")
        if any(isinstance(x, bool) or not isinstance(x, int | float) for x in v):
            raise ValueError("must be a [low, high] pair of numbers")
        if v[0] > v[1]:
            raise ValueError("range must be [low, high] with low <= high")
        return (float(v[0]), float(v[1]))

    @property
    def n_obstacles(self) -> int:
        return self.n_cylinders + self.n_rectangles


class UrgencyClass(_Strict):
    name: str
    lam: PosFloat  # 1/(Mbit/s)
    target_mbps: PosFloat
    prob: Annotated[float, Field(ge=0, le=1)]


def _default_classes() -> list[UrgencyClass]:
    return [
        UrgencyClass(name="low", lam=6.0, target_mbps=2.0, prob=0.5),
        UrgencyClass(name="medium", lam=8.0, target_mbps=3.0, prob=0.3),
        UrgencyClass(name="high", lam=12.0, target_mbps=4.0, prob=0.2),
    ]


class UsersConfig(_Strict):
    n_users: Annotated[int, Field(ge=1, le=1000)] = 30
    indoor_fraction: Annotated[float, Field(ge=0, le=1)] = 0.2
    layout_seed: Annotated[int, Field(ge=0)] = 2018
    layout: Literal["fixed", "per-episode"] = "fixed"
    classes: list[UrgencyClass] = Field(default_factory=_default_classes, min_length=1)
    switch_prob: Annotated[float, Field(ge=0, le=1)] = 0.01
    shaping_c: PosFloat = 8.0

    @model_validator(mode="after")
    def _check(self) -> UsersConfig:
        total = sum(c.prob for c in self.classes)
        if not math.isclose(total, 1.0, abs_tol=1e-9):
            raise ValueError(f"urgency class probabilities must sum to 1 (they sum to {total:g})")
        return self

    @property
    def n_indoor(self) -> int:
        return round(self.indoor_fraction * self.n_users)


class KinematicsConfig(_Strict):
    a_max: PosFloat = 5.0
    v_max: PosFloat = 20.0
    d_min: PosFloat = 3.0


class EnergyConfig(_Strict):
    """Zeng et al. 2019 rotary-wing model; docs/model.md §8.3 fixes the swapped Table II labels."""

    p_blade: PosFloat = 59.03  # P0, W
    p_induced: PosFloat = 79.07  # Pi, W
    v0: PosFloat = 3.6  # mean rotor induced velocity in hover, m/s
    u_tip: PosFloat = 120.0  # m/s
    drag_ratio: PosFloat = 0.6  # d0
    air_density: PosFloat = 1.225  # kg/m³
    solidity: PosFloat = 0.05  # s
    rotor_area: PosFloat = 0.503  # m²
    battery_j: PosFloat = 20_000.0  # E_UAV, J
    # none: the paper's horizontal model fed the 3-D speed; linear: plus W·max(v_z, 0)
    climb: Literal["none", "linear"] = "none"
    weight_n: PosFloat = 20.0  # W, N (Zeng et al. 2019), used by climb: linear


class ChannelConfig(_Strict):
    rho_db: float = -30.0  # channel power gain at 1 m, dB
    path_loss_exp: Annotated[float, Field(ge=1.5, le=6)] = 2.2
    rician_k: NonNegFloat = 10.0  # ς, linear
    block_loss_db: NonNegFloat = 10.0
    noise_dbm: float = -65.0
    bandwidth_hz: PosFloat = 1e6
    p_max_dbm: Annotated[float, Field(ge=-60, le=90)] = 30.0
    antennas_x: Annotated[int, Field(ge=1, le=32)] = 4
    antennas_y: Annotated[int, Field(ge=1, le=32)] = 4
    spectrum: Literal["orthogonal", "shared"] = "orthogonal"
    # a registered channel model (uavsim.registry.CHANNEL_MODELS): rician-upa, or a
    # plugin's, whose own parameters are ``options``
    model: Annotated[str, Field(min_length=1)] = "rician-upa"
    options: dict[str, Any] = Field(default_factory=dict)

    _model = field_validator("model")(lambda v: CHANNEL_MODELS.check_name(v))

    @model_validator(mode="after")
    def _options(self) -> ChannelConfig:
        CHANNEL_MODELS.check_options(self.model, self.options)
        return self

    @property
    def n_antennas(self) -> int:
        """N_r = A_x·A_y."""
        return self.antennas_x * self.antennas_y

    @property
    def noise_w(self) -> float:
        return 10 ** ((self.noise_dbm - 30) / 10)

    @property
    def p_max_w(self) -> float:
        return 10 ** ((self.p_max_dbm - 30) / 10)

    @property
    def rho_lin(self) -> float:
        return 10 ** (self.rho_db / 10)


class BeamformingConfig(_Strict):
    # a registered beamformer (uavsim.registry.BEAMFORMERS): zf-wf, zf-sat, equal,
    # equal-ones, free, or a plugin's, whose own parameters are ``options``
    method: str = "zf-wf"
    options: dict[str, Any] = Field(default_factory=dict)

    _method = field_validator("method")(lambda v: BEAMFORMERS.check_name(v))

    @model_validator(mode="after")
    def _options(self) -> BeamformingConfig:
        BEAMFORMERS.check_options(self.method, self.options)
        return self

    solver: Literal["exact", "bisection"] = "exact"
    tolerance: Annotated[float, Field(gt=0, lt=1)] = 1e-9  # ε / P_max
    regularization: Annotated[float, Field(ge=0, lt=1)] = 1e-10  # δ relative to mean Gram diag
    capacity: Annotated[int, Field(ge=1)] | None = None  # K_n; None means K_n = N_r
    # free beams (pure-ppo) only: what the zero action means. none: the action is the
    # matrix itself (the paper's); steering: it is added to each served UD's LoS steering
    # vector first, so the zero action gives equal's beams (beyond the paper)
    free_anchor: Literal["none", "steering"] = "none"

    @model_validator(mode="after")
    def _anchor(self) -> BeamformingConfig:
        if self.free_anchor != "none" and self.method != "free":
            raise ValueError(
                f"free_anchor: {self.free_anchor} applies to method free only "
                f"(method is {self.method}); remove it or set method: free"
            )
        return self


class RewardConfig(_Strict):
    """Reward weights (docs/model.md §8.6); distances are measured in units of ``distance_unit``."""

    kappa0: NonNegFloat = 0.5  # flat cost per violating UAV-slot
    kappa1: NonNegFloat = 0.2  # boundary overshoot²
    kappa2: NonNegFloat = 0.2  # cylinder depth²
    kappa3: NonNegFloat = 0.2  # rectangle depth²
    kappa4: NonNegFloat = 1.0  # UAV-UAV proximity
    kappa5: NonNegFloat = 0.02  # bonus near a cylinder that holds a served UD
    kappa6: NonNegFloat = 0.02  # bonus near a rectangle that holds a served UD
    d_safe: PosFloat = 10.0  # m
    distance_unit: PosFloat = 10.0  # m
    shaping: NonNegFloat = 0.5  # weight of potential-based boundary shaping (0: off)
    shaping_margin: PosFloat = 20.0  # m, band along the box faces where Φ < 0
    shaping_gamma: Annotated[float, Field(gt=0, le=1)] = 0.99  # γ of F = γΦ(s') − Φ(s)
    # weight of the potential-based energy shaping (beyond the paper; 0: off), same γ
    energy_shaping: NonNegFloat = 0.0
    # beyond the paper: a cost per UAV that fails in the slot (0: off), so that a failure
    # is felt when it happens and not only as the satisfaction it loses afterwards
    failure_cost: NonNegFloat = 0.0
    # a failed UAV's term in the boundary potential Φ: drop (0 from its failure on, so
    # a UAV that dies near a face gains γΦ' − Φ > 0: dying pays) or keep (it hovers where
    # it failed and keeps its term, so dying never pays)
    shaping_dead: Literal["drop", "keep"] = "drop"


class ActionConfig(_Strict):
    motion: bool = True  # False: UAVs never move (the `fixed` scheme)
    # acceleration: the action is a/a_max (docs/model.md §8.2). velocity: the action is a commanded
    # velocity v/v_max that the autopilot tracks with a = (v_cmd − v)/δt, ‖a‖ ≤ a_max.
    # cruise: (turn, speed, climb) about a level flight at the energy-optimal speed V*
    # (physics.kinematics.cruise_acceleration), tracked the same way (beyond the paper).
    # a registered motion action (uavsim.registry.MOTION_ACTIONS): acceleration,
    # velocity, cruise, or a plugin's, whose own parameters are ``motion_options``
    motion_mode: str = "acceleration"
    motion_options: dict[str, Any] = Field(default_factory=dict)

    _motion_mode = field_validator("motion_mode")(lambda v: MOTION_ACTIONS.check_name(v))
    # cruise: the horizontal speed is V*·(1 + cruise_speed_range·u_speed); 0 fixes it at V*
    cruise_speed_range: Annotated[float, Field(ge=0, le=1)] = 0.5
    association: Literal["anchored", "raw", "gain"] = "anchored"
    assoc_scale_db: PosFloat = 10.0  # ± range of the policy's score adjustment

    @model_validator(mode="after")
    def _options(self) -> ActionConfig:
        MOTION_ACTIONS.check_options(self.motion_mode, self.motion_options)
        return self


class PPOConfig(_Strict):
    learning_rate: PosFloat = 5e-4
    gamma: Annotated[float, Field(gt=0, le=1)] = 0.99
    batch_size: Annotated[int, Field(ge=8)] = 256
    n_steps: Annotated[int, Field(ge=8)] = 32  # rollout length per env
    n_epochs: Annotated[int, Field(ge=1)] = 10
    gae_lambda: Annotated[float, Field(ge=0, le=1)] = 0.95
    clip_range: Annotated[float, Field(gt=0, lt=1)] = 0.2
    target_kl: Annotated[float, Field(gt=0)] | None = None  # stop an update's epochs beyond it
    lr_schedule: Literal["constant", "linear"] = "linear"  # linear: learning_rate → 0
    ent_coef: NonNegFloat = 0.0
    log_std_init: float = -1.0  # initial log std of the Gaussian policy
    log_std_init_association: float | None = None  # for the association part; None: same
    use_sde: bool = False  # generalised state-dependent exploration (gSDE)
    net_arch: list[Annotated[int, Field(ge=1)]] = Field(default_factory=lambda: [256, 128])
    # mlp: one MLP on the flat observation (the paper); per-uav: one actor shared by every
    # UAV, on its own state, pooled UD and UAV context (beyond the paper)
    # a registered network (uavsim.registry.POLICY_NETWORKS), or a plugin's, whose own
    # parameters are ``policy_options``
    policy: str = "mlp"
    policy_options: dict[str, Any] = Field(default_factory=dict)
    per_uav_ids: bool = True  # per-uav: the UAV index is an input (breaks UAV symmetry)
    # beyond the paper (uavsim.runner.ppo_variants): the critic's epochs per update (None:
    # n_epochs; more: value-only epochs after the joint ones), and the acceleration
    # entries' std scheduled linearly from exp(log_std_init) to this value, not learned
    value_epochs: Annotated[int, Field(ge=1)] | None = None
    motion_std_final: PosFloat | None = None

    _policy = field_validator("policy")(lambda v: POLICY_NETWORKS.check_name(v))

    @model_validator(mode="after")
    def _options(self) -> PPOConfig:
        POLICY_NETWORKS.check_options(self.policy, self.policy_options)
        if self.value_epochs is not None and self.value_epochs < self.n_epochs:
            raise ValueError(
                f"value_epochs ({self.value_epochs}) must be at least n_epochs "
                f"({self.n_epochs}): the critic takes part in every joint epoch"
            )
        if self.motion_std_final is not None and self.use_sde:
            raise ValueError("motion_std_final schedules a plain Gaussian's std; not with use_sde")
        return self


class DDPGConfig(_Strict):
    learning_rate: PosFloat = 5e-4
    gamma: Annotated[float, Field(gt=0, le=1)] = 0.99
    batch_size: Annotated[int, Field(ge=8)] = 256
    buffer_size: Annotated[int, Field(ge=100)] = 50_000
    learning_starts: Annotated[int, Field(ge=0)] = 1_000
    train_freq: Annotated[int, Field(ge=1)] = 1  # slots (per env) between update phases
    utd_ratio: Annotated[float, Field(gt=0, le=16)] = 1.0  # gradient updates per env step
    tau: Annotated[float, Field(gt=0, le=1)] = 0.005
    ou_sigma: PosFloat = 0.2
    ou_theta: PosFloat = 0.15
    net_arch: list[Annotated[int, Field(ge=1)]] = Field(default_factory=lambda: [256, 128])


class ResidualConfig(_Strict):
    """Scales of a residual learner's corrections (schemes with a base controller)."""

    motion: Annotated[float, Field(ge=0, le=2)] = 0.5  # of the ±1 acceleration action
    association: Annotated[float, Field(ge=0, le=2)] = 1.0  # of the ±1 score adjustment


class CurriculumConfig(_Strict):
    """A curriculum over the battery during training (beyond the paper; evaluation always
    uses energy.battery_j). Each training episode starts with battery_start × battery_j,
    the factor moving linearly to 1 over the first ``until`` of total_steps."""

    battery_start: Annotated[float, Field(gt=0, le=10)] = 1.0  # 1: no curriculum
    until: Annotated[float, Field(gt=0, le=1)] = 0.5  # fraction of training


class PlanSearchConfig(_Strict):
    """The black-box plan search of ``plan-search`` (CMA-ES over heuristic-sat's orbit
    centres). A generation scores ``popsize`` candidates on the same ``episodes`` fitting
    episodes; ``total_steps`` buys total_steps // (popsize·episodes·slots) generations."""

    popsize: Annotated[int, Field(ge=2, le=256)] = 16
    episodes: Annotated[int, Field(ge=1, le=256)] = 16  # fitting episodes per candidate
    sigma_m: Annotated[float, Field(gt=0, le=200)] = 10.0  # initial search step, metres
    violation_cost: Annotated[float, Field(ge=0)] = 0.01  # per violating UAV-slot and episode
    failure_cost: Annotated[float, Field(ge=0)] = 0.05  # per failed UAV and episode


PosInt = Annotated[int, Field(ge=1)]
NonNegInt = Annotated[int, Field(ge=0)]


class HeuristicConfig(_Strict):
    """Tuning of the heuristic controller (schemes/heuristic.py): of ``heuristic``,
    ``heuristic-sat`` and every scheme built on it (plan-search's plans, residual-sat's
    base, imitation-sat's expert). Metres, seconds and m/s unless stated."""

    # the planner's own generator (never the simulator's streams): the k-means++
    # initialisation of restart i uses seed + i, and the Monte-Carlo scores draw their
    # fading from default_rng(seed), the same draws for every candidate
    seed: NonNegInt = 2018
    kmeans_iters: PosInt = 10
    orbit_radius: PosFloat = 20.0  # guidance radius R, raised to ≥ orbit_spare·v*²/a_max
    orbit_spare: Annotated[float, Field(ge=1)] = 1.05  # centripetal headroom of the orbit at v*
    grid_half: PosFloat = 100.0  # candidate orbit centres within ±grid_half of the cluster centre
    grid_step: PosFloat = 10.0
    n_orbit_samples: PosInt = 6  # orbit points averaged when scoring a candidate
    ascent_sweeps: PosInt = 2  # coordinate-ascent sweeps over the UAVs
    mc_top: NonNegInt = 20  # candidates re-scored by Monte Carlo (0: i.i.d. model only)
    mc_samples: NonNegInt = 4  # fading draws per orbit point in the Monte-Carlo score
    restarts: PosInt = 1  # k-means seeds tried; the plan with the best modelled score wins
    obstacle_margin: NonNegFloat = 12.0  # orbit clearance from footprints below H_obs + alt_margin
    boundary_margin: NonNegFloat = 10.0  # orbit clearance from the area edges
    alt_margin: NonNegFloat = 4.0  # altitudes this far above H_obs count as above the obstacles
    cruise_clearance: NonNegFloat = 10.0  # transit altitude above H_obs when the path is blocked
    uav_separation: NonNegFloat = 10.0  # extra horizontal gap between orbits at similar height
    lookahead: NonNegFloat = 1.0  # slots ahead at which the guidance field is evaluated
    arrive_tol: PosFloat = 8.0  # |r − R| below this latches the orbit phase
    transit_decel: PosFloat = 2.0  # m/s² used to slow down towards the orbit
    kz: PosFloat = 0.7  # altitude-hold gain, 1/s
    vz_max: PosFloat = 6.0  # vertical speed limit of the altitude hold
    repulse_range: NonNegFloat = 15.0  # UAV–UAV repulsion starts below this distance
    energy_reserve_j: NonNegFloat = 150.0  # kept back when choosing the transit speed
    altitude_edge: NonNegFloat = 3.0  # orbit and cruise altitudes keep this far inside the band
    altitude_step: NonNegFloat = 1.0  # the "above the obstacles" altitude: clear altitude + this…
    ceiling_margin: NonNegFloat = 2.0  # …but at least this far below H_max
    vertical_separation: NonNegFloat = 6.0  # two orbits this far apart in height never conflict
    footprint_standoff: NonNegFloat = 6.0  # a climbing UAV slows to stop this far from a footprint
    repulse_speed: NonNegFloat = 4.0  # m/s: repulsion velocity between two UAVs at zero distance
    wall_margin: NonNegFloat = 1.5  # commanded velocities let a UAV stop this far short of a face
    # match the hover points to the UAVs again every slot (from where they are), not only
    # at the start: imitation-sat's expert, whose labels then depend on the state alone
    rematch: bool = False


class ImitationConfig(_Strict):
    """The warm start of a scheme with an expert (beyond the paper): behaviour cloning of
    the expert's actions, DAgger rounds on the states the cloned policy visits, then PPO
    with the actor frozen until the critic has learnt the cloned policy's returns."""

    rounds: Annotated[int, Field(ge=1, le=50)] = 5  # data rounds: 1 by the expert + DAgger
    episodes: Annotated[int, Field(ge=1)] = 64  # episodes per round (in batches of n_envs)
    epochs: Annotated[int, Field(ge=1)] = 20  # passes over the aggregated data per round
    batch_size: Annotated[int, Field(ge=8)] = 256
    learning_rate: PosFloat = 1e-3  # Adam's, for the cloning loss
    log_std: float = -1.5  # the Gaussian's log std while cloning and at the start of PPO
    critic_steps: Annotated[int, Field(ge=0)] = 100_000  # PPO env steps with the actor frozen
    # the expert matches its hover points to the UAVs every slot (heuristic.rematch), so
    # that what it asks on the states the clone visits depends on those states alone
    expert_rematch: bool = True


class TrainingConfig(_Strict):
    total_steps: Annotated[int, Field(ge=1)] = 200_000  # env steps, all envs together
    n_envs: Annotated[int, Field(ge=1, le=1024)] = 64  # scenarios stepped together (batched env)
    eval_episodes: Annotated[int, Field(ge=1)] = 20
    # how a trained Gaussian policy acts in evaluation: its mean action (deterministic), or
    # a sample of it, as in training (noise from each episode's own stream)
    eval_policy: Literal["mean", "sample"] = "mean"
    checkpoint_every: Annotated[int, Field(ge=1)] = 20_000  # env steps
    normalize_reward: bool = True  # SB3 VecNormalize running reward scaling
    ppo: PPOConfig = PPOConfig()
    ddpg: DDPGConfig = DDPGConfig()
    residual: ResidualConfig = ResidualConfig()
    curriculum: CurriculumConfig = CurriculumConfig()
    plan_search: PlanSearchConfig = PlanSearchConfig()
    imitation: ImitationConfig = ImitationConfig()


class Config(_Strict):
    """The whole run: the simulated world, the agent interface and the training budget."""

    scene: SceneConfig = SceneConfig()
    obstacles: ObstacleConfig = ObstacleConfig()
    users: UsersConfig = UsersConfig()
    kinematics: KinematicsConfig = KinematicsConfig()
    energy: EnergyConfig = EnergyConfig()
    channel: ChannelConfig = ChannelConfig()
    beamforming: BeamformingConfig = BeamformingConfig()
    reward: RewardConfig = RewardConfig()
    action: ActionConfig = ActionConfig()
    training: TrainingConfig = TrainingConfig()
    heuristic: HeuristicConfig = HeuristicConfig()
    seed: Annotated[int, Field(ge=0, lt=2**32)] = (
        0  # episode seed (UAV starts, fading, urgency changes)
    )

    @model_validator(mode="after")
    def _cross_checks(self) -> Config:
        s, o, u, c = self.scene, self.obstacles, self.users, self.channel
        if not s.h_min < o.h_obs < s.h_max:
            raise ValueError(
                f"obstacles.h_obs = {o.h_obs:g} m must lie strictly inside "
                f"(scene.h_min, scene.h_max) = ({s.h_min:g}, {s.h_max:g}) m"
            )
        cap = self.capacity
        if self.beamforming.method in ("zf-wf", "zf-sat") and cap > c.n_antennas:
            raise ValueError(
                f"beamforming.capacity K_n = {cap} exceeds N_r = {c.n_antennas}: "
                "zero-forcing needs K_n <= N_r"
            )
        if u.n_indoor > 0 and o.n_obstacles == 0:
            raise ValueError(
                "users.indoor_fraction > 0 needs at least one obstacle "
                "(set users.indoor_fraction=0 or add obstacles)"
            )
        side = min(s.x_max, s.y_max)
        too_big_cyl = o.n_cylinders > 0 and 2 * o.cylinder_radius[1] >= side
        too_big_rect = o.n_rectangles > 0 and 2 * o.rect_half_side[1] >= side
        if too_big_cyl or too_big_rect:
            raise ValueError(
                "obstacles.cylinder_radius / obstacles.rect_half_side: the largest obstacle "
                f"does not fit in the {s.x_max:g}×{s.y_max:g} m area (scene.x_max, scene.y_max)"
            )
        r_mean = sum(o.cylinder_radius) / 2
        w_mean = sum(o.rect_half_side) / 2
        used = o.n_cylinders * math.pi * r_mean**2 + o.n_rectangles * 4 * w_mean**2
        if used > 0.5 * s.x_max * s.y_max:
            raise ValueError(
                "obstacles.n_cylinders / obstacles.n_rectangles: obstacles cannot fit, their "
                "mean footprints cover over half of the area "
                "(fewer or smaller obstacles, or a larger area)"
            )
        if self.training.ppo.policy == "per-uav" and self.beamforming.method == "free":
            raise ValueError(
                "training.ppo.policy: per-uav has no head for free beams "
                "(beamforming.method=free); use policy mlp"
            )
        per_uav = (s.x_max * s.y_max) / s.n_uavs
        if s.n_uavs > 1 and per_uav < (4 * self.kinematics.d_min) ** 2:
            raise ValueError(
                f"scene.n_uavs: {s.n_uavs} UAVs do not fit in the area at kinematics.d_min spacing"
            )
        return self

    @property
    def capacity(self) -> int:
        """K_n, the most UDs one UAV serves (defaults to N_r, ZF's limit)."""
        cap = self.beamforming.capacity
        return self.channel.n_antennas if cap is None else cap
