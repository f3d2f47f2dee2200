"""Water-filling (exact and bisection), ZF precoding and the baseline beamformers
(docs/model.md §8.5) against hand-computed cases, KKT conditions and linear-algebra identities."""

from __future__ import annotations

import numpy as np
import pytest
from _helpers import complex_normal
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from uavsim.physics import (
    equal_beams,
    equal_ones_beams,
    free_beams,
    steered_free_beams,
    water_filling,
    water_filling_bisection,
    water_filling_exact,
    zf_precoder,
    zf_water_filling,
)

SOLVERS = [water_filling_exact, water_filling_bisection]
NOISE_W = 10 ** (-9.5)  # −65 dBm
INF = np.inf

# ---------------------------------------------------------------- water-filling


@pytest.mark.parametrize("solve", SOLVERS)
@pytest.mark.parametrize(
    ("n", "p_max", "expected"),
    [
        # Level L = (3 + 1 + 2)/2 = 3 with two active (4 ≥ 3 stays off): [2, 1, 0].
        ([1.0, 2.0, 4.0], 3.0, [2.0, 1.0, 0.0]),
        # Order must not matter.
        ([4.0, 1.0, 2.0], 3.0, [0.0, 2.0, 1.0]),
        # All active: L = (6 + 6)/3 = 4 → [3, 2, 1].
        ([1.0, 2.0, 3.0], 6.0, [3.0, 2.0, 1.0]),
        # Equal noise: equal split.
        ([1.0, 1.0, 1.0, 1.0], 2.0, [0.5, 0.5, 0.5, 0.5]),
        # One UD gets everything.
        ([5.0], 2.0, [2.0]),
        # Level exactly at the next floor (L = 3 = n_2): the second gets 0.
        ([1.0, 3.0], 2.0, [2.0, 0.0]),
        # inf (inactive) entries get 0; the rest as [1, 2] with P = 3: L = 3.
        ([1.0, INF, 2.0], 3.0, [2.0, 0.0, 1.0]),
        # All inactive: all zeros.
        ([INF, INF, INF], 3.0, [0.0, 0.0, 0.0]),
        # No power: all zeros.
        ([1.0, 2.0], 0.0, [0.0, 0.0]),
    ],
)
def test_water_filling_hand_cases(solve, n, p_max, expected):
    p = solve(np.array(n), p_max)
    np.testing.assert_allclose(p, expected, rtol=0, atol=1e-8 * max(p_max, 1.0))
    assert np.all(p >= 0)
    assert np.all(np.isfinite(p))
    if np.any(np.isfinite(n)):
        assert np.sum(p) == pytest.approx(p_max, rel=1e-8, abs=1e-300)


@pytest.mark.parametrize("solve", SOLVERS)
def test_water_filling_batched_with_per_row_power(solve):
    n = np.array([[1.0, 2.0, 4.0], [1.0, 2.0, 3.0], [INF, INF, INF], [1.0, INF, 2.0]])
    p_max = np.array([3.0, 6.0, 5.0, 3.0])
    expected = np.array([[2, 1, 0], [3, 2, 1], [0, 0, 0], [2, 0, 1]], dtype=float)
    np.testing.assert_allclose(solve(n, p_max), expected, atol=1e-8 * 6)


def test_water_filling_dispatch():
    n = np.array([1.0, 2.0, 4.0])
    np.testing.assert_allclose(water_filling(n, 3.0, "exact"), [2, 1, 0], atol=1e-12)
    np.testing.assert_allclose(water_filling(n, 3.0, "bisection"), [2, 1, 0], atol=3e-9)


