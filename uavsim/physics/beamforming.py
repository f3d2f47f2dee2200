"""Zero-forcing precoding, water-filling (Algorithm 1) and the baseline beamformers.

Shapes: channel rows ``H`` (..., K, N_r) with UD k receiving ``H[..., k, :] @ W[..., :, j]``
from beam j; precoders ``W`` (..., N_r, K); powers in W. ``mask`` (..., K) marks the
active UDs (rows that are really served); inactive columns of W are zero.
"""

from __future__ import annotations

from typing import Literal

import numpy as np

_TINY = 1e-300


def water_filling_exact(noise_over_gain: np.ndarray, p_max: np.ndarray | float) -> np.ndarray:
    """Exact water-filling by sorting: p_k = [L − n_k]^+ with Σ p_k = p_max.

    noise_over_gain: (..., K), n_k = σ²/g_k in W; ``inf`` marks an inactive UD (p = 0).
    p_max: scalar or (...) W. Returns (..., K) W; all zeros where no UD is active. The
    level is measured from min n_k, so Σp = p_max holds to rounding even when n ≫ p_max.
    """
    n = np.asarray(noise_over_gain, dtype=float)
    P = np.broadcast_to(np.asarray(p_max, dtype=float), n.shape[:-1])[..., None]
    srt = np.sort(n, axis=-1)
    finite = np.isfinite(srt)
    base = np.where(finite[..., :1], srt[..., :1], 0.0)  # min n_k
    rel = np.where(finite, srt - base, 0.0)
    level = (P + np.cumsum(rel, axis=-1)) / np.arange(1, n.shape[-1] + 1)  # above base
    valid = finite & (level > rel)
    count = valid.sum(-1, keepdims=True)
    L = np.take_along_axis(level, np.maximum(count - 1, 0), axis=-1)
    active = np.isfinite(n)
    p = np.where(active, np.maximum(L - np.where(active, n - base, 0.0), 0.0), 0.0)
    return np.where(count > 0, p, 0.0)


def water_filling_bisection(
    noise_over_gain: np.ndarray,
    p_max: np.ndarray | float,
    tol: float = 1e-9,
    max_iter: int = 200,
) -> np.ndarray:
    """Algorithm 1 of the paper: bisection until |Σp − P_max| ≤ tol·P_max.

    The paper bisects the dual variable μ; this bisects the water level 1/μ (measured
    from min n_k), the same search, because float64 cannot resolve μ near 1/min(n_k) to
    the required accuracy when one UD's n_k is tiny. Each row stops at its own
    convergence, so a row's result never depends on the other rows of the batch.
    Same shapes and conventions as :func:`water_filling_exact`.
    """
    n = np.asarray(noise_over_gain, dtype=float)
    P = np.broadcast_to(np.asarray(p_max, dtype=float), n.shape[:-1])[..., None]
    active = np.isfinite(n)
    any_active = active.any(-1, keepdims=True)
    base = np.min(np.where(active, n, np.inf), axis=-1, keepdims=True)
    rel = np.where(active, n - np.where(any_active, base, 0.0), 0.0)
    lo, hi = np.zeros_like(P), P.copy()  # Σp(lo) = 0 ≤ P ≤ Σp(hi)

    def total(level: np.ndarray) -> np.ndarray:
        return np.where(active, np.maximum(level - rel, 0.0), 0.0).sum(-1, keepdims=True)

    done = ~any_active
    level = 0.5 * (lo + hi)
    for _ in range(max_iter):
        mid = 0.5 * (lo + hi)
        s = total(mid)
        level = np.where(done, level, mid)
        done = done | (np.abs(s - P) <= tol * P)
        if done.all():
            break
        over = (s > P) & ~done
        under = (s <= P) & ~done
        hi = np.where(over, mid, hi)
        lo = np.where(under, mid, lo)
    p = np.where(active, np.maximum(level - rel, 0.0), 0.0)
    return np.where(any_active, p, 0.0)


def water_filling(
    noise_over_gain: np.ndarray,
    p_max: np.ndarray | float,
    solver: Literal["exact", "bisection"] = "exact",
    tol: float = 1e-9,
) -> np.ndarray:
    """Water-filling power allocation (eq. power_allocation). See the two solvers."""
    if solver == "bisection":
        return water_filling_bisection(noise_over_gain, p_max, tol)
    return water_filling_exact(noise_over_gain, p_max)


