"""Rotary-wing propulsion power (docs/model.md §8.3) against the spec's check values and a
term-by-term hand computation."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from uavsim.config import load_config
from uavsim.envs import UAVNetworkEnv
from uavsim.physics import PropulsionParams, energy_optimal_speed, propulsion_power
from uavsim.physics.energy import climb_power, slot_mean_speed

BATTERY_J = 20_000.0


def test_hover_power_is_p0_plus_pi():
    # P(0) = P0 + Pi = 59.03 + 79.07 = 138.10 W (docs/model.md §8.3 check value).
    assert float(propulsion_power(0.0)) == pytest.approx(138.1, abs=0.05)
    assert float(propulsion_power(0.0)) == pytest.approx(59.03 + 79.07, abs=1e-9)


def test_power_at_20_mps():
    assert float(propulsion_power(20.0)) == pytest.approx(152.1, abs=0.05)


def test_minimum_power_and_energy_optimal_speed():
    v_star = energy_optimal_speed()
    assert v_star == pytest.approx(9.7, abs=0.1)
    p_min = float(propulsion_power(v_star))
    assert p_min == pytest.approx(97.7, abs=0.05)
    # Maximum endurance ≈ 205 s (docs/model.md §8.3).
    assert BATTERY_J / p_min == pytest.approx(205.0, abs=1.0)
    # It is a minimum: both neighbours 0.5 m/s away cost more.
    assert float(propulsion_power(v_star - 0.5)) > p_min
    assert float(propulsion_power(v_star + 0.5)) > p_min


def test_hover_endurance_about_145_s():
    assert BATTERY_J / float(propulsion_power(0.0)) == pytest.approx(145.0, abs=0.5)


def test_term_by_term_value_at_10_mps():
    # Hand computation at V = 10 m/s:
    #   blade    = 59.03 (1 + 3·100/14400)                       = 60.25979 W
    #   induced  = 79.07 (√(1 + 10⁴/(4·3.6⁴)) − 100/(2·3.6²))^½
    #            = 79.07 (√15.884354 − 3.858025)^½ = 79.07·0.357058 = 28.23291 W
    #   parasite = ½·0.6·1.225·0.05·0.503·10³                    = 9.242625 W
    #   total                                                     = 97.73532 W
    assert float(propulsion_power(10.0)) == pytest.approx(97.73532, abs=1e-4)


def test_zero_parasite_and_blade_speed_terms_leave_induced_term():
    # With U_tip → ∞ and d0 → 0 only P0 + induced remain; at V = v0 the induced term is
    # Pi (√(1 + 1/4) − 1/2)^½ = Pi·0.786151.
    p = PropulsionParams(u_tip=1e12, drag_ratio=1e-300)
    assert float(propulsion_power(3.6, p)) == pytest.approx(59.03 + 79.07 * 0.7861514, abs=1e-4)


def test_induced_term_falls_with_speed():
    # docs/model.md §8.3 erratum: the correct induced term decreases with speed.
    p = PropulsionParams(p_blade=0.0, drag_ratio=1e-300)
    v = np.linspace(0.0, 20.0, 41)
    assert np.all(np.diff(propulsion_power(v, p)) < 0)


def test_power_is_elementwise_over_any_shape():
    v = np.array([[0.0, 10.0], [20.0, 10.0]])
    out = propulsion_power(v)
    assert out.shape == (2, 2)
    np.testing.assert_allclose(out, [[138.1, 97.73532], [152.1153, 97.73532]], atol=1e-4)


def _quadrature_mean_speed(v0, v1, n=200_000):
    """Mean of ‖v0 + (v1 − v0)τ‖ over τ ∈ [0, 1] by an n-point midpoint rule."""
    tau = (np.arange(n) + 0.5) / n
    return float(np.mean(np.linalg.norm(v0 + (v1 - v0) * tau[:, None], axis=-1)))


@pytest.mark.parametrize(
    ("v0", "v1", "exact"),
    [
        ([3.0, 4.0, 0.0], [3.0, 4.0, 0.0], 5.0),  # constant velocity
        ([0.0, 0.0, 0.0], [5.0, 0.0, 0.0], 2.5),  # from rest, a = 5 m/s²
        ([10.0, 0.0, 0.0], [15.0, 0.0, 0.0], 12.5),  # collinear speed-up
    ],
)
def test_slot_mean_speed_exact_cases(v0, v1, exact):
    assert float(slot_mean_speed(np.array(v0), np.array(v1))) == pytest.approx(exact, rel=1e-12)


def test_slot_mean_speed_turning_slot_matches_quadrature():
    # A feasible slot (‖Δv‖ = 5 m/s = a_max·δt) turning by 90°.
    v0, v1 = np.array([4.0, 0.0, 0.0]), np.array([0.0, 3.0, 0.0])
    ref = _quadrature_mean_speed(v0, v1)
    assert float(slot_mean_speed(v0, v1)) == pytest.approx(ref, rel=0.01)


def test_slot_mean_speed_reversing_slot():
    """A feasible slot (‖Δv‖ = 5 m/s = a_max·δt) that reverses through zero speed:
    ‖v(τ)‖ = 2.5·|1 − 2τ|, whose mean is exactly 1.25 m/s (docs/model.md §8.3 bills a slot's energy
    at its mean speed). Simpson's rule on the three points would give 0.833 m/s."""
    v0, v1 = np.array([2.5, 0.0, 0.0]), np.array([-2.5, 0.0, 0.0])
    assert float(slot_mean_speed(v0, v1)) == pytest.approx(1.25, rel=1e-9)