@st.composite
def water_problems(draw):
    """(n, p_max): n = p_max·10^U(−6, 6) spanning 12 orders of magnitude relative to the
    budget (so float64 can resolve the level to 1e−9·p_max), some entries inf, random
    leading batch axes, p_max scalar or per batch element over 1e−6 … 1e3 W."""
    lead = draw(st.lists(st.integers(1, 3), min_size=0, max_size=2).map(tuple))
    k = draw(st.integers(1, 12))
    shape = (*lead, k)
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    scalar_p = draw(st.booleans())
    log_p = rng.uniform(-6, 3) if scalar_p else rng.uniform(-6, 3, size=lead)
    p_max = 10.0**log_p
    p_b = np.broadcast_to(p_max, lead)[..., None]
    n = p_b * 10.0 ** rng.uniform(-6, 6, size=shape)
    inactive = rng.uniform(size=shape) < draw(st.sampled_from([0.0, 0.2, 0.6]))
    n = np.where(inactive, np.inf, n)
    return n, (float(p_max) if scalar_p else p_max)


@settings(max_examples=300)
@given(water_problems())
def test_water_filling_exact_satisfies_kkt(problem):
    """Independent oracle for the exact solver: the KKT conditions of
    max Σ log(1 + p/n) s.t. Σp = P — active UDs share one level L = n_k + p_k, every
    inactive finite UD has n_k ≥ L, inf entries get 0, and Σp = P."""
    n, p_max = problem
    p = water_filling_exact(n, p_max)
    P = np.broadcast_to(np.asarray(p_max, dtype=float), n.shape[:-1])
    assert p.shape == n.shape
    assert np.all(np.isfinite(p)) and np.all(p >= 0)
    finite = np.isfinite(n)
    assert np.all(p[~finite] == 0)
    for idx in np.ndindex(n.shape[:-1]):
        nk, pk, fk, Pk = n[idx], p[idx], finite[idx], P[idx]
        if not fk.any():
            assert np.all(pk == 0)
            continue
        assert np.sum(pk) == pytest.approx(Pk, rel=1e-9, abs=0)
        active = pk > 0
        assert active.any()
        level = nk[active] + pk[active]
        np.testing.assert_allclose(level, level.mean(), rtol=0, atol=1e-9 * Pk)
        assert np.all(nk[fk & ~active] >= level.mean() - 1e-9 * Pk)


@settings(max_examples=300)
@given(water_problems())
def test_water_filling_bisection_matches_exact(problem):
    n, p_max = problem
    exact = water_filling_exact(n, p_max)
    bis = water_filling_bisection(n, p_max)
    P = np.broadcast_to(np.asarray(p_max, dtype=float), n.shape[:-1])[..., None]
    assert bis.shape == n.shape
    assert np.all(np.isfinite(bis))
    assert np.all(np.abs(bis - exact) <= 1e-8 * P)
    # Stopping rule of Algorithm 1: |Σp − P| ≤ 1e−9·P wherever a UD is active.
    any_active = np.any(np.isfinite(n), axis=-1)
    err = np.abs(np.sum(bis, axis=-1) - P[..., 0])
    assert np.all(err[any_active] <= 1e-9 * P[..., 0][any_active] * (1 + 1e-6))


@settings(max_examples=50)
@given(hnp.arrays(np.float64, st.integers(1, 8), elements=st.floats(1e-3, 1e3)))
def test_water_filling_permutation_equivariant(n):
    perm = np.random.default_rng(len(n)).permutation(len(n))
    for solve in SOLVERS:
        np.testing.assert_allclose(solve(n[perm], 2.0), solve(n, 2.0)[perm], atol=1e-8 * 2.0)


@pytest.mark.parametrize("solve", SOLVERS)
@pytest.mark.parametrize("ratio", [1e2, 1e6, 1e8])
def test_water_filling_single_active_ud_gets_exactly_p_max(solve, ratio):
    """One active UD must get exactly P_max (Σp = P_max, docs/model.md §8.5,
    ε = 1e−9·P_max) whatever its noise-to-gain ratio n. n/P_max = 1e8 is P_max = −30 dBm (the low
    end of the
    P_max sweep) and n = 100 W, i.e. a −115 dB effective gain at σ² = −65 dBm: a blocked
    (−10 dB) link at ~700 m in a −10 dB Rayleigh fade on a single-antenna UAV. Both
    solvers compute p = L − n with L ≈ n, which loses ~n/P_max·1e−16 relative accuracy."""
    p_max = 1e-6
    p = solve(np.array([ratio * p_max, np.inf]), p_max)
    assert p[1] == 0.0
    assert p[0] == pytest.approx(p_max, rel=1e-9, abs=0)


