"""User satisfaction (eq. satisfaction mapping, docs/model.md §8.6)."""

from __future__ import annotations

import numpy as np
from scipy.special import expit


def satisfaction(
    rate_mbps: np.ndarray, lam: np.ndarray, target_mbps: np.ndarray, C: float = 8.0
) -> np.ndarray:
    """f = 1/(1 + exp(−λ(R − R_target) − C)) ∈ (0, 1), elementwise (broadcasting).

    rate and target in Mbit/s, λ in 1/(Mbit/s). f ≈ 1 − e^−C at R = R_target and ½ at
    R = R_target − C/λ. Unserved UDs get S = 0; apply that mask outside.
    """
    x = lam * (np.asarray(rate_mbps, dtype=float) - target_mbps) + C
    return expit(x)