# δ relative to the mean Gram diagonal: the simulator's default (beamforming.regularization),
# so the public functions never raise or return NaN on co-located UDs (identical rows).
DEFAULT_REGULARIZATION = 1e-10


def zf_precoder(
    H: np.ndarray, mask: np.ndarray | None = None, regularization: float = DEFAULT_REGULARIZATION
) -> tuple[np.ndarray, np.ndarray]:
    """Column-normalised zero-forcing directions and their effective gains.

    W̃ = Hᴴ(H Hᴴ + δI)^−1 over the active rows only, with δ = ``regularization``·mean(diag
    H Hᴴ) (δ = 0 is pure ZF and raises ``LinAlgError`` on linearly dependent rows; the
    default keeps co-located UDs finite). Returns ``(W_dir, gain)``: W_dir (..., N_r, K)
    with unit-norm active columns (inactive columns 0) and gain (..., K) = |H_k w_k|²,
    which is 1/[(H Hᴴ)^−1]_kk for pure ZF (docs/model.md §8.5 erratum: the water level uses σ²/g_k).

    Each matrix is inverted at its own size (its number of active rows), so the result
    for one matrix never depends on the others of the batch, and padding costs nothing.
    """
    K, Nr = H.shape[-2:]
    lead = H.shape[:-2]
    mask = np.ones((*lead, K), dtype=bool) if mask is None else np.broadcast_to(mask, (*lead, K))
    counts = mask.sum(-1)
    prefix = np.arange(K) < counts[..., None]
    order = None
    if not np.array_equal(mask, prefix):  # move the active rows first (stable)
        order = np.argsort(~mask, axis=-1, kind="stable")
        H = np.take_along_axis(H, order[..., None], axis=-2)
    Hm = np.where(prefix[..., None], H, 0.0).reshape(-1, K, Nr)
    # copy the transposed view, then conjugate in place: ~8× faster than conj of the view
    Hm_h = np.swapaxes(Hm, -1, -2).copy()  # (M, N_r, K)
    np.conjugate(Hm_h, out=Hm_h)
    G = Hm @ Hm_h  # zero outside each matrix's leading active block
    n_act = np.maximum(counts.reshape(-1), 1)
    delta = regularization * np.real(np.diagonal(G, axis1=-2, axis2=-1)).sum(-1) / n_act
    _add_to_diagonal(G, np.where(prefix.reshape(-1, K), delta[:, None], 0.0))
    # the columns of W = Hᴴ G⁻¹ as rows: Wᵀ = conj(G⁻¹ H), since G⁻¹ is Hermitian
    Wt = _inverse_of_leading_blocks(G, counts.reshape(-1)) @ Hm  # (M, K, N_r)
    np.conjugate(Wt, out=Wt)
    sq = np.square(Wt.real)
    sq += np.square(Wt.imag)
    norms = np.sqrt(sq.sum(-1))
    keep = prefix.reshape(-1, K) & (norms > _TINY)
    Wt /= np.where(keep, norms, np.inf)[..., None]  # unit rows; x / inf zeroes
    proj = (Hm * Wt).sum(-1)  # h_k w_k
    gain = np.where(keep, proj.real**2 + proj.imag**2, 0.0)
    W_dir = np.swapaxes(Wt, -1, -2).copy()
    W_dir, gain = W_dir.reshape(*lead, Nr, K), gain.reshape(*lead, K)
    if order is not None:  # back to the caller's row order
        back = np.argsort(order, axis=-1)
        W_dir = np.take_along_axis(W_dir, back[..., None, :], axis=-1)
        gain = np.take_along_axis(gain, back, axis=-1)
    return W_dir, gain


def _inverse_of_leading_blocks(G: np.ndarray, counts: np.ndarray) -> np.ndarray:
    """Inverse of each G[m, :c, :c] (c = counts[m]) in the same place, identity elsewhere.

    G: (M, K, K); counts: (M,) int. Matrices are inverted in groups of equal size, one
    ``np.linalg.inv`` per size: the cost follows Σ c³ instead of M·K³.
    """
    K = G.shape[-1]
    out = np.zeros_like(G)
    out[:, np.arange(K), np.arange(K)] = 1.0
    for c in sorted(set(counts.tolist()) - {0}):  # (a Python set: cheaper than np.unique)
        sel = np.flatnonzero(counts == c)
        out[sel, :c, :c] = np.linalg.inv(G[sel, :c, :c])
    return out


