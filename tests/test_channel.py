"""UPA steering, Rician channel rows with blockage, and SINR / rate (docs/model.md §8.4)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from uavsim.physics import (
    ChannelParams,
    channel_rows,
    downlink_sinr,
    draw_fading,
    large_scale_gain_db,
    link_geometry,
    received_power,
    shannon_rate_mbps,
    upa_steering,
)
from uavsim.physics.rates import beam_slot_sinr


def test_link_geometry_hand_case():
    uav = np.array([[0.0, 0.0, 100.0]])
    ud = np.array([[75.0, 0.0], [0.0, 0.0]])
    dist, direction = link_geometry(uav, ud)
    np.testing.assert_allclose(dist, [[125.0, 100.0]])  # 3-4-5 triangle ×25
    np.testing.assert_allclose(direction[0, 0], [0.6, 0.0, -0.8])
    np.testing.assert_allclose(direction[0, 1], [0.0, 0.0, -1.0])


def test_upa_steering_matches_literal_loop():
    rng = np.random.default_rng(1)
    u = rng.normal(size=3)
    u /= np.linalg.norm(u)
    ax, ay = 3, 4
    a = upa_steering(u, ax, ay)
    ref = np.array(
        [
            complex(
                math.cos(-math.pi * (u[0] * i + u[1] * j)),
                math.sin(-math.pi * (u[0] * i + u[1] * j)),
            )
            for i in range(ax)
            for j in range(ay)
        ]
    )
    assert a.shape == (12,)
    np.testing.assert_allclose(a, ref, atol=1e-12)


def test_upa_steering_straight_down_is_all_ones():
    a = upa_steering(np.array([0.0, 0.0, -1.0]), 4, 4)
    np.testing.assert_allclose(a, np.ones(16), atol=1e-15)
    # u_x = 1 (horizon along x): element (a_x, a_y) has phase −π a_x → (−1)^a_x.
    a = upa_steering(np.array([1.0, 0.0, 0.0]), 2, 2)
    np.testing.assert_allclose(a, [1, 1, -1, -1], atol=1e-12)


def test_large_scale_gain_hand_values():
    p = ChannelParams()
    d = np.array([1.0, 100.0, 100.0, 10.0])
    b = np.array([False, False, True, True])
    # −30 dB at 1 m; −30 − 22·log10(100) = −74 dB; blocked adds −10 dB; at 10 m: −52 − 10.
    np.testing.assert_allclose(large_scale_gain_db(d, b, p), [-30.0, -74.0, -84.0, -62.0])


def test_channel_rows_los_only_power():
    """With zero fading an unblocked row is √(ρ d^−β)·√(ς/(1+ς))·a: its squared norm is
    ρ d^−β · ς/(1+ς) · N_r = 1e−3 · 100^−2.2 · (10/11) · 16."""
    p = ChannelParams()
    dist = np.array([[100.0]])
    direction = np.array([[[0.6, 0.0, -0.8]]])
    rows = channel_rows(dist, direction, np.array([[False]]), np.zeros((1, 1, 16)), p)
    expected = 1e-3 * 100.0**-2.2 * (10 / 11) * 16
    assert np.sum(np.abs(rows) ** 2) == pytest.approx(expected, rel=1e-12, abs=0)
    # Rows are h^H: conj of the steering vector times the amplitude.
    amp = math.sqrt(1e-3 * 100.0**-2.2 * 10 / 11)
    np.testing.assert_allclose(rows[0, 0], amp * np.conj(upa_steering(direction[0, 0], 4, 4)))


def test_channel_rows_blocked_is_rayleigh_with_extra_loss():
    """A blocked link has ς → 0 (fading only) and −10 dB: row = conj(√(ρ d^−β/10)·g)."""
    p = ChannelParams()
    rng = np.random.default_rng(3)
    g = draw_fading(rng, (1, 1, 16))
    rows = channel_rows(
        np.array([[50.0]]), np.array([[[0.0, 0.0, -1.0]]]), np.array([[True]]), g, p
    )
    amp = math.sqrt(1e-3 * 50.0**-2.2 * 0.1)
    np.testing.assert_allclose(rows, np.conj(amp * g), rtol=1e-12)


def test_draw_fading_is_unit_variance_circular():
    g = draw_fading(np.random.default_rng(0), (200_000,))
    assert g.dtype == np.complex128
    assert np.mean(np.abs(g) ** 2) == pytest.approx(1.0, abs=0.01)
    assert abs(np.mean(g)) < 0.01
    assert abs(np.mean(g**2)) < 0.01  # circular: E[g²] = 0
    # Same generator state → same numbers.
    np.testing.assert_array_equal(
        draw_fading(np.random.default_rng(5), (4, 3)), draw_fading(np.random.default_rng(5), (4, 3))
    )


def test_received_power_and_sinr_hand_case():
    # Two UDs, two beams of one UAV: UD0 gets 4 from its beam 0 and 1 from beam 1.
    H = np.array([[2.0, 0.0], [0.0, 1.0]], dtype=complex)
    W = np.array([[1.0, 0.0], [0.5, 3.0]], dtype=complex)
    rx = received_power(H, W)
    np.testing.assert_allclose(rx, [[4.0, 0.0], [0.25, 9.0]])
    sinr = downlink_sinr(rx, np.array([0, 1]), noise_power=1.0)
    np.testing.assert_allclose(sinr, [4.0 / 1.0, 9.0 / (0.25 + 1.0)])
    # Other UAVs' power (shared spectrum) adds to the interference.
    sinr = downlink_sinr(rx, np.array([0, 1]), noise_power=1.0, rx_other=np.array([1.0, 0.75]))
    np.testing.assert_allclose(sinr, [4.0 / 2.0, 9.0 / 2.0])


def test_beam_slot_sinr_is_downlink_sinr_with_slot_s_on_beam_s():
    # the simulator's per-slot SINR reads |H W|²'s diagonal directly; it must stay the
    # general formula with UD s served by beam s, bit for bit, with and without rx_other
    rng = np.random.default_rng(3)
    H = rng.normal(size=(4, 2, 5, 8)) + 1j * rng.normal(size=(4, 2, 5, 8))
    W = rng.normal(size=(4, 2, 8, 5)) + 1j * rng.normal(size=(4, 2, 8, 5))
    other = rng.uniform(0.0, 2.0, (4, 2, 5))
    own = np.broadcast_to(np.arange(5), (4, 2, 5))
    for rx_other in (0.0, other):
        want = downlink_sinr(received_power(H, W), own, 0.3, rx_other)
        got = beam_slot_sinr(H, W, 0.3, rx_other)
        assert got.tobytes() == np.ascontiguousarray(want).tobytes()


def test_shannon_rate_hand_values():
    # B0 log2(1 + SINR): SINR 1 → 1 Mbit/s at 1 MHz; 3 → 2; 0 → 0; 2 MHz, 15 → 8.
    np.testing.assert_allclose(shannon_rate_mbps(np.array([1.0, 3.0, 0.0]), 1e6), [1, 2, 0])
    assert float(shannon_rate_mbps(15.0, 2e6)) == pytest.approx(8.0)