@settings(max_examples=100)
@given(seed=st.integers(0, 2**32 - 1), reverse=st.booleans())
def test_slot_mean_speed_random_feasible_slots(seed, reverse):
    """Feasible slots (‖v‖ ≤ 20 m/s, ‖Δv‖ ≤ a_max·δt = 5 m/s), some reversing through
    near-zero speed, against a 200 000-point midpoint rule (error < 1e−6 m/s here)."""
    rng = np.random.default_rng(seed)
    dv = rng.normal(size=3)
    dv *= rng.uniform(0.0, 5.0) / np.linalg.norm(dv)
    if reverse:  # start near −Δv/2 so that v(τ) passes close to 0
        v0 = -0.5 * dv + rng.normal(scale=0.3, size=3)
    else:
        v0 = rng.normal(size=3)
        v0 *= rng.uniform(0.0, 15.0) / np.linalg.norm(v0)
    v1 = v0 + dv
    ref = _quadrature_mean_speed(v0, v1)
    assert float(slot_mean_speed(v0, v1)) == pytest.approx(ref, rel=1e-4, abs=1e-6)


def test_hovering_uav_fails_at_slot_145():
    """With motion off, each slot costs P(0)·δt = 138.1 J: after 144 slots 113.6 J remain,
    the 145th empties the battery (docs/model.md §8.3: a hovering UAV dies at ≈ 145 s)."""
    cfg = load_config(overrides=["action.motion=false", "action.association=gain"])
    env = UAVNetworkEnv(cfg)
    env.reset(seed=0)
    action = np.zeros(env.action_space.shape, dtype=np.float32)
    for t in range(1, 147):
        _, _, _, _, info = env.step(action)
        expected = max(BATTERY_J - t * 138.1, 0.0)
        np.testing.assert_allclose(info["energy_j"], expected, atol=1e-6)
        if t < 145:
            assert not np.any(info["failed"]), t
        else:
            assert np.all(info["failed"]), t
        if t == 145:
            assert info["new_failures"] == cfg.scene.n_uavs
        if t >= 145:
            # Failed UAVs serve nobody, so every UD is unserved.
            assert np.all(info["serving"] == -1)
            assert np.all(info["satisfaction"] == 0.0)


@pytest.mark.parametrize(
    ("a", "b", "expected_w"),
    [
        (2.0, 2.0, 40.0),  # steady climb at 2 m/s: W·v_z = 20 N · 2 m/s
        (-3.0, -1.0, 0.0),  # descending is free
        (0.0, 4.0, 40.0),  # mean of a linear ramp 0 → 4 m/s
        (2.0, -2.0, 10.0),  # climbs for half the slot at a mean 1 m/s
        (-2.0, 6.0, 45.0),  # climbs for 3/4 of the slot at a mean 3 m/s
    ],
)
def test_climb_power_hand_values(a, b, expected_w):
    assert float(climb_power(a, b, 20.0)) == pytest.approx(expected_w)


@settings(max_examples=100)
@given(st.floats(-10, 10), st.floats(-10, 10))
def test_climb_power_is_the_mean_of_the_positive_vertical_speed(a, b):
    tau = np.linspace(0.0, 1.0, 200_001)
    ref = 20.0 * np.mean(np.maximum(a + (b - a) * tau, 0.0))
    assert float(climb_power(a, b, 20.0)) == pytest.approx(ref, abs=1e-3)


def test_linear_climb_costs_w_times_height_gained():
    """energy.climb: linear — a UAV climbing steadily at 2 m/s spends 40 W more than the
    same flight with climb: none; climb: none is the paper's model (no change)."""
    spent = {}
    for climb in ("none", "linear"):
        cfg = load_config(
            overrides=[
                "scene.n_uavs=1",
                "action.association=gain",
                "action.motion_mode=velocity",
                f"energy.climb={climb}",
            ]
        )
        env = UAVNetworkEnv(cfg)
        env.reset(seed=0)
        env.sim.state.q[0, 0] = [250.0, 250.0, 110.0]
        env.sim.state.v[0, 0] = [0.0, 0.0, 2.0]
        action = np.zeros(env.action_space.shape, np.float32)
        action[2] = 2.0 / cfg.kinematics.v_max
        _, _, _, _, info = env.step(action)
        spent[climb] = BATTERY_J - float(info["energy_j"][0])
    assert spent["linear"] - spent["none"] == pytest.approx(40.0)
