"""Reward shaping (paper eq. reward, docs/model.md §8.6): satisfaction minus violation
penalties plus a bonus for approaching obstacles that hold served UDs. All terms apply together."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from uavsim.config.models import RewardConfig
from uavsim.sim.phases import Violations


class RewardTerms(NamedTuple):
    satisfaction: np.ndarray  # (B,) mean UD satisfaction of the slot, in [0, 1]
    flat: np.ndarray  # (B,) κ0 · violating UAV-slots
    boundary: np.ndarray  # (B,) κ1 Σ d²(q, B)
    cylinder: np.ndarray  # (B,) κ2 Σ depth²
    rectangle: np.ndarray  # (B,) κ3 Σ depth²
    collision: np.ndarray  # (B,) κ4 Σ_{n<n'} exp(−d/d_min)[d < d_min]
    bonus: np.ndarray  # (B,) κ5/κ6 Σ exp(−gap/d_safe)
    shaping: np.ndarray  # (B,) potential-based boundary shaping γΦ(s') − Φ(s)
    energy: np.ndarray  # (B,) potential-based energy shaping γΦ_E(s') − Φ_E(s)
    failure: np.ndarray  # (B,) failure_cost · UAVs that failed in the slot

    @property
    def total(self) -> np.ndarray:
        return (
            self.satisfaction
            - self.flat
            - self.boundary
            - self.cylinder
            - self.rectangle
            - self.collision
            + self.bonus
            + self.shaping
            + self.energy
            - self.failure
        )


def boundary_potential(
    q: np.ndarray, lo: np.ndarray, hi: np.ndarray, margin: float, live: np.ndarray
) -> np.ndarray:
    """Φ(s) = −Σ_n Σ_axes [(m − (q − lo))₊² + (m − (hi − q))₊²] / m² ≤ 0 over live UAVs,
    with per-axis margin m = min(margin, (hi − lo)/4). q: (B, N, 3) m; live (B, N).

    Used as potential-based shaping F = γΦ(s') − Φ(s) (Ng, Harada & Russell 1999): it
    gives an immediate signal when a UAV nears the box, and since Σγᵗ F telescopes to
    boundary terms it leaves the optimal policy — and every evaluation metric — unchanged.
    """
    m = np.minimum(margin, (hi - lo) / 4.0)
    near_lo = np.maximum(m - (q - lo), 0.0) / m
    near_hi = np.maximum(m - (hi - q), 0.0) / m
    per_uav = (near_lo**2 + near_hi**2).sum(-1)
    return -np.where(live, per_uav, 0.0).sum(-1)


def energy_potential(
    energy: np.ndarray,
    failed: np.ndarray,
    slots_left: int,
    p_min_w: float,
    dt: float,
    battery_j: float,
) -> np.ndarray:
    """Φ_E(s) = −Σ_n shortfall_n ≤ 0 (beyond the paper): a live UAV's shortfall is how far
    its energy E_n lies below what the remaining slots need at the least propulsion power,
    max(0, P_min·δt·slots_left − E_n)/E_battery (clipped at 1); a failed UAV's is 1, the
    largest, so a failure costs the rest of its potential at once and nothing after.

    As shaping F = γΦ_E(s′) − Φ_E(s) it prices, in the slot it happens, power drawn above
    the budget that lasting to T allows, which the reward otherwise shows only ~150 slots
    later as lost satisfaction; being potential-based, it leaves the optimal policy as is.
    energy, failed: (B, N) J and bool. Returns (B,).
    """
    short = np.maximum(p_min_w * dt * slots_left - energy, 0.0) / battery_j
    return -np.where(failed, 1.0, np.minimum(short, 1.0)).sum(-1)


def compute_reward(
    cfg: RewardConfig,
    sat: np.ndarray,
    violations: Violations,
    bonus_cyl: np.ndarray,
    bonus_rect: np.ndarray,
    shaping: np.ndarray | None = None,
    energy_shaping: np.ndarray | None = None,
    newly_failed: np.ndarray | None = None,
) -> RewardTerms:
    """sat (B, K) per-UD satisfaction; ``violations`` of the slot (distances in m);
    bonus_cyl (B, N, I), bonus_rect (B, N, J) exp(−gap/d_safe) of eligible pairs, 0
    elsewhere; shaping, energy_shaping (B,) the boundary and energy shaping terms,
    already weighted (None: off); newly_failed (B, N) bool, the UAVs that failed in the
    slot (None: none)."""
    u = cfg.distance_unit
    v = violations
    n = v.pair_dist.shape[-1]
    close = v.pair_close & (np.arange(n)[:, None] < np.arange(n))  # each pair once (n < n')
    proximity = np.where(close, np.exp(-v.pair_dist / v.d_min), 0.0)
    return RewardTerms(
        satisfaction=sat.mean(-1),
        flat=cfg.kappa0 * v.violating.sum(-1),
        boundary=cfg.kappa1 * ((v.overshoot / u) ** 2).sum(-1),
        cylinder=cfg.kappa2 * ((v.cyl_depth / u) ** 2).sum((-2, -1)),
        rectangle=cfg.kappa3 * ((v.rect_depth / u) ** 2).sum((-2, -1)),
        collision=cfg.kappa4 * proximity.sum((-2, -1)),
        bonus=cfg.kappa5 * bonus_cyl.sum((-2, -1)) + cfg.kappa6 * bonus_rect.sum((-2, -1)),
        shaping=np.zeros(sat.shape[:-1]) if shaping is None else shaping,
        energy=np.zeros(sat.shape[:-1]) if energy_shaping is None else energy_shaping,
        failure=(
            np.zeros(sat.shape[:-1])
            if newly_failed is None
            else cfg.failure_cost * newly_failed.sum(-1)
        ),
    )
