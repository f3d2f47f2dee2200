"""The batched simulator: B scenarios stepped together with one set of numpy calls.

Pure numpy (no gymnasium): the gymnasium env and the SB3 VecEnv are thin adapters over
:class:`Simulator`. Scenario b draws all of its randomness (UAV starts, fading, urgency
changes, per-episode layouts) from its own generator, so scenario b of a batch and a
single scenario with the same stream produce identical numbers, and the draws never
depend on the actions (common random numbers across schemes).

Slot order: the action moves the UAVs (energy is spent at the slot's mean speed; a UAV
whose battery empties fails), then the UAVs serve from their new positions: association
→ channel → beamforming → SINR → satisfaction → reward; then urgency classes change.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from uavsim.config.models import Config
from uavsim.physics.beamformers import Beamformer, BeamSetup
from uavsim.physics.channel import draw_fading_streams, link_geometry, slot_links
from uavsim.physics.energy import climb_power, energy_optimal_speed, propulsion_power
from uavsim.physics.geometry import (
    cylinder_signed_distance,
    footprint_boxes,
    los_blocked,
    min_pair_distance,
    rect_signed_distance,
    segment_obstacle_depths,
)
from uavsim.physics.kinematics import step_kinematics
from uavsim.physics.motion import MotionAction, MotionSetup
from uavsim.physics.satisfaction import satisfaction
from uavsim.registry import BEAMFORMERS, MOTION_ACTIONS
from uavsim.sim.allocator import keep_freed_memory
from uavsim.sim.layout import (
    Layout,
    sample_layout,
    sample_uav_starts,
    seeded_layout,
    urgency_from_uniform,
)
from uavsim.sim.params import channel_model, channel_params, propulsion_params
from uavsim.sim.phases import Energy, Links, Motion, Service, SlotNoise, Violations
from uavsim.sim.reward import RewardTerms, boundary_potential, compute_reward, energy_potential
from uavsim.sim.service import ServiceSetup, SlotService, serve
from uavsim.sim.view import SimView


def new_stream(seq: np.random.SeedSequence) -> np.random.Generator:
    """The generator of one scenario stream. SFC64 (a small fast chaotic generator that
    passes BigCrush and PractRand) draws the per-slot fading about twice as fast as
    numpy's default PCG64; every stream of the simulator, in training and evaluation,
    is built here."""
    return np.random.Generator(np.random.SFC64(seq))


def make_streams(seed: int, n: int, offset: int = 0) -> list[np.random.Generator]:
    """Independent generators for scenarios ``offset … offset+n−1`` of episode seed ``seed``."""
    return [new_stream(np.random.SeedSequence(seed, spawn_key=(offset + i,))) for i in range(n)]


@dataclass(frozen=True)
class ActionLayout:
    """Where each part of the flat action vector lives (all parts in [−1, 1])."""

    motion: slice
    association: slice
    beams: slice
    size: int


# Per-UAV observation features: position (3, box-normalised), velocity (3, /v_max),
# residual energy (1, /battery), alive (1).
UAV_FEATURES = 8
VIOLATION_KINDS = ("boundary", "obstacle", "collision")  # info["violations"], in this order


class ObsLayout(NamedTuple):
    """The flat observation: [t/T, N × UAV_FEATURES, K × ud_features]. Per UD: position
    (2), urgency one-hot (C), rate (1), satisfaction (1), indoor (1)."""

    n_uavs: int
    n_uds: int
    uav_features: int
    ud_features: int

    @property
    def size(self) -> int:
        """Entries of the flat observation."""
        return 1 + self.n_uavs * self.uav_features + self.n_uds * self.ud_features


class Layouts(NamedTuple):
    """Where each part of the flat observation and the flat action lives: what a policy
    network is built from (``network(layouts, cfg)``)."""

    obs_layout: ObsLayout
    action_layout: ActionLayout


@dataclass
class SimState:
    """The batched state of one slot of B scenarios (N UAVs, K UDs, I cylinders, J
    rectangles): the UAVs' kinematics and batteries, the episode's layout, and what the
    last slot served; what controllers read (through :class:`~uavsim.sim.view.SimView`)."""

    t: int
    q: np.ndarray  # (B, N, 3) m
    v: np.ndarray  # (B, N, 3) m/s
    energy: np.ndarray  # (B, N) J
    failed: np.ndarray  # (B, N) bool
    cylinders: np.ndarray  # (B, I, 3)
    rects: np.ndarray  # (B, J, 4)
    ud: np.ndarray  # (B, K, 2)
    ud_obstacle: np.ndarray  # (B, K) int
    urgency: np.ndarray  # (B, K) int
    rate: np.ndarray  # (B, K) Mbit/s of the last slot
    sat: np.ndarray  # (B, K) satisfaction of the last slot
    serving: np.ndarray  # (B, K) serving UAV of the last slot, −1
    phi: np.ndarray  # (B,) boundary shaping potential Φ of the current state
    phi_energy: np.ndarray  # (B,) energy shaping potential Φ_E of the current state
    battery: float  # J, the episode's battery (energy.battery_j unless a curriculum sets it)


class Simulator:
    """B scenarios of one configuration. ``streams`` gives one generator per scenario.

    Built once from its components (:mod:`uavsim.registry`): the channel model
    (``channel.model``), the beamformer (``beamforming.method``) and the motion action
    (``action.motion_mode``); :meth:`step` calls them and never asks the config for a mode
    by name. Every setting a step needs is read from the config here, once."""

    def __init__(self, cfg: Config, streams: Sequence[np.random.Generator]):
        keep_freed_memory()  # the step's temporaries reuse freed memory (no page faults)
        self.cfg = cfg
        self.rngs = list(streams)
        self.B = len(self.rngs)
        s, c, kin, e, r = cfg.scene, cfg.channel, cfg.kinematics, cfg.energy, cfg.reward
        self.N, self.K = s.n_uavs, cfg.users.n_users
        self.Nr, self.cap = c.n_antennas, cfg.capacity
        self.n_slots = s.n_slots
        self.dt, self.h_obs, self.d_min = s.dt, cfg.obstacles.h_obs, kin.d_min
        self.a_max, self.v_max = kin.a_max, kin.v_max
        self.lo = np.array([0.0, 0.0, s.h_min])
        self.hi = np.array([s.x_max, s.y_max, s.h_max])
        self.chan = channel_params(cfg)
        # the components: the channel model (gains, rows and fading of every link; the
        # heuristic asks it too), the beamformer and the motion action
        self.channel = channel_model(cfg)
        bf = cfg.beamforming
        self.beamformer: Beamformer = BEAMFORMERS.build(
            bf.method, bf.options,
            BeamSetup(
                self.Nr, self.cap, bf.solver, bf.tolerance, bf.regularization, bf.free_anchor
            ),
        )  # fmt: skip
        self.prop = propulsion_params(cfg)
        a = cfg.action
        setup = MotionSetup(
            kin.a_max, kin.v_max, s.dt, self.lo, self.hi, self.prop, a.cruise_speed_range
        )
        self.motion: MotionAction | None = (
            MOTION_ACTIONS.build(a.motion_mode, a.motion_options, setup) if a.motion else None
        )
        self.service = ServiceSetup(
            self.N, self.cap, c.p_max_w, c.noise_w, c.bandwidth_hz, c.spectrum == "shared",
            self.channel, self.beamformer,
        )  # fmt: skip
        self.association_scores = _association_rule(a.association, a.assoc_scale_db)
        self.climb_weight_n = e.weight_n if e.climb == "linear" else None
        self.reward_cfg = r
        # the least propulsion power of the energy shaping, W (at the max-endurance speed)
        self.p_min_w = (
            float(propulsion_power(energy_optimal_speed(self.prop, kin.v_max), self.prop))
            if r.energy_shaping
            else float("nan")
        )
        cls = cfg.users.classes
        self.lam = np.array([k.lam for k in cls])
        self.target = np.array([k.target_mbps for k in cls])
        self.class_probs = np.array([k.prob for k in cls])
        self.switch_prob, self.shaping_c = cfg.users.switch_prob, cfg.users.shaping_c
        self.action_layout = self._action_layout()
        self.fixed_layout = seeded_layout(cfg) if cfg.users.layout == "fixed" else None
        # the battery of the episodes reset from now on, J (a training curriculum may set it;
        # the observation shows the residual energy as a fraction of it)
        self.battery_j = e.battery_j
        self._state: SimState | None = None
        # index helpers for per-scenario gathers: x[self._b_col, idx (B, K)] → (B, K, ...)
        self._b_col = np.arange(self.B)[:, None]
        self._k_row = np.arange(self.K)[None, :]
        self._not_self = ~np.eye(self.N, dtype=bool)
        self._class_onehot = np.eye(len(self.lam))  # row c: the one-hot of urgency class c
        self._boxes: np.ndarray | None = None  # footprint boxes of the current episode
        self.view = SimView(self)  # what controllers see: read-only

    def use_beamformer(self, beamformer: Beamformer) -> None:
        """Serve with ``beamformer`` from now on (a benchmark's stand-in, say)."""
        self.beamformer = beamformer
        self.service = self.service._replace(beamformer=beamformer)

    @property
    def state(self) -> SimState:
        """The batched state of the current slot (set by :meth:`reset`)."""
        if self._state is None:
            raise RuntimeError("the simulator has no state yet: call reset() first")
        return self._state

    # ----------------------------------------------------------------- layout
    def _action_layout(self) -> ActionLayout:
        """Motion (3N), association adjustments (N·K unless ``gain``) and the beamformer's
        own part of the flat action, in this order."""
        a = self.cfg.action
        n_motion = 3 * self.N if a.motion else 0
        n_assoc = self.N * self.K if a.association in ("anchored", "raw") else 0
        n_beams = self.beamformer.action_size(self.N)
        m = slice(0, n_motion)
        s = slice(n_motion, n_motion + n_assoc)
        b = slice(n_motion + n_assoc, n_motion + n_assoc + n_beams)
        return ActionLayout(m, s, b, n_motion + n_assoc + n_beams)

    @property
    def obs_layout(self) -> ObsLayout:
        """Where each part sits in the flat observation (see :meth:`observe`)."""
        return ObsLayout(self.N, self.K, UAV_FEATURES, 5 + len(self.lam))

    @property
    def obs_size(self) -> int:
        """Entries of the flat observation."""
        return self.obs_layout.size

    @property
    def layouts(self) -> Layouts:
        """The observation and action layouts (what a policy network is built from)."""
        return Layouts(self.obs_layout, self.action_layout)

    # ------------------------------------------------------------------ reset
    def reset(self) -> np.ndarray:
        """A new episode in every scenario (its layout, UAV starts from its stream);
        returns the first observation (B, obs_size)."""
        layouts: list[Layout] = [
            self.fixed_layout if self.fixed_layout is not None else sample_layout(self.cfg, r)
            for r in self.rngs
        ]
        starts = np.stack(
            [sample_uav_starts(self.cfg, lay, r) for lay, r in zip(layouts, self.rngs, strict=True)]
        )
        B, N, K = self.B, self.N, self.K
        self._boxes = None
        live = np.ones((B, N), dtype=bool)
        self._state = SimState(
            t=0,
            q=starts,
            v=np.zeros((B, N, 3)),
            energy=np.full((B, N), self.battery_j),
            battery=self.battery_j,
            failed=np.zeros((B, N), dtype=bool),
            cylinders=np.stack([lay.cylinders for lay in layouts]),
            rects=np.stack([lay.rects for lay in layouts]),
            ud=np.stack([lay.ud_xy for lay in layouts]),
            ud_obstacle=np.stack([lay.ud_obstacle for lay in layouts]),
            urgency=np.stack([lay.urgency for lay in layouts]),
            rate=np.zeros((B, K)),
            sat=np.zeros((B, K)),
            serving=-np.ones((B, K), dtype=int),
            phi=boundary_potential(starts, self.lo, self.hi, self.cfg.reward.shaping_margin, live),
            phi_energy=self._energy_potential(
                np.full((B, N), self.battery_j), ~live, self.n_slots, self.battery_j
            ),
        )
        return self.observe()

    # ---------------------------------------------------------------- observe
    def observe(self) -> np.ndarray:
        """Normalised observation (B, obs_size), every entry in [−1, 1] (docs/model.md §8.7)."""
        st = self.state
        B = self.B
        span = self.hi - self.lo
        uav = np.concatenate(
            [
                (st.q - self.lo) / span,
                st.v / self.v_max,
                (st.energy / st.battery)[..., None],
                (~st.failed)[..., None].astype(float),
            ],
            axis=-1,
        )
        onehot = self._class_onehot[st.urgency]
        ud = np.concatenate(
            [
                st.ud / self.hi[:2],
                onehot,
                np.minimum(np.maximum(st.rate / (2 * self.target.max()), 0.0), 1.0)[..., None],
                st.sat[..., None],
                (st.ud_obstacle >= 0)[..., None].astype(float),
            ],
            axis=-1,
        )
        obs = np.concatenate(
            [np.full((B, 1), st.t / self.n_slots), uav.reshape(B, -1), ud.reshape(B, -1)], axis=-1
        )
        return np.minimum(np.maximum(obs, -1.0), 1.0).astype(np.float32)

    # ------------------------------------------------------------------- step
    def step(self, action: np.ndarray) -> tuple[np.ndarray, np.ndarray, bool, dict]:
        """Advance every scenario one slot. action: (B, action_size) in [−1, 1].

        Returns (obs (B, obs_size), reward (B,), done, info) where info holds batched
        arrays (leading axis B) of every reward term, per-UD rate and satisfaction,
        violations by kind, residual energy and failures. The slot runs in named phases
        (each a method returning a small NamedTuple, timed by benchmarks/step_profile.py).
        """
        st = self.state
        act = np.minimum(np.maximum(np.asarray(action, dtype=float).reshape(self.B, -1), -1.0), 1.0)
        noise = self._draw_slot_noise()
        motion = self._move(act)
        energy = self._spend_energy(motion)
        links = self._links(motion.q)
        slot = self._serve(links, act, energy.alive, noise.fading)
        service = self._satisfaction(slot)
        violations = self._violations(motion, energy)
        terms, phi, phi_energy = self._reward(motion, energy, service, violations)
        info = self._info(motion, energy, links, service, violations, terms)
        urgency = np.where(noise.switch, noise.redraw, st.urgency)
        st.t += 1
        st.q, st.v, st.energy, st.failed = motion.q, motion.v, energy.energy, energy.failed
        st.rate, st.sat, st.serving, st.urgency = service.rate, service.sat, slot.serving, urgency
        st.phi, st.phi_energy = phi, phi_energy
        done = st.t >= self.n_slots
        return self.observe(), terms.total, done, info

    def _move(self, act: np.ndarray) -> Motion:
        """Kinematics of the slot (docs/model.md §8.2) under the motion action; failed UAVs stay
        frozen, and without a motion action (``action.motion: false``) no UAV moves."""
        st = self.state
        if self.motion is None:
            zero = np.zeros((self.B, self.N))
            return Motion(st.q, st.q, np.zeros_like(st.v), zero, zero)
        u = act[:, self.action_layout.motion].reshape(self.B, self.N, 3)
        accel = self.motion.acceleration(st.q, st.v, u)
        ks = step_kinematics(
            st.q, st.v, accel, self.dt, self.a_max, self.v_max, self.lo, self.hi, st.failed
        )
        return Motion(st.q, ks.q, ks.v, ks.overshoot, ks.mean_speed)

    def _spend_energy(self, motion: Motion) -> Energy:
        """E −= P(V̄)·δt (+ the climb power with ``energy.climb: linear``); a UAV whose
        battery empties fails in this slot (docs/model.md §8.3)."""
        st = self.state
        power = propulsion_power(motion.mean_speed, self.prop)
        if self.climb_weight_n is not None:  # energy.climb: linear
            power = power + climb_power(st.v[..., 2], motion.v[..., 2], self.climb_weight_n)
        spent = np.where(st.failed, 0.0, power * self.dt)
        energy = np.maximum(st.energy - spent, 0.0)
        newly_failed = (~st.failed) & (energy <= 0.0)
        return Energy(energy, st.failed | newly_failed, newly_failed, ~st.failed)

    def _links(self, q: np.ndarray) -> Links:
        """Distances, directions, blockage and large-scale gain from positions q."""
        st = self.state
        dist, direction = link_geometry(q, st.ud)
        blocked = los_blocked(q, st.ud, st.cylinders, st.rects, self.h_obs)
        return Links(dist, direction, blocked, self.channel.large_scale_gain_db(dist, blocked))

    def _serve(
        self, links: Links, act: np.ndarray, alive: np.ndarray, fading: np.ndarray
    ) -> SlotService:
        """Association → channel rows → beams → SINR → rate (:func:`~uavsim.sim.service.serve`)."""
        scores = self.association_scores(links.gain_db, act, self.action_layout.association)
        targets = self.target[self.state.urgency] if self.beamformer.needs_snr else None
        beam_act = act[:, self.action_layout.beams] if self.action_layout.beams.stop else None
        return serve(self.service, links, scores, alive, fading, targets, beam_act)

    def _satisfaction(self, slot: SlotService) -> Service:
        """Each UD's satisfaction at its class from the slot's start (0 if unserved)."""
        urgency = self.state.urgency
        f = satisfaction(slot.rate, self.lam[urgency], self.target[urgency], self.shaping_c)
        return Service(slot.serving, slot.rate, np.where(slot.serving >= 0, f, 0.0))

    def _violations(self, motion: Motion, energy: Energy) -> Violations:
        """Boundary, obstacle and collision violations of the UAVs that flew this slot,
        checked along the slot's path, not only at its end: the farthest excursion out
        of the box (in the kinematics), the deepest intrusion of the chord start → end
        into each obstacle below H_obs, and each pair's closest approach along the chords
        (the chord is within a δt²a_max/8 = 0.6 m of the constant-acceleration path)."""
        st, flew = self.state, energy.flew
        if self._boxes is None:  # the obstacles' bounding boxes, once per episode
            self._boxes = footprint_boxes(st.cylinders, st.rects)
        cyl_depth, rect_depth = segment_obstacle_depths(
            motion.q_start,
            motion.q,
            st.cylinders,
            st.rects,
            self.h_obs,
            self._boxes,
        )
        cyl_depth = np.where(flew[..., None], cyl_depth, 0.0)
        rect_depth = np.where(flew[..., None], rect_depth, 0.0)
        pair_dist = min_pair_distance(motion.q_start, motion.q)
        live_pair = flew[:, :, None] & flew[:, None, :] & self._not_self
        close = live_pair & (pair_dist < self.d_min)
        return Violations(motion.overshoot, cyl_depth, rect_depth, pair_dist, close, self.d_min)

    def _reward(
        self, motion: Motion, energy: Energy, service: Service, violations: Violations
    ) -> tuple[RewardTerms, np.ndarray, np.ndarray]:
        """The reward terms (docs/model.md §8.6) and the new shaping potentials Φ(s′),
        Φ_E(s′) (B,)."""
        st, r = self.state, self.reward_cfg
        bonus_cyl, bonus_rect = self._approach_bonus(motion.q, service.serving, energy.alive)
        terminal = st.t + 1 >= self.n_slots
        if r.shaping == 0 or terminal:  # Φ(terminal) = 0, so shaping never moves the optimum
            phi = np.zeros(self.B)
        else:
            counted = energy.alive if r.shaping_dead == "drop" else np.ones_like(energy.alive)
            phi = boundary_potential(motion.q, self.lo, self.hi, r.shaping_margin, counted)
        shaping = r.shaping * (r.shaping_gamma * phi - st.phi) if r.shaping else None
        slots_left = self.n_slots - (st.t + 1)
        phi_e = (  # Φ_E(terminal) = 0 too
            np.zeros(self.B)
            if terminal
            else self._energy_potential(energy.energy, energy.failed, slots_left, st.battery)
        )
        e_shaping = (
            r.energy_shaping * (r.shaping_gamma * phi_e - st.phi_energy)
            if r.energy_shaping
            else None
        )
        terms = compute_reward(
            r, service.sat, violations, bonus_cyl, bonus_rect, shaping, e_shaping,
            energy.newly_failed,
        )  # fmt: skip
        return terms, phi, phi_e

    def _energy_potential(
        self, energy: np.ndarray, failed: np.ndarray, slots_left: int, battery_j: float
    ) -> np.ndarray:
        """Φ_E (B,) of :func:`energy_potential` (0 when the energy shaping is off)."""
        if not self.reward_cfg.energy_shaping:
            return np.zeros(self.B)
        return energy_potential(energy, failed, slots_left, self.p_min_w, self.dt, battery_j)

    def _info(
        self,
        motion: Motion,
        energy: Energy,
        links: Links,
        service: Service,
        violations: Violations,
        terms: RewardTerms,
    ) -> dict:
        """The batched info dict of :meth:`step` (leading axis B everywhere)."""
        st, serving = self.state, service.serving
        served = serving >= 0
        kinds = violations.kinds()
        srv_blocked = links.blocked[self._b_col, np.maximum(serving, 0), self._k_row]
        return {
            "reward_terms": terms._asdict(),
            "rate_mbps": service.rate,
            "satisfaction": service.sat,
            "serving": serving,
            "urgency": st.urgency.copy(),
            "blocked_served": (srv_blocked & served).sum(-1),
            "violations": {k: kinds[k].sum(-1) for k in VIOLATION_KINDS},
            "violating_uavs": kinds["violating"].sum(-1),
            "energy_j": energy.energy,
            "failed": energy.failed,
            "new_failures": energy.newly_failed.sum(-1),
            "reassociations": ((st.serving >= 0) & served & (serving != st.serving)).sum(-1),
            "speed": np.sqrt((motion.v * motion.v).sum(-1)),
        }

    def _draw_slot_noise(self) -> SlotNoise:
        """All random draws of one slot. Scenario b draws from its own stream, in a fixed
        order that never depends on the actions: fading (standard normals), then K
        uniforms for the urgency switches, then K uniforms for the redrawn classes."""
        B, N, K = self.B, self.N, self.K
        links = slot_links(N, K, "shared" if self.service.shared else "orthogonal")
        fading = draw_fading_streams(self.rngs, self.channel.fading_shape(links))
        u = np.empty((B, 2, K))
        for row, rng in zip(u, self.rngs, strict=True):
            rng.random(out=row)
        return SlotNoise(
            fading=fading,
            switch=u[:, 0] < self.switch_prob,
            redraw=urgency_from_uniform(u[:, 1], self.class_probs),
        )

    def _approach_bonus(
        self, q: np.ndarray, serving: np.ndarray, alive: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """exp(−gap/d_safe) for each (UAV, obstacle) where the obstacle holds a UD the UAV
        serves and the UAV is outside its volume within d_safe of its footprint (or above
        it); (B, N, I) and (B, N, J)."""
        st = self.state
        d_safe, h_obs = self.reward_cfg.d_safe, self.h_obs
        n_cyl = st.cylinders.shape[1]
        n_obs = n_cyl + st.rects.shape[1]
        if n_obs == 0:
            return np.zeros((self.B, self.N, 0)), np.zeros((self.B, self.N, 0))
        holds = np.zeros((self.B, self.N, n_obs), dtype=bool)
        b_i, k_i = np.nonzero((serving >= 0) & (st.ud_obstacle >= 0))
        holds[b_i, serving[b_i, k_i], st.ud_obstacle[b_i, k_i]] = True
        gap = np.concatenate(
            [
                cylinder_signed_distance(q[..., :2], st.cylinders),
                rect_signed_distance(q[..., :2], st.rects),
            ],
            axis=-1,
        )
        above = (q[..., 2] > h_obs)[..., None]
        eligible = holds & alive[..., None] & (((gap > 0) & (gap <= d_safe)) | ((gap <= 0) & above))
        bonus = np.where(eligible, np.exp(-np.maximum(gap, 0.0) / d_safe), 0.0)
        return bonus[..., :n_cyl], bonus[..., n_cyl:]


def _association_rule(mode: str, scale_db: float):
    """The association scores (B, N, K) of ``action.association`` as a function of the
    large-scale gains (B, N, K) dB, the clipped action and its association part
    (docs/model.md §8.7): the gain (``gain``), the policy's adjustment alone (``raw``),
    or the gain plus the adjustment scaled to ±``scale_db`` (``anchored``)."""

    def adjustment(gain_db: np.ndarray, act: np.ndarray, part: slice) -> np.ndarray:
        """The association part of the action as (B, N, K) adjustments."""
        return act[:, part].reshape(gain_db.shape)

    if mode == "gain":
        return lambda gain_db, act, part: gain_db
    if mode == "raw":
        return adjustment
    return lambda gain_db, act, part: gain_db + scale_db * adjustment(gain_db, act, part)