# ------------------------------------------------------------------------ ZF


def test_zf_hand_case_2x2():
    """H = [[1, 1], [0, 1]]: G = H Hᴴ = [[2, 1], [1, 1]], G⁻¹ = [[1, −1], [−1, 2]], so the
    gains are 1/1 = 1 and 1/2 = 0.5; W̃ = Hᴴ G⁻¹ = [[1, −1], [0, 1]] → unit columns
    (1, 0) and (−1, 1)/√2."""
    H = np.array([[1.0, 1.0], [0.0, 1.0]], dtype=complex)
    W_dir, gain = zf_precoder(H, regularization=0.0)
    np.testing.assert_allclose(gain, [1.0, 0.5], rtol=1e-12)
    np.testing.assert_allclose(
        W_dir, np.array([[1, -1], [0, 1]]) / np.array([1, np.sqrt(2)]), atol=1e-12
    )
    # With σ² = 1 and P = 3: n/g = [1, 2] → p = [2, 1]; received |H W|² diag = g·p.
    W = zf_water_filling(H, 3.0, 1.0, regularization=0.0)
    np.testing.assert_allclose(np.sum(np.abs(W) ** 2, axis=0), [2.0, 1.0], rtol=1e-12)
    rx = np.abs(H @ W) ** 2
    np.testing.assert_allclose(np.diag(rx), [2.0, 0.5], rtol=1e-12)
    np.testing.assert_allclose(rx - np.diag(np.diag(rx)), 0.0, atol=1e-24)


def test_zf_orthogonal_rows():
    # Orthogonal rows: ZF is matched filtering, gains are the row powers 1 and 4.
    H = np.array([[1.0, 0.0, 0.0], [0.0, 2.0j, 0.0]])
    W_dir, gain = zf_precoder(H, regularization=0.0)
    np.testing.assert_allclose(gain, [1.0, 4.0], rtol=1e-12)
    np.testing.assert_allclose(np.abs(W_dir), [[1, 0], [0, 1], [0, 0]], atol=1e-12)


@st.composite
def zf_problems(draw):
    lead = draw(st.lists(st.integers(1, 3), min_size=0, max_size=2).map(tuple))
    n_r = draw(st.integers(1, 9))
    k = draw(st.integers(1, n_r))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    p_max = 10.0 ** rng.uniform(-6, 3)
    # Per-UD row power such that σ²/‖h‖² spans 1e−4 … 1e4 times p_max (the simulator's
    # links: ‖h‖² ≈ 1e−9 … 1e−6 W/W, σ² = 10^−9.5 W, P_max = 1e−6 … 1e3 W).
    row_power = NOISE_W / (p_max * 10.0 ** rng.uniform(-4, 4, size=(*lead, k, 1)))
    H = np.sqrt(row_power / (2 * n_r)) * complex_normal(rng, (*lead, k, n_r))
    mask = rng.uniform(size=(*lead, k)) < 0.75
    return H, mask, p_max


