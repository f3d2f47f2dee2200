"""Rotary-wing propulsion power (Zeng, Xu & Zhang 2019), docs/model.md §8.3.

P(V) = P0 (1 + 3V²/U_tip²) + Pi (√(1 + V⁴/(4v0⁴)) − V²/(2v0²))^½ + ½ d0 ρ s A V³

The paper writes the induced term as (1 + V⁴/(4v0⁴) − V²/(2v0²))^½, which grows with
speed (1,320 W at 20 m/s); the inner square root above is Zeng's and makes it fall.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PropulsionParams:
    """Zeng's rotary-wing constants; defaults are docs/model.md §8.3 (Table II labels corrected)."""

    p_blade: float = 59.03  # P0, W
    p_induced: float = 79.07  # Pi, W
    v0: float = 3.6  # m/s
    u_tip: float = 120.0  # m/s
    drag_ratio: float = 0.6  # d0
    air_density: float = 1.225  # kg/m³
    solidity: float = 0.05  # s
    rotor_area: float = 0.503  # m²


def propulsion_power(
    speed: np.ndarray | float, params: PropulsionParams | None = None
) -> np.ndarray:
    """Propulsion power in W at horizontal speed ``speed`` (m/s), elementwise, any shape."""
    p = params or PropulsionParams()
    v = np.asarray(speed, dtype=float)
    v2 = v * v
    blade = p.p_blade * (1.0 + 3.0 * v2 / p.u_tip**2)
    induced = p.p_induced * np.sqrt(np.sqrt(1.0 + v2 * v2 / (4.0 * p.v0**4)) - v2 / (2.0 * p.v0**2))
    parasite = 0.5 * p.drag_ratio * p.air_density * p.solidity * p.rotor_area * v2 * v
    return blade + induced + parasite


def slot_mean_speed(v_start: np.ndarray, v_end: np.ndarray) -> np.ndarray:
    """Exact mean speed over a slot of constant acceleration (m/s).

    v(τ) = v0 + τ(v1 − v0), τ ∈ [0, 1]. Split v into a part h ⟂ d = v1 − v0 and a part
    s(τ) along d; then ∫‖v‖dτ = [G(s1) − G(s0)]/‖d‖ with
    G(s) = ½(s√(h² + s²) + h² asinh(s/h)). v_start, v_end: (..., 3) m/s → (...).
    """
    d = v_end - v_start
    L = np.sqrt((d * d).sum(-1))
    e = d / np.maximum(L, 1e-12)[..., None]
    s0 = (v_start * e).sum(-1)
    s1 = s0 + L
    h = np.linalg.norm(v_start - s0[..., None] * e, axis=-1)
    h_safe = np.maximum(h, 1e-300)

    def antiderivative(x: np.ndarray) -> np.ndarray:
        return 0.5 * (x * np.sqrt(h * h + x * x) + h * h * np.arcsinh(x / h_safe))

    exact = (antiderivative(s1) - antiderivative(s0)) / np.maximum(L, 1e-12)
    constant = np.linalg.norm(0.5 * (v_start + v_end), axis=-1)
    return np.where(L > 1e-9, exact, constant)


def energy_optimal_speed(params: PropulsionParams | None = None, v_max: float = 40.0) -> float:
    """Speed (m/s) minimising propulsion power, found on a fine grid (maximum endurance)."""
    grid = np.linspace(0.0, v_max, 40_001)
    return float(grid[np.argmin(propulsion_power(grid, params))])


def climb_power(vz_start: np.ndarray, vz_end: np.ndarray, weight_n: float) -> np.ndarray:
    """Mean climb power over a slot, W·(1/δt)∫max(v_z, 0)dt, for a vertical speed that
    changes linearly from vz_start to vz_end (m/s) and weight W (N); descending is free.

    With a = vz_start, b = vz_end: ∫₀¹ max(a + (b − a)τ, 0)dτ = (b⁺² − a⁺²)/(2(b − a)),
    which is (a + b)/2 when both climb and the positive triangle when the sign changes.
    Returns W, elementwise (any shape).
    """
    a, b = np.asarray(vz_start, dtype=float), np.asarray(vz_end, dtype=float)
    ap, bp = np.maximum(a, 0.0), np.maximum(b, 0.0)
    diff = b - a
    same = np.abs(diff) < 1e-12
    with np.errstate(divide="ignore", invalid="ignore"):
        mean_up = np.where(same, ap, (bp * bp - ap * ap) / (2.0 * np.where(same, 1.0, diff)))
    return weight_n * mean_up
