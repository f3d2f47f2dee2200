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
from uavsim.physics.association import greedy_association, slot_layout
from uavsim.physics.beamforming import (
    equal_beams,
    equal_ones_beams,
    free_beams,
    zf_satisfaction,
    zf_water_filling,
)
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
from uavsim.physics.kinematics import CruiseEnvelope, cruise_acceleration, step_kinematics
from uavsim.physics.rates import beam_slot_sinr, received_power, shannon_rate_mbps
from uavsim.physics.satisfaction import satisfaction
from uavsim.sim.allocator import keep_freed_memory
from uavsim.sim.layout import (
    Layout,
    sample_layout,
    sample_uav_starts,
    seeded_layout,
    urgency_from_uniform,
)
from uavsim.sim.params import channel_model, channel_params, propulsion_params
from uavsim.sim.phases import Beams, Energy, Links, Motion, Service, SlotNoise, Violations
from uavsim.sim.reward import RewardTerms, boundary_potential, compute_reward, energy_potential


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
        return 1 + self.n_uavs * self.uav_features + self.n_uds * self.ud_features


@dataclass
class SimState:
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
    """B scenarios of one configuration. ``streams`` gives one generator per scenario."""

    def __init__(self, cfg: Config, streams: Sequence[np.random.Generator]):
        keep_freed_memory()  # the step's temporaries reuse freed memory (no page faults)
        self.cfg = cfg
        self.rngs = list(streams)
        self.B = len(self.rngs)
        s, c = cfg.scene, cfg.channel
        self.N, self.K = s.n_uavs, cfg.users.n_users
        self.Nr, self.cap = c.n_antennas, cfg.capacity
        self.n_slots = s.n_slots
        self.lo = np.array([0.0, 0.0, s.h_min])
        self.hi = np.array([s.x_max, s.y_max, s.h_max])
        self.chan = channel_params(cfg)
        # ``channel.model``: gains, rows and fading of every link (the heuristic uses it too)
        self.channel = channel_model(cfg)
        self.prop = propulsion_params(cfg)
        # the max-endurance speed V*, m/s: the energy shaping's least propulsion power and
        # the cruise action's speed, so its 40,001-speed grid search runs only for them
        kin, cruise = cfg.kinematics, cfg.action.motion_mode == "cruise"
        v_star = (
            energy_optimal_speed(self.prop, kin.v_max)
            if cfg.reward.energy_shaping or cruise
            else float("nan")
        )
        self.p_min_w = (
            float(propulsion_power(v_star, self.prop))
            if cfg.reward.energy_shaping
            else float("nan")
        )
        # what the cruise action flies within, about V* (None in the other motion modes)
        self.cruise: CruiseEnvelope | None = None
        if cruise:
            home, speed_range = 0.5 * (self.lo + self.hi), cfg.action.cruise_speed_range
            self.cruise = CruiseEnvelope(home, v_star, speed_range, kin.a_max, kin.v_max, s.dt)
        cls = cfg.users.classes
        self.lam = np.array([k.lam for k in cls])
        self.target = np.array([k.target_mbps for k in cls])
        self.class_probs = np.array([k.prob for k in cls])
        self.action_layout = self._action_layout()
        self.fixed_layout = seeded_layout(cfg) if cfg.users.layout == "fixed" else None
        # the battery of the episodes reset from now on, J (a training curriculum may set it;
        # the observation shows the residual energy as a fraction of it)
        self.battery_j = cfg.energy.battery_j
        self._state: SimState | None = None
        # index helpers for per-scenario gathers: x[self._b_col, idx (B, K)] → (B, K, ...)
        self._b_col = np.arange(self.B)[:, None]
        self._b_3d = np.arange(self.B)[:, None, None]
        self._k_row = np.arange(self.K)[None, :]
        self._not_self = ~np.eye(self.N, dtype=bool)
        self._class_onehot = np.eye(len(self.lam))  # row c: the one-hot of urgency class c
        self._boxes: np.ndarray | None = None  # footprint boxes of the current episode

    @property
    def state(self) -> SimState:
        """The batched state of the current slot (set by :meth:`reset`)."""
        if self._state is None:
            raise RuntimeError("the simulator has no state yet: call reset() first")
        return self._state

    # ----------------------------------------------------------------- layout
    def _action_layout(self) -> ActionLayout:
        a = self.cfg.action
        n_motion = 3 * self.N if a.motion else 0
        n_assoc = self.N * self.K if a.association in ("anchored", "raw") else 0
        n_beams = self.N * self.Nr * self.cap * 2 if self.cfg.beamforming.method == "free" else 0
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
        return self.obs_layout.size

    # ------------------------------------------------------------------ reset
    def reset(self) -> np.ndarray:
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
        """Normalised observation (B, obs_size), every entry in [−1, 1] (SPEC §7)."""
        st, s = self.state, self.cfg.scene
        B = self.B
        span = self.hi - self.lo
        uav = np.concatenate(
            [
                (st.q - self.lo) / span,
                st.v / self.cfg.kinematics.v_max,
                (st.energy / st.battery)[..., None],
                (~st.failed)[..., None].astype(float),
            ],
            axis=-1,
        )
        onehot = self._class_onehot[st.urgency]
        ud = np.concatenate(
            [
                st.ud / np.array([s.x_max, s.y_max]),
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
    def association_scores(self, gain_db: np.ndarray, action: np.ndarray) -> np.ndarray:
        """Per-pair scores (B, N, K): gain dB + policy adjustment (SPEC §7)."""
        mode = self.cfg.action.association
        if mode == "gain":
            return gain_db
        adj = action[:, self.action_layout.association].reshape(self.B, self.N, self.K)
        if mode == "raw":
            return adj
        return gain_db + self.cfg.action.assoc_scale_db * adj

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
        serving = self._associate(links, act, energy.alive)
        H_srv, H_all = self._channels(serving, links, noise.fading)
        beams = self._beams(serving, links, H_srv, H_all, energy.alive, act)
        service = self._rates(serving, beams)
        violations = self._violations(motion, energy)
        terms, phi, phi_energy = self._reward(motion, energy, service, violations)
        info = self._info(motion, energy, links, service, violations, terms)
        urgency = np.where(noise.switch, noise.redraw, st.urgency)
        st.t += 1
        st.q, st.v, st.energy, st.failed = motion.q, motion.v, energy.energy, energy.failed
        st.rate, st.sat, st.serving, st.urgency = service.rate, service.sat, serving, urgency
        st.phi, st.phi_energy = phi, phi_energy
        done = st.t >= self.n_slots
        return self.observe(), terms.total, done, info

    def _move(self, act: np.ndarray) -> Motion:
        """Kinematics of the slot (SPEC §2); failed UAVs stay frozen."""
        st, cfg, kin = self.state, self.cfg, self.cfg.kinematics
        if not cfg.action.motion:
            zero = np.zeros((self.B, self.N))
            return Motion(st.q, st.q, np.zeros_like(st.v), zero, zero)
        u = act[:, self.action_layout.motion].reshape(self.B, self.N, 3)
        if cfg.action.motion_mode == "velocity":  # a = (v_cmd − v)/δt, ‖a‖ ≤ a_max below
            accel = (kin.v_max * u - st.v) / cfg.scene.dt
        elif self.cruise is not None:
            accel = cruise_acceleration(st.q, st.v, u, self.cruise)
        else:
            accel = kin.a_max * u
        ks = step_kinematics(
            st.q, st.v, accel, cfg.scene.dt, kin.a_max, kin.v_max, self.lo, self.hi, st.failed
        )
        return Motion(st.q, ks.q, ks.v, ks.overshoot, ks.mean_speed)

    def _spend_energy(self, motion: Motion) -> Energy:
        """E −= P(V̄)·δt (+ the climb power with ``energy.climb: linear``); a UAV whose
        battery empties fails in this slot (SPEC §3)."""
        st, e = self.state, self.cfg.energy
        power = propulsion_power(motion.mean_speed, self.prop)
        if e.climb == "linear":
            power = power + climb_power(st.v[..., 2], motion.v[..., 2], e.weight_n)
        spent = np.where(st.failed, 0.0, power * self.cfg.scene.dt)
        energy = np.maximum(st.energy - spent, 0.0)
        newly_failed = (~st.failed) & (energy <= 0.0)
        return Energy(energy, st.failed | newly_failed, newly_failed, ~st.failed)

    def _links(self, q: np.ndarray) -> Links:
        """Distances, directions, blockage and large-scale gain from positions q."""
        st = self.state
        dist, direction = link_geometry(q, st.ud)
        blocked = los_blocked(q, st.ud, st.cylinders, st.rects, self.cfg.obstacles.h_obs)
        return Links(dist, direction, blocked, self.channel.large_scale_gain_db(dist, blocked))

    def _associate(self, links: Links, act: np.ndarray, alive: np.ndarray) -> np.ndarray:
        """Serving UAV of each UD (B, K), −1 unserved: greedy by score under capacity."""
        return greedy_association(self.association_scores(links.gain_db, act), self.cap, alive)

    def _beams(
        self,
        serving: np.ndarray,
        links: Links,
        H_srv: np.ndarray,
        H_all: np.ndarray | None,
        alive: np.ndarray,
        act: np.ndarray,
    ) -> Beams:
        """Beam slots of every UAV's UDs and its precoder; H_srv (B, K, N_r) the rows of
        each UD's serving link, H_all (B, N, K, N_r) every link's (shared) or None."""
        ud_idx, valid = slot_layout(serving, self.N, self.cap)
        H_slots = H_srv[self._b_3d, ud_idx]  # (B, N, cap, Nr): row s = UAV n's s-th UD
        p_max = np.where(alive, self.cfg.channel.p_max_w, 0.0)
        direction = None
        if self.cfg.beamforming.method == "equal":  # geometry only: the slot links' LoS
            direction = links.direction[self._b_3d, np.arange(self.N)[:, None], ud_idx]
        W = self.beams(H_slots, valid, p_max, act, ud_idx, direction)
        return Beams(ud_idx, valid, H_slots, W, H_all)

    def _rates(self, serving: np.ndarray, beams: Beams) -> Service:
        """SINR → rate → satisfaction of each UD, at its class from the slot's start."""
        urgency = self.state.urgency
        sinr = self._sinr(serving, beams)
        rate = shannon_rate_mbps(sinr, self.cfg.channel.bandwidth_hz)
        f = satisfaction(rate, self.lam[urgency], self.target[urgency], self.cfg.users.shaping_c)
        return Service(serving, rate, np.where(serving >= 0, f, 0.0))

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
            self.cfg.obstacles.h_obs,
            self._boxes,
        )
        cyl_depth = np.where(flew[..., None], cyl_depth, 0.0)
        rect_depth = np.where(flew[..., None], rect_depth, 0.0)
        pair_dist = min_pair_distance(motion.q_start, motion.q)
        live_pair = flew[:, :, None] & flew[:, None, :] & self._not_self
        d_min = self.cfg.kinematics.d_min
        close = live_pair & (pair_dist < d_min)
        return Violations(motion.overshoot, cyl_depth, rect_depth, pair_dist, close, d_min)

    def _reward(
        self, motion: Motion, energy: Energy, service: Service, violations: Violations
    ) -> tuple[RewardTerms, np.ndarray, np.ndarray]:
        """The reward terms (SPEC §6) and the new shaping potentials Φ(s′), Φ_E(s′) (B,)."""
        st, r = self.state, self.cfg.reward
        bonus_cyl, bonus_rect = self._approach_bonus(motion.q, service.serving, energy.alive)
        terminal = st.t + 1 >= self.n_slots
        if r.shaping == 0 or terminal:  # Φ(terminal) = 0, so shaping never moves the optimum
            phi = np.zeros(self.B)
        else:
            phi = boundary_potential(motion.q, self.lo, self.hi, r.shaping_margin, energy.alive)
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
            r, service.sat, violations, bonus_cyl, bonus_rect, shaping, e_shaping
        )
        return terms, phi, phi_e

    def _energy_potential(
        self, energy: np.ndarray, failed: np.ndarray, slots_left: int, battery_j: float
    ) -> np.ndarray:
        """Φ_E (B,) of :func:`energy_potential` (0 when the energy shaping is off)."""
        if not self.cfg.reward.energy_shaping:
            return np.zeros(self.B)
        dt = self.cfg.scene.dt
        return energy_potential(energy, failed, slots_left, self.p_min_w, dt, battery_j)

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
        links = slot_links(N, K, self.cfg.channel.spectrum)
        fading = draw_fading_streams(self.rngs, self.channel.fading_shape(links))
        u = np.empty((B, 2, K))
        for row, rng in zip(u, self.rngs, strict=True):
            rng.random(out=row)
        return SlotNoise(
            fading=fading,
            switch=u[:, 0] < self.cfg.users.switch_prob,
            redraw=urgency_from_uniform(u[:, 1], self.class_probs),
        )

    def _channels(
        self, serving: np.ndarray, links: Links, fading: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray | None]:
        """Channel rows of each UD's serving link (B, K, N_r) and, with shared spectrum,
        of every link (B, N, K, N_r).

        With orthogonal spectrum only the serving link of each UD is ever used, so the
        fading of one link is drawn per UD and slot (``fading`` (B, K, …), e.g. one CN(0, I)
        vector with ``rician-upa``) and given to that link: the same law as drawing every
        link, at 1/N of the cost, and still independent of the actions. Shared spectrum:
        ``fading`` is (B, N, K, …). The rows come from the configured ``channel.model``.
        """
        dist, direction, blocked = links.dist, links.direction, links.blocked
        srv = np.maximum(serving, 0)  # (B, K); unserved UDs read UAV 0 (never used)
        rows = self.channel.channel_rows
        if self.cfg.channel.spectrum == "shared":
            H_all = rows(dist, direction, blocked, fading)
            return H_all[self._b_col, srv, self._k_row], H_all
        own = (self._b_col, srv, self._k_row)
        return rows(dist[own], direction[own], blocked[own], fading), None

    def _sinr(self, serving: np.ndarray, beams: Beams) -> np.ndarray:
        """SINR (B, K) of each UD at its own beam, 0 for unserved UDs.

        Computed per beam slot: the UD in slot s of UAV n receives row s of that UAV's
        |H_slots W|² (B, N, K_n, K_n), its own beam on the diagonal. With shared spectrum
        every other UAV's beams interfere (rows of ``beams.H_all``).
        """
        ud_idx, valid, W = beams.ud_idx, beams.valid, beams.W
        rx_other: np.ndarray | float = 0.0
        if beams.H_all is not None:
            srv = np.maximum(serving, 0)
            rx_all = (received_power(beams.H_all, W)).sum(-1)  # (B, N, K)
            other_ud = rx_all.sum(1) - rx_all[self._b_col, srv, self._k_row]
            rx_other = other_ud[self._b_3d, ud_idx]  # (B, N, K_n)
        sinr_slot = beam_slot_sinr(beams.H_slots, W, self.cfg.channel.noise_w, rx_other)
        sinr = np.zeros((self.B, self.K))
        b_i, n_i, s_i = np.nonzero(valid)
        sinr[b_i, ud_idx[b_i, n_i, s_i]] = sinr_slot[b_i, n_i, s_i]
        return sinr

    def beams(
        self,
        H_slots: np.ndarray,
        valid: np.ndarray,
        p_max: np.ndarray,
        act: np.ndarray,
        ud_idx: np.ndarray,
        direction: np.ndarray | None = None,
    ) -> np.ndarray:
        """Each UAV's precoder (B, N, N_r, K_n) by the configured method (SPEC §5).
        ``direction`` (B, N, K_n, 3): unit vectors from each UAV to its slots' UDs, needed
        by ``equal`` only (beams steered by geometry, no CSI)."""
        bf = self.cfg.beamforming
        if bf.method == "equal":
            if direction is None:
                raise ValueError("equal beamforming needs the directions of the slot links")
            return equal_beams(self.channel.steering(direction), valid, p_max)
        if bf.method == "equal-ones":
            return equal_ones_beams(valid, self.Nr, p_max)
        if bf.method == "free":
            raw = act[:, self.action_layout.beams].reshape(self.B, self.N, self.Nr, self.cap, 2)
            return free_beams(raw[..., 0] + 1j * raw[..., 1], valid, p_max)
        if bf.method == "zf-sat":
            target = self.target[np.take_along_axis(self.state.urgency[:, None], ud_idx, axis=-1)]
            snr_needed = 2.0 ** (target * 1e6 / self.cfg.channel.bandwidth_hz) - 1.0
            return zf_satisfaction(
                H_slots, p_max, self.cfg.channel.noise_w, valid, snr_needed, bf.regularization
            )
        return zf_water_filling(
            H_slots,
            p_max,
            self.cfg.channel.noise_w,
            valid,
            bf.solver,
            bf.tolerance,
            bf.regularization,
        )

    def _approach_bonus(
        self, q: np.ndarray, serving: np.ndarray, alive: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """exp(−gap/d_safe) for each (UAV, obstacle) where the obstacle holds a UD the UAV
        serves and the UAV is outside its volume within d_safe of its footprint (or above
        it); (B, N, I) and (B, N, J)."""
        st = self.state
        d_safe, h_obs = self.cfg.reward.d_safe, self.cfg.obstacles.h_obs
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