@settings(max_examples=150)
@given(zf_problems())
def test_zf_nulls_intra_uav_interference_and_gain_formula(problem):
    H, mask, _ = problem
    W_dir, gain = zf_precoder(H, mask, regularization=0.0)
    assert np.all(np.isfinite(W_dir)) and np.all(np.isfinite(gain))
    for idx in np.ndindex(H.shape[:-2]):
        m = mask[idx]
        Wd = W_dir[idx]
        # Inactive columns and gains are zero.
        assert np.all(Wd[:, ~m] == 0) and np.all(gain[idx][~m] == 0)
        if not m.any():
            continue
        Ha = H[idx][m]
        Wa = Wd[:, m]
        np.testing.assert_allclose(np.linalg.norm(Wa, axis=0), 1.0, rtol=1e-9)
        R = Ha @ Wa
        diag = np.abs(np.diag(R))
        off = np.abs(R - np.diag(np.diag(R)))
        assert np.all(off <= 1e-7 * diag.max())
        # Effective gain g_k = 1/[(H Hᴴ)⁻¹]_kk of the active rows (docs/model.md §8.5).
        Ginv = np.linalg.inv(Ha @ Ha.conj().T)
        np.testing.assert_allclose(gain[idx][m], 1.0 / np.real(np.diag(Ginv)), rtol=1e-6)
        np.testing.assert_allclose(gain[idx][m], diag**2, rtol=1e-9)


@settings(max_examples=150)
@given(zf_problems(), st.sampled_from(["exact", "bisection"]))
def test_zf_water_filling_total_power_and_masking(problem, solver):
    H, mask, p_max = problem
    noise = NOISE_W
    W = zf_water_filling(H, p_max, noise, mask, solver=solver, regularization=1e-10)
    assert W.shape == (*H.shape[:-2], H.shape[-1], H.shape[-2])
    assert np.all(np.isfinite(W))
    fro = np.sum(np.abs(W) ** 2, axis=(-2, -1))
    any_active = np.any(mask, axis=-1)
    tol = 1e-9 if solver == "exact" else 2e-9
    np.testing.assert_allclose(fro[any_active], p_max, rtol=tol)
    assert np.all(fro[~any_active] == 0)
    assert np.all(np.where(mask[..., None, :], 0.0, W) == 0)
    # Powers are the water-filling of σ²/g_k (hand-independent check via KKT level).
    _, gain = zf_precoder(H, mask, regularization=1e-10)
    p = np.sum(np.abs(W) ** 2, axis=-2)
    for idx in np.ndindex(H.shape[:-2]):
        act = p[idx] > 0
        if act.any():
            level = noise / gain[idx][act] + p[idx][act]
            np.testing.assert_allclose(level, level.mean(), rtol=0, atol=1e-8 * p_max)


def test_zf_coincident_uds_no_nan(rng):
    # Two identical rows (co-located UDs) and one distinct, with the simulator's δ.
    row = 1e-4 * complex_normal(rng, (16,))
    other = 1e-4 * complex_normal(rng, (16,))
    H = np.stack([row, row, other])
    W_dir, gain = zf_precoder(H, regularization=1e-10)
    assert np.all(np.isfinite(W_dir)) and np.all(np.isfinite(gain))
    W = zf_water_filling(H, 1.0, 10 ** (-9.5), regularization=1e-10)
    assert np.all(np.isfinite(W))
    assert np.sum(np.abs(W) ** 2) == pytest.approx(1.0, rel=1e-9)
    # All rows identical (a rank-one Gram matrix) and batched.
    H3 = np.broadcast_to(row, (2, 4, 16)).copy()
    W3 = zf_water_filling(H3, np.array([1.0, 2.0]), 10 ** (-9.5), regularization=1e-10)
    assert np.all(np.isfinite(W3))
    np.testing.assert_allclose(np.sum(np.abs(W3) ** 2, axis=(-2, -1)), [1.0, 2.0], rtol=1e-9)


def test_zf_all_masked_is_zero(rng):
    H = complex_normal(rng, (3, 4))
    W = zf_water_filling(H, 1.0, 1e-9, np.zeros(3, dtype=bool))
    assert W.shape == (4, 3)
    assert np.all(W == 0)


def test_zf_masked_equals_reduced_problem(rng):
    # Masking UDs out gives the same beams as removing their rows.
    H = complex_normal(rng, (4, 5))
    mask = np.array([True, False, True, True])
    W = zf_water_filling(H, 2.0, 0.1, mask)
    W_red = zf_water_filling(H[mask], 2.0, 0.1)
    np.testing.assert_allclose(W[:, mask], W_red, atol=1e-12)
    assert np.all(W[:, ~mask] == 0)


