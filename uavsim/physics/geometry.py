"""Obstacle geometry (paper Sec. II-B, docs/model.md §8.2): intrusion depths, footprint distances,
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
    return np.sqrt((d * d).sum(-1)) - cylinders[..., None, :, 2]


def rect_signed_distance(xy: np.ndarray, rects: np.ndarray) -> np.ndarray:
    """Horizontal signed distance from points to axis-aligned rectangles (negative inside).

    Outside means max(|dx| − w, |dy| − h) ≥ 0 (docs/model.md §8.2 erratum: the paper's element-wise
    |q̃ − c| ⪰ d is wrong). Outside, the value is the Euclidean distance to the rectangle;
    inside, minus the distance to the nearest edge. xy: (..., P, 2); rects: (..., J, 4).
    Returns (..., P, J) m.
    """
    d = np.abs(xy[..., :, None, :] - rects[..., None, :, :2]) - rects[..., None, :, 2:4]
    outside = np.sqrt((np.maximum(d, 0.0) ** 2).sum(-1))
    inside = np.minimum(d.max(-1), 0.0)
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


def _below_interval(z0: np.ndarray, z1: np.ndarray, h_obs: float) -> tuple[np.ndarray, np.ndarray]:
    """Parameter interval [t_lo, t_hi] ⊂ [0, 1] where the segment's altitude
    z0 + t(z1 − z0) is at most h_obs; empty (t_lo > t_hi) if it never is."""
    dz = z1 - z0
    with np.errstate(divide="ignore", invalid="ignore"):
        tc = np.where(np.abs(dz) > _EPS, (h_obs - z0) / dz, np.nan)
    both_low = (z0 <= h_obs) & (z1 <= h_obs)
    both_high = (z0 > h_obs) & (z1 > h_obs)
    t_lo = np.where(both_low, 0.0, np.where(z0 <= h_obs, 0.0, tc))
    t_hi = np.where(both_low, 1.0, np.where(z0 <= h_obs, tc, 1.0))
    t_lo = np.where(both_high, 1.0, t_lo)
    t_hi = np.where(both_high, 0.0, t_hi)
    return t_lo, t_hi


def segment_obstacle_depths(
    p0: np.ndarray,
    p1: np.ndarray,
    cylinders: np.ndarray,
    rects: np.ndarray,
    h_obs: float,
    boxes: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Deepest intrusion of straight 3-D segments into obstacle volumes (0 if none).

    The segment p0 → p1 (a UAV's chord over one slot) violates an obstacle when its part
    at altitude ≤ h_obs passes through the open footprint; the depth is the largest
    horizontal distance to the footprint's edge along that part (the paper's D^c, D^r,
    maximised over the path). A segment that only grazes a footprint has depth 0; a
    zero-length segment gives :func:`obstacle_depths` of its point.
    p0, p1: (..., N, 3) m; ``boxes`` the obstacles' :func:`footprint_boxes` if known.
    Returns (cyl_depth (..., N, I), rect_depth (..., N, J)) m.
    """
    if boxes is None:
        boxes = footprint_boxes(cylinders, rects)
    lo = np.minimum(p0[..., :2], p1[..., :2])[..., :, None, :]  # (..., N, 1, 2)
    hi = np.maximum(p0[..., :2], p1[..., :2])[..., :, None, :]
    b = boxes[..., None, :, :]  # (..., 1, O, 4)
    rows = ((lo < b[..., 2:]) & (hi > b[..., :2])).all(-1).any(-1)  # (..., N)
    lead = p0.shape[:-1]
    cyl_depth = np.zeros((*lead, cylinders.shape[-2]))
    rect_depth = np.zeros((*lead, rects.shape[-2]))
    if not rows.any():  # the common case: no chord's box meets a footprint's box
        return cyl_depth, rect_depth
    # only chords whose box meets some footprint's box can enter one: compute those
    # (each depth is elementwise in chord and obstacle, so the subset changes no bit)
    sel = np.nonzero(rows)
    c = np.broadcast_to(cylinders[..., None, :, :], (*lead, *cylinders.shape[-2:]))[sel]
    r = np.broadcast_to(rects[..., None, :, :], (*lead, *rects.shape[-2:]))[sel]
    a0, a1 = p0[sel][:, None], p1[sel][:, None]  # (M, 1, 3): M chords, one per row
    t_lo, t_hi = _below_interval(a0[..., 2], a1[..., 2], h_obs)  # (M, 1)
    ax, ay = a0[..., 0], a0[..., 1]
    ex, ey = a1[..., 0] - ax, a1[..., 1] - ay
    lo, hi = t_lo[..., None], t_hi[..., None]  # (M, 1, 1) against obstacles
    cyl_depth[sel] = _segment_circle_depth(ax, ay, ex, ey, lo, hi, c)[:, 0]
    rect_depth[sel] = _segment_rect_depth(ax, ay, ex, ey, lo, hi, r)[:, 0]
    return cyl_depth, rect_depth


