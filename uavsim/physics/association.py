"""Capacity-constrained UAV–UD association (eqs. alpha1, alpha2; SPEC §5).

Each UD is served by at most one UAV (Σ_n α ≤ 1: the paper's "= 1" is infeasible when
Σ K_n < K), each UAV by at most K_n UDs, failed UAVs by none.
"""

from __future__ import annotations

import numpy as np


def greedy_association(
    scores: np.ndarray, capacity: int, available: np.ndarray | None = None
) -> np.ndarray:
    """Assign UDs to UAVs greedily by descending pair score under capacity.

    Implemented as UD-proposing deferred acceptance, vectorised over the batch: with one
    score per pair, the greedy matching is the unique stable matching, which deferred
    acceptance finds in a few rounds (tests check it against the literal greedy loop).
    A UD whose UAV failed therefore goes to the best-scored live UAV with spare capacity,
    else stays unserved. scores: (..., N, K) (−inf = forbidden pair); available: (..., N)
    bool. Returns (..., K) int, the serving UAV or −1.
    """
    s = np.asarray(scores, dtype=float)
    if available is not None:
        s = np.where(available[..., :, None], s, -np.inf)
    N, K = s.shape[-2:]
    ok = np.isfinite(s) | (s == np.inf)
    held = np.zeros(s.shape, dtype=bool)
    rejected = ~ok
    uav = np.arange(N)[:, None]  # (N, 1), to one-hot a UAV index per UD
    neg = -s  # ascending sort key: best score first
    for _ in range(N * K + 1):  # each round rejects ≥ 1 pair or ends
        free = ~held.any(-2)  # (..., K)
        cand = np.where(rejected, -np.inf, s)
        best = np.argmax(cand, axis=-2)  # (..., K), each UD's best UAV not yet rejecting it
        can = free & (cand.max(-2) > -np.inf)
        if not can.any():
            break
        pool = held | ((uav == best[..., None, :]) & can[..., None, :])  # held + proposals
        order = np.argsort(np.where(pool, neg, np.inf), axis=-1, kind="stable")
        top = np.zeros_like(pool)
        np.put_along_axis(top, order[..., :capacity], True, axis=-1)
        keep = pool & top
        rejected |= pool & ~keep
        held = keep
    served = held.any(-2)
    return np.where(served, np.argmax(held, axis=-2), -1)


def greedy_association_reference(
    scores: np.ndarray, capacity: int, available: np.ndarray | None = None
) -> np.ndarray:
    """The literal greedy loop over pairs in descending score for one scenario (N, K);
    a test oracle for :func:`greedy_association`, not used by the simulator."""
    N, K = scores.shape
    serving = -np.ones(K, dtype=int)
    load = np.zeros(N, dtype=int)
    for flat in np.argsort(-scores, axis=None, kind="stable"):
        n, k = divmod(int(flat), K)
        if available is not None and not available[n]:
            continue
        if not scores[n, k] > -np.inf or serving[k] >= 0 or load[n] >= capacity:
            continue
        serving[k] = n
        load[n] += 1
    return serving


def slot_layout(serving: np.ndarray, n_uavs: int, capacity: int) -> tuple[np.ndarray, np.ndarray]:
    """Per-UAV beam slots: which UD each of a UAV's K_n beams serves.

    serving: (..., K) from :func:`greedy_association`. Returns ``(ud_index, valid)`` of
    shape (..., N, K_n): the UDs of UAV n in increasing index order, padded (index 0,
    valid False). The slot of UD k is its rank among its UAV's UDs.
    """
    K = serving.shape[-1]
    member = serving[..., None, :] == np.arange(n_uavs)[:, None]  # (..., N, K)
    order = np.argsort(~member, axis=-1, kind="stable")[..., :capacity]
    valid = np.arange(order.shape[-1]) < member.sum(-1)[..., None]  # members sort first
    if capacity > K:
        pad = capacity - K
        order = np.concatenate([order, np.zeros((*order.shape[:-1], pad), dtype=order.dtype)], -1)
        valid = np.concatenate([valid, np.zeros((*valid.shape[:-1], pad), dtype=bool)], -1)
    return np.where(valid, order, 0), valid