# ------------------------------------------------------------ baselines


def test_equal_ones_beams_hand_case():
    mask = np.array([True, False, True])
    W = equal_ones_beams(mask, 4, 2.0)
    # √(P/(|U| N_r)) = √(2/(2·4)) = 0.5 in every entry of each active column.
    assert W.shape == (4, 3)
    np.testing.assert_allclose(W[:, [0, 2]], 0.5, rtol=1e-15)
    assert np.all(W[:, 1] == 0)
    assert np.sum(np.abs(W) ** 2) == pytest.approx(2.0, rel=1e-12)


def test_equal_ones_beams_batched_per_row_power():
    mask = np.array([[True, True, True, True], [True, False, False, False], [False] * 4])
    p = np.array([1.0, 9.0, 5.0])
    W = equal_ones_beams(mask, 9, p)
    assert W.shape == (3, 9, 4)
    np.testing.assert_allclose(W[0], np.sqrt(1.0 / 36.0), rtol=1e-12)
    np.testing.assert_allclose(W[1][:, 0], 1.0, rtol=1e-12)  # √(9/(1·9))
    assert np.all(W[1][:, 1:] == 0) and np.all(W[2] == 0)


def test_free_beams_scaled_to_p_max(rng):
    raw = complex_normal(rng, (2, 3, 6, 4))
    mask = rng.uniform(size=(2, 3, 4)) < 0.6
    mask[0, 0] = False
    W = free_beams(raw, mask, 3.0)
    fro = np.sum(np.abs(W) ** 2, axis=(-2, -1))
    any_active = mask.any(axis=-1)
    np.testing.assert_allclose(fro[any_active], 3.0, rtol=1e-12)
    assert np.all(fro[~any_active] == 0)
    assert np.all(np.where(mask[..., None, :], 0, W) == 0)
    # The direction is the policy's: W ∝ the masked raw matrix.
    for idx in np.ndindex(2, 3):
        if any_active[idx]:
            Rm = np.where(mask[idx][None], raw[idx], 0)
            np.testing.assert_allclose(
                W[idx], Rm * np.sqrt(3.0 / np.sum(np.abs(Rm) ** 2)), rtol=1e-12
            )


def test_free_beams_zero_raw_gives_zero_not_nan():
    W = free_beams(np.zeros((4, 2), dtype=complex), np.array([True, True]), 1.0)
    assert np.all(W == 0)


def test_steered_free_beams_zero_action_is_equal_bf_and_the_action_reshapes_them(rng):
    """free_anchor steering: the zero action gives equal's geometric beams exactly; a
    full-scale action can cancel the anchor entry by entry (the box still holds −a_i),
    and every non-zero result spends p_max exactly."""
    phase = rng.uniform(0, 2 * np.pi, size=(3, 2, 4, 9))
    steering = np.exp(1j * phase)  # (B, N, K, N_r), |a_i| = 1
    mask = rng.uniform(size=(3, 2, 4)) < 0.7
    mask[0, 0] = False
    p_max = np.array([[2.0, 1.0]] * 3)
    W0 = steered_free_beams(np.zeros((3, 2, 9, 4), dtype=complex), steering, mask, p_max)
    np.testing.assert_allclose(W0, equal_beams(steering, mask, p_max), rtol=1e-12, atol=1e-15)
    raw = complex_normal(rng, (3, 2, 9, 4)) * 0.3
    W = steered_free_beams(raw, steering, mask, p_max)
    fro = np.sum(np.abs(W) ** 2, axis=(-2, -1))
    served = mask.any(-1)
    np.testing.assert_allclose(fro[served], p_max[served], rtol=1e-12)
    assert np.all(fro[~served] == 0)
    # cancelling column 0 of UAV (1, 0) entry by entry leaves the other served columns
    cancel = raw.copy()
    cancel[1, 0, :, 0] = -np.swapaxes(steering, -1, -2)[1, 0, :, 0]
    assert np.all(np.abs(cancel.real) <= 1) and np.all(np.abs(cancel.imag) <= 1)
    W1 = steered_free_beams(cancel, steering, mask, p_max)
    np.testing.assert_allclose(W1[1, 0, :, 0], 0, atol=1e-15)


