"""UAV kinematics with limits (eqs. position_update … max_acceleration, docs/model.md §8.2)."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from uavsim.physics.energy import slot_mean_speed


class KinematicStep(NamedTuple):
    q: np.ndarray  # (..., N, 3) m, new positions (clamped to the box)
    v: np.ndarray  # (..., N, 3) m/s, new velocities
    overshoot: np.ndarray  # (..., N) m, farthest excursion outside the box during the slot
    mean_speed: np.ndarray  # (..., N) m/s, the slot's mean speed (for energy)


def project_to_ball(x: np.ndarray, radius: float) -> np.ndarray:
    """Scale vectors on the last axis whose norm exceeds ``radius`` back onto the ball."""
    norm = np.sqrt((x * x).sum(-1, keepdims=True))
    return x * np.minimum(1.0, radius / np.maximum(norm, 1e-12))


def slot_box_excursion(
    q: np.ndarray, v: np.ndarray, v_end: np.ndarray, dt: float, lo: np.ndarray, hi: np.ndarray
) -> np.ndarray:
    """How far outside the box [lo, hi] the path q(τ) = q + vτδt + ½(v_end − v)τ²δt,
    τ ∈ [0, 1], gets during the slot (m, (..., N)): per axis the largest excess over
    the slot's end and the vertex of the parabola, combined as a Euclidean norm. It is
    :func:`~uavsim.physics.geometry.box_overshoot` of the end point when the path is
    monotone in every axis. q, v, v_end: (..., N, 3)."""
    q_end = q + 0.5 * (v + v_end) * dt
    dv = v_end - v
    with np.errstate(divide="ignore", invalid="ignore"):
        tau = np.where(np.abs(dv) > 1e-12, -v / dv, 0.0)
    tau = np.minimum(np.maximum(tau, 0.0), 1.0)
    q_vertex = q + v * tau * dt + 0.5 * dv * tau * tau * dt
    high = np.maximum(q_end, q_vertex) - hi
    low = lo - np.minimum(q_end, q_vertex)
    excess = np.maximum(np.maximum(high, low), 0.0)
    return np.sqrt((excess * excess).sum(-1))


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
    face the UAV touches are zeroed. ``overshoot`` is the farthest the unclamped path
    gets outside the box during the slot (:func:`slot_box_excursion`), so a path that
    leaves the box and comes back within the slot is counted too. ``frozen`` (..., N) bool
    UAVs (failed) do not move and have zero velocity.
    """
    a = project_to_ball(accel, a_max)
    v_end = project_to_ball(v + a * dt, v_max)
    q_free = q + 0.5 * (v + v_end) * dt
    overshoot = slot_box_excursion(q, v, v_end, dt, lo, hi)
    q_new = np.minimum(np.maximum(q_free, lo), hi)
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


class CruiseEnvelope(NamedTuple):
    """What a cruise command flies within (``action.motion_mode: cruise``)."""

    home: np.ndarray  # (3,) m, where a UAV without horizontal speed heads (the box centre)
    v_cruise: float  # m/s, the horizontal speed of the zero action (V*)
    speed_range: float  # the horizontal speed is v_cruise·(1 ± speed_range)
    a_max: float  # m/s², the lateral acceleration of a full turn
    v_max: float  # m/s, the vertical speed of a full climb command
    dt: float  # s, the slot


def cruise_acceleration(
    q: np.ndarray, v: np.ndarray, u: np.ndarray, env: CruiseEnvelope
) -> np.ndarray:
    """The acceleration (..., N, 3) m/s² that a cruise command asks of the autopilot.

    ``u`` (..., N, 3) in [−1, 1] is (turn, speed, climb): the horizontal heading ψ of the
    velocity ``v`` (..., N, 3) m/s turns by u_turn·(a_max/V)·δt, the rate at which a
    lateral acceleration a_max turns a flight at the commanded horizontal speed
    V = v_cruise·(1 + speed_range·u_speed) m/s; the vertical speed is v_max·u_climb
    (the fields of ``env``). A UAV
    without horizontal speed (at rest, or stopped by a wall of the box) heads from its
    position ``q`` (..., N, 3) m towards ``env.home``, the box's centre. The command is
    tracked as in velocity mode, a = (v_cmd − v)/δt (projected onto ‖a‖ ≤ a_max by
    :func:`step_kinematics`). The zero action holds a level flight at v_cruise on its
    heading, so a policy's default is the cruise that lasts.
    """
    speed = env.v_cruise * (1.0 + env.speed_range * u[..., 1])
    turn = u[..., 0] * (env.a_max / np.maximum(speed, 1e-9)) * env.dt
    heading = cruise_heading(q, v, env.home) + turn
    climb = env.v_max * u[..., 2]
    v_cmd = np.stack([speed * np.cos(heading), speed * np.sin(heading), climb], -1)
    return (v_cmd - v) / env.dt


def cruise_heading(q: np.ndarray, v: np.ndarray, home: np.ndarray) -> np.ndarray:
    """The heading (..., N) rad that a cruise command turns from: that of the horizontal
    velocity, or from q towards ``home`` (3,) m without horizontal speed."""
    at_rest = v[..., 0] ** 2 + v[..., 1] ** 2 < 1e-12
    to_home = home[:2] - q[..., :2]
    return np.where(
        at_rest, np.arctan2(to_home[..., 1], to_home[..., 0]), np.arctan2(v[..., 1], v[..., 0])
    )


def cruise_command(
    q: np.ndarray, v: np.ndarray, v_des: np.ndarray, env: CruiseEnvelope
) -> np.ndarray:
    """The cruise action (..., N, 3) in [−1, 1] that commands the velocity ``v_des``
    (..., N, 3) m/s: the inverse of :func:`cruise_acceleration` (same arguments) inside
    the cruise envelope (horizontal speed within v_cruise·(1 ± speed_range), a turn of at
    most a_max/V·δt per slot), clipped to it outside (a controller that brakes below it
    then flies at the envelope's slowest speed)."""
    speed = np.sqrt(v_des[..., 0] ** 2 + v_des[..., 1] ** 2)
    u_speed = (
        np.clip((speed / env.v_cruise - 1.0) / env.speed_range, -1.0, 1.0)
        if env.speed_range > 0
        else np.zeros_like(speed)
    )
    v_cmd = env.v_cruise * (1.0 + env.speed_range * u_speed)
    turn = np.arctan2(v_des[..., 1], v_des[..., 0]) - cruise_heading(q, v, env.home)
    turn = (turn + np.pi) % (2.0 * np.pi) - np.pi  # into [−π, π)
    u_turn = turn / ((env.a_max / np.maximum(v_cmd, 1e-9)) * env.dt)
    return np.clip(np.stack([u_turn, u_speed, v_des[..., 2] / env.v_max], -1), -1.0, 1.0)
