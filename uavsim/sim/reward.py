"""Reward shaping (paper eq. reward, SPEC §6): satisfaction minus violation penalties plus
a bonus for approaching obstacles that hold served UDs. All terms apply together."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from uavsim.config.models import RewardConfig


class RewardTerms(NamedTuple):
    satisfaction: np.ndarray  # (B,) mean UD satisfaction of the slot, in [0, 1]
    flat: np.ndarray  # (B,) κ0 · violating UAV-slots
    boundary: np.ndarray  # (B,) κ1 Σ d²(q, B)
    cylinder: np.ndarray  # (B,) κ2 Σ depth²
    rectangle: np.ndarray  # (B,) κ3 Σ depth²
    collision: np.ndarray  # (B,) κ4 Σ_{n<n'} exp(−d/d_min)[d < d_min]
    bonus: np.ndarray  # (B,) κ5/κ6 Σ exp(−gap/d_safe)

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
        )


def compute_reward(
    cfg: RewardConfig,
    sat: np.ndarray,
    violating: np.ndarray,
    overshoot: np.ndarray,
    cyl_depth: np.ndarray,
    rect_depth: np.ndarray,
    pair_dist: np.ndarray,
    pair_close: np.ndarray,
    d_min: float,
    bonus_cyl: np.ndarray,
    bonus_rect: np.ndarray,
) -> RewardTerms:
    """sat (B, K) per-UD satisfaction; violating (B, N) bool; overshoot (B, N) m;
    cyl_depth (B, N, I) m; rect_depth (B, N, J) m; pair_dist, pair_close (B, N, N) m/bool
    (upper triangle used); bonus_cyl (B, N, I), bonus_rect (B, N, J) exp(−gap/d_safe) of
    eligible pairs, 0 elsewhere."""
    u = cfg.distance_unit
    iu = np.triu(np.ones(pair_dist.shape[-2:], dtype=bool), k=1)
    close = pair_close & iu
    return RewardTerms(
        satisfaction=np.mean(sat, axis=-1),
        flat=cfg.kappa0 * np.sum(violating, axis=-1),
        boundary=cfg.kappa1 * np.sum((overshoot / u) ** 2, axis=-1),
        cylinder=cfg.kappa2 * np.sum((cyl_depth / u) ** 2, axis=(-2, -1)),
        rectangle=cfg.kappa3 * np.sum((rect_depth / u) ** 2, axis=(-2, -1)),
        collision=cfg.kappa4 * np.sum(np.where(close, np.exp(-pair_dist / d_min), 0.0), (-2, -1)),
        bonus=cfg.kappa5 * np.sum(bonus_cyl, axis=(-2, -1))
        + cfg.kappa6 * np.sum(bonus_rect, axis=(-2, -1)),
    )
