"""Equal beamforming as docs/model.md §8.5 reads it: each UD gets a
constant-modulus beam √(P_max/(|U| N_r))·a(u) steered to its line of sight, with equal
power per antenna element and no CSI; ``equal-ones`` keeps the identical all-ones beams."""

from __future__ import annotations

import math

import numpy as np
import pytest

from uavsim.config import load_config
from uavsim.physics import ChannelParams, channel_rows, equal_beams, received_power, upa_steering
from uavsim.sim.simulator import Simulator, make_streams

P = ChannelParams()  # 4 × 4 UPA, ρ = −30 dB, β = 2.2


def _unit(x: float, y: float) -> np.ndarray:
    """A direction from a UAV down to a ground UD with direction cosines (x, y)."""
    return np.array([x, y, -math.sqrt(1.0 - x * x - y * y)])


def _los_rows(direction: np.ndarray, dist: float, p: ChannelParams) -> np.ndarray:
    """Line-of-sight rows h_kᴴ (no fading, not blocked), (..., N_r)."""
    lead = direction.shape[:-1]
    fading = np.zeros((*lead, p.n_antennas), dtype=complex)
    return channel_rows(np.full(lead, dist), direction, np.zeros(lead, bool), fading, p)


def test_power_per_element_is_equal_and_sums_to_p_max(rng) -> None:
    u = rng.normal(size=(3, 2, 5, 3))
    u /= np.linalg.norm(u, axis=-1, keepdims=True)
    mask = rng.uniform(size=(3, 2, 5)) < 0.6
    mask[0, 0] = False  # a UAV without UDs radiates nothing
    p_max = np.array([[1.0, 2.5], [0.3, 1.0], [4.0, 0.01]])
    W = equal_beams(upa_steering(u, 4, 4), mask, p_max)
    assert W.shape == (3, 2, 16, 5)
    per_element = (np.abs(W) ** 2).sum(-1)  # (3, 2, N_r)
    has_ud = mask.any(-1)
    expected = np.where(has_ud, p_max, 0.0)[..., None] / 16 * np.ones(16)
    np.testing.assert_allclose(per_element, expected, rtol=1e-12, atol=1e-300)
    np.testing.assert_allclose((np.abs(W) ** 2).sum((-2, -1)), np.where(has_ud, p_max, 0.0))
    # constant modulus: every active entry has |w| = √(P/(|U| N_r)); inactive columns 0
    n_act = np.maximum(mask.sum(-1), 1)[..., None, None]
    modulus = np.sqrt(p_max[..., None, None] / (n_act * 16))
    expected = np.broadcast_to(np.where(mask[..., None, :], modulus, 0.0), W.shape)
    np.testing.assert_allclose(np.abs(W), expected, rtol=1e-12)


def test_a_single_los_ud_gets_array_gain_n_r() -> None:
    """Oracle: the steered beam adds the 16 elements coherently at the UD, so it hears
    N_r = 16 times what one antenna with the whole P_max delivers. An oblique UD, so that
    the conjugate beam (the wrong orientation for rows h_kᴴ) would fail."""
    u = _unit(0.6, -0.35)
    H = _los_rows(u[None], 125.0, P)  # (1, 16)
    W = equal_beams(upa_steering(u[None], 4, 4), np.array([True]), 1.0)
    one = ChannelParams(antennas_x=1, antennas_y=1)
    H1 = _los_rows(u[None], 125.0, one)  # (1, 1)
    W1 = equal_beams(upa_steering(u[None], 1, 1), np.array([True]), 1.0)
    gain = received_power(H, W)[0, 0] / received_power(H1, W1)[0, 0]
    assert gain == pytest.approx(16.0, rel=1e-12)
    wrong = received_power(H, np.conj(W))[0, 0] / received_power(H1, W1)[0, 0]
    assert wrong < 2.0


@pytest.mark.parametrize(
    ("dux", "interference"),
    [
        (0.5, 0.0),  # Σ_a e^{iπ a/2} over 4 elements = 0: orthogonal beams
        # Dirichlet kernel: |Σ_{a<4} e^{iπ a/4}| = sin(π/2)/sin(π/8), times A_y = 4
        (0.25, (4 / math.sin(math.pi / 8)) ** 2),
    ],
)
def test_two_uds_hand_case(dux: float, interference: float) -> None:
    """Two UDs of one UAV, both at LoS gain G: each hears its own beam with
    G·(P/(2N_r))·N_r² and the other's with G·(P/(2N_r))·|a_kᴴ a_j|², where a_kᴴ a_j
    factors into a Dirichlet kernel over the x elements (same u_y) times A_y."""
    u = np.stack([_unit(0.0, 0.2), _unit(dux, 0.2)])
    H = _los_rows(u, 100.0, P)  # (2, 16), both at 100 m
    W = equal_beams(upa_steering(u, 4, 4), np.array([True, True]), 2.0)
    rx = received_power(H, W)  # (receiver, beam)
    G = 1e-3 * 100.0**-2.2 * P.rician_k / (1 + P.rician_k)  # LoS part of the gain
    per_beam = 2.0 / (2 * 16)
    np.testing.assert_allclose(np.diag(rx), G * per_beam * 16**2, rtol=1e-12)
    np.testing.assert_allclose(rx[0, 1], G * per_beam * interference, rtol=1e-9, atol=1e-22)
    np.testing.assert_allclose(rx[1, 0], rx[0, 1], rtol=1e-9, atol=1e-22)


@pytest.mark.parametrize("method", ["equal", "equal-ones"])
def test_oblique_los_link_in_the_simulator(method: str) -> None:
    """One UAV at (250, 250, 100) m, its UD at (325, 250): d = 125 m, u = (0.6, 0, −0.8),
    LoS only (ς → ∞). ``equal`` keeps the array gain: SNR = P ρ d^−β N_r / σ².
    ``equal-ones`` hears |Σ_i a_i|²/N_r = (4 sin(1.2π)/sin(0.3π))²/16 = 0.528 of one
    antenna's P ρ d^−β instead of 16."""
    cfg = load_config(
        overrides=[
            "scene.n_uavs=1",
            "users.n_users=1",
            "users.indoor_fraction=0",
            "obstacles.n_cylinders=0",
            "obstacles.n_rectangles=0",
            "channel.rician_k=1e14",
            f"beamforming.method={method}",
            "action.motion=false",
            "action.association=gain",
            "scene.duration=5",
        ]
    )
    sim = Simulator(cfg, make_streams(0, 1))
    sim.reset()
    sim.state.q[:] = [[[250.0, 250.0, 100.0]]]
    sim.state.ud[:] = [[[325.0, 250.0]]]
    _, _, _, info = sim.step(np.zeros((1, sim.action_layout.size)))
    ones = (4 * math.sin(1.2 * math.pi) / math.sin(0.3 * math.pi)) ** 2 / 16
    array = 16.0 if method == "equal" else ones
    snr = 1.0 * 1e-3 * 125.0**-2.2 * array / 10**-9.5
    assert info["rate_mbps"][0, 0] == pytest.approx(math.log2(1 + snr), rel=1e-6)