def footprint_boxes(cylinders: np.ndarray, rects: np.ndarray) -> np.ndarray:
    """Axis-aligned bounding boxes (..., I + J, 4) = (x_lo, y_lo, x_hi, y_hi) m of the
    footprints, cylinders first."""
    c = np.concatenate(
        [cylinders[..., :2] - cylinders[..., 2:3], cylinders[..., :2] + cylinders[..., 2:3]], -1
    )
    r = np.concatenate([rects[..., :2] - rects[..., 2:4], rects[..., :2] + rects[..., 2:4]], -1)
    return np.concatenate([c, r], -2)


def _segment_circle_depth(ax, ay, ex, ey, lo, hi, circ: np.ndarray) -> np.ndarray:
    """R − (distance from the centre to the segment part t ∈ [lo, hi]), floored at 0.
    Points and extents (..., N); lo, hi (..., N, 1); circ (..., I, 3) → (..., N, I)."""
    cx, cy, r = (circ[..., None, :, i] for i in range(3))  # (..., 1, I)
    sx, sy, dx, dy = (c[..., None] for c in (ax, ay, ex, ey))  # (..., N, 1)
    L2 = dx * dx + dy * dy
    t = np.minimum(
        np.maximum(((cx - sx) * dx + (cy - sy) * dy) / np.maximum(L2, _EPS), lo), np.maximum(hi, lo)
    )
    off_x, off_y = sx + t * dx - cx, sy + t * dy - cy
    depth = np.maximum(r - np.sqrt(off_x * off_x + off_y * off_y), 0.0)
    return np.where(hi >= lo, depth, 0.0)


# (s1, s2) of the four diagonals w − s1·x = h − s2·y of a rectangle's depth, (4, 1) each
_DIAGONAL_SIGNS = (
    np.array([[1.0], [1.0], [-1.0], [-1.0]]),
    np.array([[1.0], [-1.0], [1.0], [-1.0]]),
)


