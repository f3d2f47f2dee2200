"""Obstacle geometry (paper Sec. II-B, SPEC §2): intrusion depths, footprint distances,
boundary overshoot and UAV–UD line-of-sight blockage.

Conventions: obstacles are vertical prisms from the ground to ``h_obs`` (m).
``cylinders`` has shape (..., I, 3) with rows (cx, cy, R); ``rects`` has shape
(..., J, 4) with rows (cx, cy, w, h), w and h the *half*-sides. Positions are in metres.
The leading ``...`` is the batch axis (B scenarios) and broadcasts against points.
"""

from __future__ import annotations

import numpy as np

_EPS = 1e-12


def cylinder_signed_distance(xy: np.ndarray, cylinders: np.ndarray) -> np.ndarray:
    """Horizontal signed distance from points to cylinder footprints (negative inside).

    xy: (..., P, 2) m; cylinders: (..., I, 3). Returns (..., P, I) m.
    """
    d = xy[..., :, None, :] - cylinders[..., None, :, :2]
    return np.sqrt(np.sum(d * d, axis=-1)) - cylinders[..., None, :, 2]


def rect_signed_distance(xy: np.ndarray, rects: np.ndarray) -> np.ndarray:
    """Horizontal signed distance from points to axis-aligned rectangles (negative inside).

    Outside means max(|dx| − w, |dy| − h) ≥ 0 (SPEC §2 erratum: the paper's element-wise
    |q̃ − c| ⪰ d is wrong). Outside, the value is the Euclidean distance to the rectangle;
    inside, minus the distance to the nearest edge. xy: (..., P, 2); rects: (..., J, 4).
    Returns (..., P, J) m.
    """
    d = np.abs(xy[..., :, None, :] - rects[..., None, :, :2]) - rects[..., None, :, 2:4]
    outside = np.sqrt(np.sum(np.maximum(d, 0.0) ** 2, axis=-1))
    inside = np.minimum(np.max(d, axis=-1), 0.0)
    return outside + inside


def obstacle_depths(
    q: np.ndarray, cylinders: np.ndarray, rects: np.ndarray, h_obs: float
) -> tuple[np.ndarray, np.ndarray]:
    """Intrusion depths of UAVs into obstacles (0 when outside or above h_obs).

    A UAV at altitude z ≤ h_obs strictly inside a footprint violates it; the depth is
    the horizontal distance to the nearest footprint edge (the paper's D^c and D^r).
    q: (..., N, 3) m. Returns (cyl_depth (..., N, I), rect_depth (..., N, J)) in m.
    """
    low = (q[..., 2] <= h_obs)[..., None]
    dc = np.where(low, np.maximum(-cylinder_signed_distance(q[..., :2], cylinders), 0.0), 0.0)
    dr = np.where(low, np.maximum(-rect_signed_distance(q[..., :2], rects), 0.0), 0.0)
    return dc, dr