def _add_to_diagonal(G: np.ndarray, d: np.ndarray) -> None:
    """G[..., k, k] += d[..., k] in place. G: (..., K, K); d: (..., K)."""
    k = np.arange(G.shape[-1])
    G[..., k, k] += d


def zf_water_filling(
    H: np.ndarray,
    p_max: np.ndarray | float,
    noise_power: float,
    mask: np.ndarray | None = None,
    solver: Literal["exact", "bisection"] = "exact",
    tol: float = 1e-9,
    regularization: float = DEFAULT_REGULARIZATION,
) -> np.ndarray:
    """The proposed beamformer: ZF directions with water-filled powers (eq. zf_beamforming).

    H: (..., K, N_r) rows; p_max W; noise_power σ² W. Returns W (..., N_r, K) with
    ‖W‖²_F = p_max wherever a UD is active.
    """
    W_dir, gain = zf_precoder(H, mask, regularization)
    n_over_g = np.where(gain > 0, noise_power / np.maximum(gain, _TINY), np.inf)
    p = water_filling(n_over_g, p_max, solver, tol)
    return W_dir * np.sqrt(p)[..., None, :]


def equal_beams(steering: np.ndarray, mask: np.ndarray, p_max: np.ndarray | float) -> np.ndarray:
    """Equal beamforming baseline (docs/model.md §8.5, revised reading):
    w_k = √(P_max/(|U| N_r))·a_k, a constant-modulus beam steered to each active UD's
    line-of-sight direction.

    No CSI: a_k is the array response a(u_k) (|a_i| = 1) from the geometry alone, no
    fading and no blockage. Rows are h_kᴴ and a LoS row is ∝ a_kᴴ, so UD k's own beam adds
    coherently (array gain N_r). Every element radiates p_max/N_r. steering: (..., K, N_r)
    complex; mask: (..., K) bool. Returns (..., N_r, K) with ‖W‖²_F = p_max where |U| > 0.
    """
    n_antennas = steering.shape[-1]
    n_act = np.maximum(mask.sum(-1), 1)
    amp = np.sqrt(np.asarray(p_max, dtype=float) / (n_act * n_antennas))
    col = np.where(mask, amp[..., None], 0.0)  # (..., K)
    return np.swapaxes(steering, -1, -2) * col[..., None, :]


def equal_ones_beams(mask: np.ndarray, n_antennas: int, p_max: np.ndarray | float) -> np.ndarray:
    """The earlier reading of equal beamforming (``equal-ones``): the same all-ones beam
    w_k = √(P_max/(|U| N_r))·1 for every active UD, no CSI and no geometry.

    mask: (..., K) bool. Returns (..., N_r, K) with ‖W‖²_F = p_max where |U| > 0.
    """
    n_act = np.maximum(mask.sum(-1), 1)
    amp = np.sqrt(np.asarray(p_max, dtype=float) / (n_act * n_antennas))
    col = np.where(mask, amp[..., None], 0.0)  # (..., K)
    return np.broadcast_to(
        col[..., None, :], (*mask.shape[:-1], n_antennas, mask.shape[-1])
    ).astype(complex)


def free_beams(raw: np.ndarray, mask: np.ndarray, p_max: np.ndarray | float) -> np.ndarray:
    """Pure-PPO beamforming: the policy's complex matrix, inactive columns zeroed and the
    rest scaled to ‖W‖²_F = p_max. raw: (..., N_r, K) complex; mask: (..., K)."""
    W = np.where(mask[..., None, :], raw, 0.0)
    fro = np.sqrt((np.abs(W) ** 2).sum((-2, -1)))
    scale = np.sqrt(np.asarray(p_max, dtype=float)) / np.maximum(fro, 1e-12)
    return W * np.where(fro > 1e-12, scale, 0.0)[..., None, None]