def _segment_rect_depth(ax, ay, ex, ey, lo, hi, rect: np.ndarray) -> np.ndarray:
    """Largest min(w − |x|, h − |y|) along the segment part t ∈ [lo, hi] inside the open
    rectangle. The depth is concave along the segment, so its maximum is at a break
    point (x = 0, y = 0 or w − |x| = h − |y|) or an end of the inside interval.
    Points and extents (..., N); lo, hi (..., N, 1); rect (..., J, 4) → (..., N, J)."""
    x0 = ax[..., None] - rect[..., None, :, 0]  # start relative to the centre, (..., N, J)
    y0 = ay[..., None] - rect[..., None, :, 1]
    w, h = rect[..., None, :, 2], rect[..., None, :, 3]
    dx, dy = ex[..., None], ey[..., None]
    lo_x, hi_x = _slab(x0, dx, w)
    lo_y, hi_y = _slab(y0, dy, h)
    t_in = np.maximum(np.maximum(lo_x, lo_y), lo)
    t_out = np.minimum(np.minimum(hi_x, hi_y), hi)
    inside = t_in <= t_out
    depth = np.zeros(inside.shape)
    if not inside.any():  # the common case: no chord meets a rectangle
        return depth
    # the few (chord, rectangle) pairs that meet, as flat arrays (elementwise: same bits)
    pairs = np.stack(np.broadcast_arrays(x0, y0, t_in, t_out, w, h, dx, dy))[:, inside]
    x0, y0, lo_c, hi_c, w, h, dx, dy = pairs
    s1, s2 = _DIAGONAL_SIGNS
    with np.errstate(divide="ignore", invalid="ignore"):
        diag = (w - h - s1 * x0 + s2 * y0) / (s1 * dx - s2 * dy)  # (4, P)
        t = np.concatenate([[lo_c, hi_c, -x0 / dx, -y0 / dy], diag])  # (8, P) candidates
    t = np.minimum(np.maximum(np.where(np.isfinite(t), t, 0.0), lo_c), hi_c)  # nan, ±inf → 0
    best = np.minimum(w - np.abs(x0 + t * dx), h - np.abs(y0 + t * dy)).max(0)
    depth[inside] = np.where(best > 0, best, 0.0)
    return depth


def min_pair_distance(p0: np.ndarray, p1: np.ndarray) -> np.ndarray:
    """Closest approach of every pair of UAVs over a slot in which each moves along its
    chord p0 → p1 at constant speed (the same parameter τ ∈ [0, 1] for both).
    p0, p1: (..., N, 3) m. Returns (..., N, N) m (0 on the diagonal)."""
    r0 = p0[..., :, None, :] - p0[..., None, :, :]
    dr = (p1[..., :, None, :] - p1[..., None, :, :]) - r0
    dd = (dr * dr).sum(-1)
    tau = np.minimum(np.maximum(-(r0 * dr).sum(-1) / np.maximum(dd, _EPS), 0.0), 1.0)
    closest = r0 + tau[..., None] * dr
    return np.sqrt((closest * closest).sum(-1))


