"""Rotary-wing propulsion power (Zeng, Xu & Zhang 2019), SPEC §3.

P(V) = P0 (1 + 3V²/U_tip²) + Pi (√(1 + V⁴/(4v0⁴)) − V²/(2v0²))^½ + ½ d0 ρ s A V³

The paper writes the induced term as (1 + V⁴/(4v0⁴) − V²/(2v0²))^½, which grows with
speed (1,320 W at 20 m/s); the inner square root above is Zeng's and makes it fall.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PropulsionParams:
    """Zeng's rotary-wing constants; defaults are SPEC §3 (Table II labels corrected)."""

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
    """Mean speed over a slot of constant acceleration, by Simpson's rule (m/s).

    ‖v(τ)‖ is the norm of an affine function of τ, so Simpson on its three points is
    accurate to well under 1 % for any slot. v_start, v_end: (..., 3) m/s → (...).
    """
    mid = 0.5 * (v_start + v_end)
    n0 = np.linalg.norm(v_start, axis=-1)
    n1 = np.linalg.norm(v_end, axis=-1)
    nm = np.linalg.norm(mid, axis=-1)
    return (n0 + 4.0 * nm + n1) / 6.0


def energy_optimal_speed(params: PropulsionParams | None = None, v_max: float = 40.0) -> float:
    """Speed (m/s) minimising propulsion power, found on a fine grid (maximum endurance)."""
    grid = np.linspace(0.0, v_max, 40_001)
    return float(grid[np.argmin(propulsion_power(grid, params))])
