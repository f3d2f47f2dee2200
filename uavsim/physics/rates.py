"""Downlink SINR and rate (eqs. SINR, rate; docs/model.md §8.4: the erratum on the
interference terms)."""

from __future__ import annotations

import numpy as np


def received_power(H: np.ndarray, W: np.ndarray) -> np.ndarray:
    """|hᴴ w_s|²: power each receiver row of ``H`` gets from each beam s of ``W``.

    H: (..., K, N_r) channel rows; W: (..., N_r, S) beams. Returns (..., K, S) W.
    """
    y = H @ W
    return y.real**2 + y.imag**2


def downlink_sinr(
    rx_own: np.ndarray,
    slot: np.ndarray,
    noise_power: float,
    rx_other: np.ndarray | float = 0.0,
) -> np.ndarray:
    """SINR of each UD at its own beam of its serving UAV n.

    SINR_k = |h_{n,k}ᴴ w_{n,k}|² / (Σ_{(j,i)≠(n,k)} |h_{j,k}ᴴ w_{j,i}|² + σ²): the paper's
    w_{n,k}ᴴ h_{j,i} terms mix up receivers. rx_own: (..., K, S) power UD k receives
    from each beam of its serving UAV; slot: (..., K) index of its own beam; rx_other:
    (..., K) total power from every beam of the other UAVs (0 with orthogonal spectrum,
    where each UAV has its own band). Returns (..., K).
    """
    signal = np.take_along_axis(rx_own, np.maximum(slot, 0)[..., None], axis=-1)[..., 0]
    return _sinr(signal, rx_own.sum(-1), noise_power, rx_other)


def _sinr(
    signal: np.ndarray, rx_total: np.ndarray, noise_power: float, rx_other: np.ndarray | float
) -> np.ndarray:
    """signal / (the rest of rx_total, floored at 0, + rx_other + σ²); all (..., K) W."""
    interference = np.maximum(rx_total - signal, 0.0) + rx_other
    return signal / (interference + noise_power)


def shannon_rate_mbps(sinr: np.ndarray, bandwidth_hz: float) -> np.ndarray:
    """R = B0 log2(1 + SINR), in Mbit/s."""
    return bandwidth_hz * np.log2(1.0 + sinr) / 1e6


def beam_slot_sinr(
    H_slots: np.ndarray,
    W: np.ndarray,
    noise_power: float,
    rx_other: np.ndarray | float = 0.0,
) -> np.ndarray:
    """SINR of the UD in each beam slot of each UAV: slot s of a UAV is served by its
    beam s, so the UD's own beam sits on the diagonal of |H_slots W|².

    H_slots: (..., K_n, N_r) rows of each slot's UD to its serving UAV; W: (..., N_r, K_n)
    that UAV's precoder; rx_other: (..., K_n) power from other UAVs' beams (shared
    spectrum) or 0. Returns (..., K_n); padded slots get whatever their zero beam gives.
    """
    rx = received_power(H_slots, W)  # (..., K_n, K_n)
    signal = np.diagonal(rx, axis1=-2, axis2=-1)  # = downlink_sinr with slot s → beam s
    return _sinr(signal, rx.sum(-1), noise_power, rx_other)