def steered_free_beams(
    raw: np.ndarray, steering: np.ndarray, mask: np.ndarray, p_max: np.ndarray | float
) -> np.ndarray:
    """Free beams anchored to the line of sight (``beamforming.free_anchor: steering``,
    beyond the paper): the policy's complex matrix is added to each served UD's LoS array
    response before :func:`free_beams` scales it, so the zero action is
    :func:`equal_beams` and the action reshapes a beam instead of having to find one.

    raw: (..., N_r, K) complex, entries of real and imaginary parts in [−1, 1] (|a_i| = 1,
    so a full-scale action can cancel a steering entry); steering: (..., K, N_r);
    mask: (..., K) bool. Returns (..., N_r, K) with ‖W‖²_F = p_max where a UD is served
    (0 where the sum cancels to 0).
    """
    return free_beams(raw + np.swapaxes(steering, -1, -2), mask, p_max)


def satisfaction_power(
    noise_over_gain: np.ndarray, p_max: np.ndarray | float, snr_needed: np.ndarray
) -> np.ndarray:
    """Satisfaction-aware power allocation (beyond the paper).

    The satisfaction sigmoid saturates at the target rate, so power beyond a UD's target
    is nearly wasted while a UD short of it loses most of its satisfaction. UD k needs
    c_k = snr_needed_k · n_k to reach its target. UDs are served cheapest first while
    Σc ≤ p_max (which maximises the number of UDs at target); the leftover goes to the
    next-cheapest UD (partial satisfaction) or, when every active UD is at target, is
    water-filled on top with noise n_k + c_k. noise_over_gain: (..., K), ``inf`` =
    inactive; snr_needed: (..., K) linear. Returns (..., K) W with Σ = p_max.
    """
    n = np.asarray(noise_over_gain, dtype=float)
    P = np.broadcast_to(np.asarray(p_max, dtype=float), n.shape[:-1])[..., None]
    active = np.isfinite(n)
    cost = np.where(active, snr_needed * np.where(active, n, 0.0), np.inf)
    order = np.argsort(cost, axis=-1, kind="stable")
    srt = np.take_along_axis(cost, order, axis=-1)
    csum = np.cumsum(np.where(np.isfinite(srt), srt, 0.0), axis=-1)
    take_sorted = np.isfinite(srt) & (csum <= P)
    include = np.zeros_like(take_sorted)
    np.put_along_axis(include, order, take_sorted, axis=-1)
    spent = np.where(include, cost, 0.0).sum(-1, keepdims=True)
    leftover = np.maximum(P - spent, 0.0)
    n_left = take_sorted.sum(-1, keepdims=True)  # index of the next-cheapest
    nxt_sorted = np.arange(n.shape[-1]) == np.minimum(n_left, n.shape[-1] - 1)
    nxt_sorted &= np.isfinite(srt) & ~take_sorted
    nxt = np.zeros_like(nxt_sorted)
    np.put_along_axis(nxt, order, nxt_sorted, axis=-1)
    has_next = nxt.any(-1, keepdims=True)
    topup = water_filling_exact(
        np.where(include, n + np.where(include, cost, 0.0), np.inf), leftover[..., 0]
    )
    p = np.where(include, cost, 0.0)
    p = p + np.where(has_next, np.where(nxt, leftover, 0.0), topup)
    return np.where(active, p, 0.0)


def zf_satisfaction(
    H: np.ndarray,
    p_max: np.ndarray | float,
    noise_power: float,
    mask: np.ndarray,
    snr_needed: np.ndarray,
    regularization: float = DEFAULT_REGULARIZATION,
) -> np.ndarray:
    """ZF with satisfaction-aware power, in two passes: choose the UDs that can reach
    their target (:func:`satisfaction_power`), then zero-force only among those that get
    power (freeing the nulls spent on the others) and allocate again.
    H: (..., K, N_r); mask, snr_needed: (..., K). Returns W (..., N_r, K)."""
    W_dir, gain = zf_precoder(H, mask, regularization)
    n_over_g = np.where(gain > 0, noise_power / np.maximum(gain, _TINY), np.inf)
    powered = satisfaction_power(n_over_g, p_max, snr_needed) > 0
    mask2 = mask & powered
    redo = np.any(mask2 != mask, axis=-1)  # only matrices that lost a UD need a new ZF
    if redo.any():
        W_dir, gain = W_dir.copy(), gain.copy()
        W_dir[redo], gain[redo] = zf_precoder(H[redo], mask2[redo], regularization)
    n_over_g = np.where(gain > 0, noise_power / np.maximum(gain, _TINY), np.inf)
    p = satisfaction_power(n_over_g, p_max, snr_needed)
    return W_dir * np.sqrt(p)[..., None, :]
