"""UAV kinematics with limits (eqs. position_update … max_acceleration, SPEC §2)."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from uavsim.physics.energy import slot_mean_speed
from uavsim.physics.geometry import box_overshoot


class KinematicStep(NamedTuple):
    q: np.ndarray  # (..., N, 3) m, new positions (clamped to the box)
    v: np.ndarray  # (..., N, 3) m/s, new velocities
    overshoot: np.ndarray  # (..., N) m, distance outside the box before clamping
    mean_speed: np.ndarray  # (..., N) m/s, the slot's mean speed (for energy)


def project_to_ball(x: np.ndarray, radius: float) -> np.ndarray:
    """Scale vectors on the last axis whose norm exceeds ``radius`` back onto the ball."""
    norm = np.linalg.norm(x, axis=-1, keepdims=True)
    return x * np.minimum(1.0, radius / np.maximum(norm, 1e-12))


def step_kinematics(
    q: np.ndarray,
    v: np.ndarray,
    accel: np.ndarray,
    dt: float,
    a_max: float,
    v_max: float,
    lo: np.ndarray,
    hi: np.ndarray,
    frozen: np.ndarray | None = None,
) -> KinematicStep:
    """Advance UAVs one slot under constant acceleration.

    ``accel`` (m/s², (..., N, 3)) is projected onto ‖a‖ ≤ a_max; the end velocity
    v + aδt is projected onto ‖v‖ ≤ v_max, which (projection onto a ball being
    non-expansive) is the same as using a feasible effective acceleration
    a' = (v' − v)/δt with ‖a'‖ ≤ a_max. Then q' = q + vδt + ½a'δt² = q + (v + v')δt/2.
    Positions are clamped to the box [lo, hi]; velocity components pointing out of a
    face the UAV touches are zeroed. ``frozen`` (..., N) bool UAVs (failed) do not move
    and have zero velocity.
    """
    a = project_to_ball(accel, a_max)
    v_end = project_to_ball(v + a * dt, v_max)
    q_free = q + 0.5 * (v + v_end) * dt
    overshoot = box_overshoot(q_free, lo, hi)
    q_new = np.clip(q_free, lo, hi)
    at_lo = q_free <= lo
    at_hi = q_free >= hi
    v_end = np.where((at_lo & (v_end < 0)) | (at_hi & (v_end > 0)), 0.0, v_end)
    if frozen is not None:
        f = frozen[..., None]
        q_new = np.where(f, q, q_new)
        v_end = np.where(f, 0.0, v_end)
        v_start = np.where(f, 0.0, v)
        overshoot = np.where(frozen, 0.0, overshoot)
    else:
        v_start = v
    return KinematicStep(q_new, v_end, overshoot, slot_mean_speed(v_start, v_end))
