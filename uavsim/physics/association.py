"""Capacity-constrained UAV–UD association (eqs. alpha1, alpha2; docs/model.md §8.5).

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
        best, best_score = _best_uav(np.where(rejected, -np.inf, s))  # not yet rejecting
        can = free & (best_score > -np.inf)
        if not can.any():
            break
        pool = held | ((uav == best[..., None, :]) & can[..., None, :])  # held + proposals
        over = pool.sum(-1) > capacity  # (..., N): only these UAVs must reject some UDs
        keep = _top_by_score(pool, neg, over, capacity) if over.any() else pool
        rejected |= pool & ~keep
        held = keep
    return np.where(held.any(-2), (held * uav).sum(-2), -1)  # one held pair per served UD


def _best_uav(cand: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each UD's best-scored UAV and its score, ties to the lower index (np.argmax over
    axis −2, by N − 1 comparisons of (..., K) rows: cheaper for the few UAVs there are).
    cand: (..., N, K). Returns ((..., K) int, (..., K) float)."""
    best = np.zeros(cand.shape[:-2] + cand.shape[-1:], dtype=np.intp)
    top = cand[..., 0, :]
    for n in range(1, cand.shape[-2]):
        better = cand[..., n, :] > top
        best[better] = n
        top = np.where(better, cand[..., n, :], top)
    return best, top


def _top_by_score(pool: np.ndarray, neg: np.ndarray, over: np.ndarray, capacity: int) -> np.ndarray:
    """pool (..., N, K) with each over-capacity row (``over`` (..., N)) cut to its
    ``capacity`` best-scored UDs (ties to the lower index); the other rows unchanged."""
    rows = np.nonzero(over)
    sub = pool[rows]  # (M, K)
    order = np.argsort(np.where(sub, neg[rows], np.inf), axis=-1, kind="stable")
    top = np.zeros_like(sub)
    np.put_along_axis(top, order[:, :capacity], True, axis=-1)
    keep = pool.copy()
    keep[rows] = sub & top
    return keep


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
