"""UAV kinematics with limits and box clamping (docs/model.md §8.2)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from uavsim.physics import step_kinematics

LO = np.array([0.0, 0.0, 100.0])
HI = np.array([500.0, 500.0, 150.0])
A_MAX, V_MAX = 5.0, 20.0


def step(q, v, a, dt=1.0, frozen=None, lo=LO, hi=HI):
    return step_kinematics(
        np.asarray(q, float),
        np.asarray(v, float),
        np.asarray(a, float),
        dt,
        A_MAX,
        V_MAX,
        lo,
        hi,
        None if frozen is None else np.asarray(frozen),
    )


def test_free_flight_position_update_hand_computed():
    # q + vδt + ½aδt² with δt = 2: (100 + 2 + 2, 100 + 4 + 0, 120 + 0 − 1)
    # v + aδt = (1 + 2, 2 + 0, 0 − 1); no limit binds (‖a‖ = 1.118, ‖v'‖ = 3.16).
    out = step([[100.0, 100.0, 120.0]], [[1.0, 2.0, 0.0]], [[1.0, 0.0, -0.5]], dt=2.0)
    np.testing.assert_allclose(out.q, [[104.0, 104.0, 119.0]], atol=1e-12)
    np.testing.assert_allclose(out.v, [[3.0, 2.0, -1.0]], atol=1e-12)
    np.testing.assert_allclose(out.overshoot, [0.0])


def test_acceleration_projected_onto_ball():
    # a = (6, 8, 0), ‖a‖ = 10 → (3, 4, 0); from rest in 1 s: v' = (3, 4, 0), Δq = (1.5, 2, 0).
    out = step([[250.0, 250.0, 125.0]], [[0.0, 0.0, 0.0]], [[6.0, 8.0, 0.0]])
    np.testing.assert_allclose(out.v, [[3.0, 4.0, 0.0]], atol=1e-12)
    np.testing.assert_allclose(out.q, [[251.5, 252.0, 125.0]], atol=1e-12)


def test_speed_rescaled_to_v_max():
    # v = 19 m/s, a = 5 m/s² along x: v + aδt = 24 → 20; q' = q + (19 + 20)/2 = q + 19.5.
    out = step([[100.0, 250.0, 125.0]], [[19.0, 0.0, 0.0]], [[5.0, 0.0, 0.0]])
    np.testing.assert_allclose(out.v, [[20.0, 0.0, 0.0]], atol=1e-12)
    np.testing.assert_allclose(out.q, [[119.5, 250.0, 125.0]], atol=1e-12)


@settings(max_examples=200)
@given(seed=st.integers(0, 2**32 - 1), dt=st.floats(0.1, 2.0))
def test_limits_respected_in_free_space(seed, dt):
    rng = np.random.default_rng(seed)
    n = 5
    v = rng.normal(size=(n, 3))
    v *= rng.uniform(0, V_MAX, (n, 1)) / np.linalg.norm(v, axis=-1, keepdims=True)
    a = rng.normal(size=(n, 3)) * rng.uniform(0, 20, (n, 1))
    q = np.tile([0.0, 0.0, 0.0], (n, 1))
    big_lo, big_hi = np.full(3, -1e6), np.full(3, 1e6)
    out = step(q, v, a, dt=dt, lo=big_lo, hi=big_hi)
    assert np.all(np.linalg.norm(out.v, axis=-1) <= V_MAX * (1 + 1e-12))
    # The effective acceleration (v' − v)/δt is feasible.
    assert np.all(np.linalg.norm(out.v - v, axis=-1) / dt <= A_MAX * (1 + 1e-9))
    # Position is the trapezoid of the velocities (constant effective acceleration).
    np.testing.assert_allclose(out.q, q + 0.5 * (v + out.v) * dt, atol=1e-9)
    # When neither limit binds, v' = v + aδt and q' = q + vδt + ½aδt².
    free = (np.linalg.norm(a, axis=-1) <= A_MAX) & (np.linalg.norm(v + a * dt, axis=-1) <= V_MAX)
    np.testing.assert_allclose(out.v[free], (v + a * dt)[free], atol=1e-9)
    np.testing.assert_allclose(out.q[free], (q + v * dt + 0.5 * a * dt**2)[free], atol=1e-9)


def test_boundary_clamp_zeroes_outward_velocity_and_reports_overshoot():
    # x: 495 + 10 = 505 → clamped to 500, overshoot 5, v_x zeroed, v_y kept.
    out = step([[495.0, 250.0, 125.0]], [[10.0, 3.0, 0.0]], [[0.0, 0.0, 0.0]])
    np.testing.assert_allclose(out.q, [[500.0, 253.0, 125.0]])
    np.testing.assert_allclose(out.v, [[0.0, 3.0, 0.0]])
    np.testing.assert_allclose(out.overshoot, [5.0])


def test_boundary_clamp_corner_and_altitude():
    # (498 + 4, 1 − 3, 148 + 4) → overshoot √(2² + 2² + 2²), every component zeroed.
    out = step([[498.0, 1.0, 148.0]], [[4.0, -3.0, 4.0]], [[0.0, 0.0, 0.0]])
    np.testing.assert_allclose(out.q, [[500.0, 0.0, 150.0]])
    np.testing.assert_allclose(out.v, [[0.0, 0.0, 0.0]])
    np.testing.assert_allclose(out.overshoot, [np.sqrt(12.0)])
    # Below h_min: 101 − 3 = 98 → 100, overshoot 2.
    out = step([[250.0, 250.0, 101.0]], [[0.0, 0.0, -3.0]], [[0.0, 0.0, 0.0]])
    np.testing.assert_allclose(out.q, [[250.0, 250.0, 100.0]])
    np.testing.assert_allclose(out.v, [[0.0, 0.0, 0.0]])
    np.testing.assert_allclose(out.overshoot, [2.0])


def test_boundary_clamp_keeps_inward_end_velocity():
    # x(τ) = 499 + 4τ − 2.5τ² ends at 500.5 (clamped to 500; the end velocity −1 points
    # inward) after peaking at τ = 0.8 at 500.6: the slot's overshoot is 0.6 m.
    out = step([[499.0, 250.0, 125.0]], [[4.0, 0.0, 0.0]], [[-5.0, 0.0, 0.0]])
    np.testing.assert_allclose(out.q, [[500.0, 250.0, 125.0]])
    np.testing.assert_allclose(out.v, [[-1.0, 0.0, 0.0]])
    np.testing.assert_allclose(out.overshoot, [0.6])


def test_a_path_that_leaves_the_box_and_returns_within_the_slot_is_counted():
    # z(τ) = 149 + 4τ − 2.5τ² peaks at 150.6 (τ = 0.8) and ends at 150.5; from 148 the
    # same motion peaks at 149.6 and stays inside.
    out = step([[250.0, 250.0, 149.0]], [[0.0, 0.0, 4.0]], [[0.0, 0.0, -5.0]])
    np.testing.assert_allclose(out.overshoot, [0.6])
    out = step([[250.0, 250.0, 148.0]], [[0.0, 0.0, 4.0]], [[0.0, 0.0, -5.0]])
    np.testing.assert_allclose(out.overshoot, [0.0])
    # out and back: x(τ) = 0.5 − 3τ + 2.5τ² dips to −0.4 at τ = 0.6 and ends at 0 (inside)
    out = step([[0.5, 250.0, 125.0]], [[-3.0, 0.0, 0.0]], [[5.0, 0.0, 0.0]])
    np.testing.assert_allclose(out.overshoot, [0.4])
    np.testing.assert_allclose(out.q[0, 0], 0.0, atol=1e-12)


@settings(max_examples=100)
@given(seed=st.integers(0, 2**32 - 1))
def test_positions_always_inside_box_and_overshoot_is_the_paths_excursion(seed):
    rng = np.random.default_rng(seed)
    q = rng.uniform(LO, HI, (6, 3))
    # Feasible without projection: ‖a‖ ≤ 5 and ‖v + a‖ ≤ 15 + 5 = 20.
    v = rng.uniform(-15, 15, (6, 3)) / np.sqrt(3)
    a = rng.uniform(-5, 5, (6, 3)) / np.sqrt(3)
    out = step(q, v, a)
    assert np.all(out.q >= LO) and np.all(out.q <= HI)
    free = q + v + 0.5 * a
    np.testing.assert_allclose(out.q, np.clip(free, LO, HI), atol=1e-9)
    # oracle: the per-axis farthest excess over a dense sampling of the slot's path
    tau = np.linspace(0.0, 1.0, 4001)[:, None, None]
    path = q + v * tau + 0.5 * a * tau**2  # (T, 6, 3)
    excess = np.max(np.maximum(LO - path, 0) + np.maximum(path - HI, 0), axis=0)
    np.testing.assert_allclose(out.overshoot, np.linalg.norm(excess, axis=-1), atol=1e-5)


def test_frozen_uavs_do_not_move():
    q = np.array([[100.0, 100.0, 120.0], [200.0, 200.0, 130.0]])
    v = np.array([[5.0, 0.0, 0.0], [5.0, 0.0, 0.0]])
    a = np.array([[5.0, 0.0, 0.0], [5.0, 0.0, 0.0]])
    out = step(q, v, a, frozen=[True, False])
    np.testing.assert_array_equal(out.q[0], q[0])
    np.testing.assert_array_equal(out.v[0], [0.0, 0.0, 0.0])
    assert out.mean_speed[0] == 0.0
    assert out.overshoot[0] == 0.0
    np.testing.assert_allclose(out.q[1], [207.5, 200.0, 130.0])
    np.testing.assert_allclose(out.v[1], [10.0, 0.0, 0.0])
    # Mean speed of a straight speed-up 5 → 10 m/s is 7.5 m/s.
    assert out.mean_speed[1] == pytest.approx(7.5, rel=1e-12)


def test_batched_shapes():
    q = np.full((4, 3, 3), 120.0)
    out = step(q, np.zeros((4, 3, 3)), np.ones((4, 3, 3)))
    assert out.q.shape == (4, 3, 3) and out.overshoot.shape == (4, 3)
    assert out.mean_speed.shape == (4, 3)