def box_overshoot(q: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Euclidean distance d(q, B) from points to the box B = [lo, hi] (0 inside).

    q: (..., 3) m; lo, hi: (3,) m. Returns (...) m.
    """
    excess = np.maximum(lo - q, 0.0) + np.maximum(q - hi, 0.0)
    return np.sqrt(np.sum(excess * excess, axis=-1))


def _segment_hits_circle(p0: np.ndarray, p1: np.ndarray, circ: np.ndarray) -> np.ndarray:
    """2-D segments p0→p1 (..., M, 2) against circles (..., I, 3): passes the open disc."""
    c = circ[..., None, :, :2]
    r = circ[..., None, :, 2]
    a = p0[..., :, None, :]
    seg = (p1 - p0)[..., :, None, :]
    L2 = np.sum(seg * seg, axis=-1)
    t = np.clip(np.sum((c - a) * seg, axis=-1) / np.maximum(L2, _EPS), 0.0, 1.0)
    closest = a + t[..., None] * seg
    dist2 = np.sum((closest - c) ** 2, axis=-1)
    return dist2 < r * r


def _segment_hits_rect(p0: np.ndarray, p1: np.ndarray, rect: np.ndarray) -> np.ndarray:
    """2-D segments (..., M, 2) against open rectangles (..., J, 4), Liang–Barsky slabs."""
    a = p0[..., :, None, :] - rect[..., None, :, :2]  # start relative to centre
    d = (p1 - p0)[..., :, None, :]
    half = np.broadcast_to(rect[..., None, :, 2:4], np.broadcast_shapes(a.shape, d.shape))
    flat = np.abs(d) < _EPS
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (-half - a) / d
        t2 = (half - a) / d
    lo = np.where(flat, np.where(np.abs(a) < half, -np.inf, np.inf), np.minimum(t1, t2))
    hi = np.where(flat, np.where(np.abs(a) < half, np.inf, -np.inf), np.maximum(t1, t2))
    t_in = np.maximum(np.max(lo, axis=-1), 0.0)
    t_out = np.minimum(np.min(hi, axis=-1), 1.0)
    # A zero-length segment inside the open rectangle counts as a hit.
    degenerate = np.all(flat, axis=-1)
    inside_point = np.all(np.abs(a) < half, axis=-1)
    return np.where(degenerate, inside_point, t_in < t_out)


def los_blocked(
    uav: np.ndarray,
    ud: np.ndarray,
    cylinders: np.ndarray,
    rects: np.ndarray,
    h_obs: float,
) -> np.ndarray:
    """Whether the UAV→UD segment crosses any obstacle volume (SPEC §4 blockage).

    The segment descends linearly from the UAV altitude z to the ground; only its part
    below h_obs can meet an obstacle, i.e. the horizontal segment from the point where
    it crosses h_obs (or the UAV, if z ≤ h_obs) to the UD. A UD inside a footprint is
    therefore always blocked; a segment that only grazes a footprint is not.
    uav: (..., N, 3) m; ud: (..., K, 2) m. Returns bool (..., N, K).
    """
    z = uav[..., :, None, 2]
    tau0 = np.clip((z - h_obs) / np.maximum(z, _EPS), 0.0, 1.0)  # (..., N, 1)
    start = uav[..., :, None, :2] + tau0[..., None] * (ud[..., None, :, :] - uav[..., :, None, :2])
    end = np.broadcast_to(ud[..., None, :, :], start.shape)
    lead = start.shape[:-3]
    n, k = start.shape[-3], start.shape[-2]
    s = start.reshape(*lead, n * k, 2)
    e = end.reshape(*lead, n * k, 2)
    hit = np.zeros((*lead, n * k), dtype=bool)
    if cylinders.shape[-2]:
        hit |= np.any(_segment_hits_circle(s, e, cylinders), axis=-1)
    if rects.shape[-2]:
        hit |= np.any(_segment_hits_rect(s, e, rects), axis=-1)
    return hit.reshape(*lead, n, k)


def footprints_overlap(
    kind_a: str, a: np.ndarray, kind_b: str, b: np.ndarray, margin: float = 0.0
) -> bool:
    """Whether two obstacle footprints (``"cyl"`` (cx, cy, R) or ``"rect"`` (cx, cy, w, h))
    come closer than ``margin`` metres."""
    if kind_a == "cyl" and kind_b == "cyl":
        return float(np.hypot(*(a[:2] - b[:2]))) < a[2] + b[2] + margin
    if kind_a == "rect" and kind_b == "rect":
        dx, dy = np.abs(a[:2] - b[:2])
        return bool(dx < a[2] + b[2] + margin and dy < a[3] + b[3] + margin)
    cyl, rect = (a, b) if kind_a == "cyl" else (b, a)
    dist = rect_signed_distance(cyl[None, :2], rect[None, :])[0, 0]
    return bool(dist < cyl[2] + margin)