def box_overshoot(q: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Euclidean distance d(q, B) from points to the box B = [lo, hi] (0 inside).

    q: (..., 3) m; lo, hi: (3,) m. Returns (...) m.
    """
    excess = np.maximum(lo - q, 0.0) + np.maximum(q - hi, 0.0)
    return np.sqrt((excess * excess).sum(-1))


def _segment_hits_circle(
    sx: np.ndarray, sy: np.ndarray, dx: np.ndarray, dy: np.ndarray, circ: np.ndarray
) -> np.ndarray:
    """2-D segments against circles: whether each segment passes the open disc.

    A segment starts at (sx, sy) and has extent (dx, dy), all (..., M) m; circ is
    (..., I, 3) rows (cx, cy, R). Returns bool (..., I, M): the segment axis is last so
    that numpy's inner loops run over the many segments, not the few obstacles, and x
    and y are separate arrays (no length-2 axis to reduce over).
    """
    cx, cy, r = (circ[..., :, i, None] for i in range(3))  # (..., I, 1)
    ax, ay = sx[..., None, :], sy[..., None, :]  # (..., 1, M)
    ex, ey = dx[..., None, :], dy[..., None, :]
    L2 = ex * ex + ey * ey
    t = np.minimum(np.maximum(((cx - ax) * ex + (cy - ay) * ey) / np.maximum(L2, _EPS), 0.0), 1.0)
    off_x = (ax + t * ex) - cx  # closest point on the segment, relative to the centre
    off_y = (ay + t * ey) - cy
    return off_x * off_x + off_y * off_y < r * r


def _slab(a: np.ndarray, d: np.ndarray, half: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Liang–Barsky slab of one axis: the parameter interval [lo, hi] of the line
    a + t·d inside the open slab |x| < half; (−inf, inf) or (inf, −inf) when d ≈ 0.

    a, half: (..., J, M) or broadcastable; d: (..., 1, M), one value per segment.
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (-half - a) / d
        t2 = (half - a) / d
    lo, hi = np.minimum(t1, t2), np.maximum(t1, t2)
    flat = np.abs(d) < _EPS
    if flat.any():  # rare: a segment parallel to this axis is inside for all t, or never
        inside = np.abs(a) < half
        lo = np.where(flat, np.where(inside, -np.inf, np.inf), lo)
        hi = np.where(flat, np.where(inside, np.inf, -np.inf), hi)
    return lo, hi


def _segment_hits_rect(
    sx: np.ndarray, sy: np.ndarray, dx: np.ndarray, dy: np.ndarray, rect: np.ndarray
) -> np.ndarray:
    """2-D segments against open rectangles, Liang–Barsky slabs.

    Segments as in :func:`_segment_hits_circle` (..., M); rect (..., J, 4) rows
    (cx, cy, w, h). Returns bool (..., J, M).
    """
    ax = sx[..., None, :] - rect[..., :, 0, None]  # start relative to the centre, (..., J, M)
    ay = sy[..., None, :] - rect[..., :, 1, None]
    w, h = rect[..., :, 2, None], rect[..., :, 3, None]
    ex, ey = dx[..., None, :], dy[..., None, :]
    lo_x, hi_x = _slab(ax, ex, w)
    lo_y, hi_y = _slab(ay, ey, h)
    t_in = np.maximum(np.maximum(lo_x, lo_y), 0.0)
    t_out = np.minimum(np.minimum(hi_x, hi_y), 1.0)
    hit = t_in < t_out
    degenerate = (np.abs(ex) < _EPS) & (np.abs(ey) < _EPS)
    if degenerate.any():  # a zero-length segment inside the open rectangle is a hit
        inside_point = (np.abs(ax) < w) & (np.abs(ay) < h)
        hit = np.where(degenerate, inside_point, hit)
    return hit


def los_blocked(
    uav: np.ndarray,
    ud: np.ndarray,
    cylinders: np.ndarray,
    rects: np.ndarray,
    h_obs: float,
) -> np.ndarray:
    """Whether the UAV→UD segment crosses any obstacle volume (docs/model.md §8.4 blockage).

    The segment descends linearly from the UAV altitude z to the ground; only its part
    below h_obs can meet an obstacle, i.e. the horizontal segment from the point where
    it crosses h_obs (or the UAV, if z ≤ h_obs) to the UD. A UD inside a footprint is
    therefore always blocked; a segment that only grazes a footprint is not.
    uav: (..., N, 3) m; ud: (..., K, 2) m. Returns bool (..., N, K).
    """
    z = uav[..., :, None, 2]
    tau0 = np.minimum(np.maximum((z - h_obs) / np.maximum(z, _EPS), 0.0), 1.0)  # (..., N, 1)
    qx, qy = uav[..., :, None, 0], uav[..., :, None, 1]  # (..., N, 1)
    ux, uy = ud[..., None, :, 0], ud[..., None, :, 1]  # (..., 1, K)
    sx = qx + tau0 * (ux - qx)  # where the segment enters the obstacle layer, (..., N, K)
    sy = qy + tau0 * (uy - qy)
    dx, dy = ux - sx, uy - sy
    lead = sx.shape[:-2]
    n, k = sx.shape[-2:]
    seg = [c.reshape(*lead, n * k) for c in (sx, sy, dx, dy)]
    hit = np.zeros((*lead, n * k), dtype=bool)
    if cylinders.shape[-2]:
        hit |= _segment_hits_circle(*seg, cylinders).any(-2)
    if rects.shape[-2]:
        hit |= _segment_hits_rect(*seg, rects).any(-2)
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