def test_free_beam_action_box_expresses_the_zf_water_filling_beams_exactly(rng):
    """Pure-ppo's beam scaling is not what stops it. Any precoder that spends
    p_max, here ZF water-filling from full CSI, is one action in [−1, 1]^(2·N_r·K)
    away (divide by its largest entry), and any positive multiple of that action gives
    the same beams: magnitude is free, only the direction has to be learned."""
    H = complex_normal(rng, (5, 4, 16)) * 1e-4  # (B, K, N_r) rows h_kᴴ
    mask = np.ones((5, 4), dtype=bool)
    mask[1, 3] = False
    W = zf_water_filling(H, 2.0, 10 ** (-9.5), mask, regularization=1e-10)
    peak = np.maximum(np.abs(W.real), np.abs(W.imag)).max(axis=(-2, -1), keepdims=True)
    action = W / peak  # what the policy would output, within the action box
    assert np.abs(action.real).max() <= 1.0 and np.abs(action.imag).max() <= 1.0
    for c in (1.0, 0.3, 1e-3):
        np.testing.assert_allclose(free_beams(c * action, mask, 2.0), W, rtol=1e-9, atol=1e-15)


# ------------------------------------------------- satisfaction-aware power (zf-sat)


def test_satisfaction_power_hand_cases_in_one_batch():
    """Cheapest UDs first while their costs c_k = snr_k·n_k fit, the leftover to the next
    cheapest, or, when every UD is at its target, water-filled on top with noise n + c."""
    from uavsim.physics.beamforming import satisfaction_power

    n = np.array(
        [
            [1.0, 2.0, 4.0, INF],  # 1 + 2 fit in 5; UD 2 (cost 4) gets the leftover 2
            [1.0, 2.0, INF, INF],  # both fit (3); top-up 2 over n + c = [2, 4] → [2, 0]
            [10.0, INF, INF, INF],  # no UD fits: the cheapest gets all of p_max
            [1.0, 1.0, INF, INF],  # costs [3, 1]: UD 1 first, UD 0 the leftover 1
        ]
    )
    snr = np.array([[1.0] * 4, [1.0] * 4, [1.0] * 4, [3.0, 1.0, 1.0, 1.0]])
    p_max = np.array([5.0, 5.0, 5.0, 2.0])
    expected = np.array(
        [[1.0, 2.0, 2.0, 0.0], [3.0, 2.0, 0.0, 0.0], [5.0, 0.0, 0.0, 0.0], [1.0, 1.0, 0.0, 0.0]]
    )
    np.testing.assert_allclose(satisfaction_power(n, p_max, snr), expected, atol=1e-12)


def test_zf_satisfaction_brings_the_uds_it_powers_exactly_to_their_target():
    """Orthogonal rows with gains 1, 1/4, 1/100 and unit noise: SNR 1 costs 1, 4 and 100
    W, so 5 W bring UDs 0 and 1 exactly to SNR 1 and leave UD 2 unpowered."""
    from uavsim.physics.beamforming import zf_satisfaction

    H = np.diag([1.0, 0.5, 0.1]).astype(complex)
    W = zf_satisfaction(H, 5.0, 1.0, np.ones(3, bool), np.ones(3), regularization=0.0)
    rx = np.abs(H @ W) ** 2  # rx[k, j]: UD k's power from beam j
    np.testing.assert_allclose(np.diag(rx), [1.0, 1.0, 0.0], atol=1e-12)
    np.testing.assert_allclose((np.abs(W) ** 2).sum(), 5.0)
    np.testing.assert_allclose(rx - np.diag(np.diag(rx)), 0.0, atol=1e-12)
