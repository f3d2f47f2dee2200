"""Obstacle geometry (docs/model.md §8.2, §8.4): signed distances, depths, overshoot, blockage."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from uavsim.physics import (
    box_overshoot,
    cylinder_signed_distance,
    los_blocked,
    obstacle_depths,
    rect_signed_distance,
)
from uavsim.physics.geometry import footprints_overlap

NO_CYL = np.zeros((0, 3))
NO_RECT = np.zeros((0, 4))
H_OBS = 120.0


def blocked(uav, ud, cyl=NO_CYL, rect=NO_RECT, h_obs=H_OBS) -> bool:
    out = los_blocked(
        np.array([uav], dtype=float),
        np.array([ud], dtype=float),
        np.asarray(cyl, dtype=float).reshape(-1, 3),
        np.asarray(rect, dtype=float).reshape(-1, 4),
        h_obs,
    )
    assert out.shape == (1, 1)
    return bool(out[0, 0])


# ------------------------------------------------------------ signed distances


@pytest.mark.parametrize(
    ("xy", "expected"),
    [
        ((0.0, 0.0), -10.0),  # centre of a 20 × 10 (half-sides) rectangle: nearer y edge
        ((15.0, 0.0), -5.0),  # inside, 5 m from the x edge
        ((0.0, 8.0), -2.0),  # inside, 2 m from the y edge
        ((20.0, 3.0), 0.0),  # on the x edge
        ((25.0, 0.0), 5.0),  # outside a side
        ((0.0, -13.0), 3.0),  # outside the other side
        ((23.0, 14.0), 5.0),  # outside a corner: √(3² + 4²)
        ((-26.0, -18.0), 10.0),  # outside the opposite corner: √(6² + 8²)
    ],
)
def test_rect_signed_distance_hand_values(xy, expected):
    rect = np.array([[0.0, 0.0, 20.0, 10.0]])
    d = rect_signed_distance(np.array([xy]), rect)
    assert d.shape == (1, 1)
    assert float(d[0, 0]) == pytest.approx(expected, abs=1e-12)


def test_rect_signed_distance_offset_centre_and_batch():
    rects = np.array([[100.0, 50.0, 10.0, 5.0], [0.0, 0.0, 1.0, 1.0]])
    xy = np.array([[113.0, 59.0], [100.0, 50.0]])
    d = rect_signed_distance(xy, rects)
    assert d.shape == (2, 2)
    np.testing.assert_allclose(d[0, 0], 5.0)  # corner: √(3² + 4²)
    np.testing.assert_allclose(d[1, 0], -5.0)  # centre: nearer edge at 5 m
    np.testing.assert_allclose(d[1, 1], np.hypot(99.0, 49.0))


def test_cylinder_signed_distance_hand_values():
    cyl = np.array([[10.0, 10.0, 5.0]])
    xy = np.array([[10.0, 10.0], [13.0, 14.0], [10.0, 15.0], [22.0, 15.0]])
    d = cylinder_signed_distance(xy, cyl)[:, 0]
    np.testing.assert_allclose(d, [-5.0, 0.0, 0.0, 8.0], atol=1e-12)


# ---------------------------------------------------------------- depths


def test_point_on_rect_edge_has_zero_depth():
    rect = np.array([[100.0, 100.0, 20.0, 10.0]])
    q = np.array([[120.0, 100.0, 110.0], [100.0, 110.0, 110.0], [120.0, 110.0, 110.0]])
    _, dr = obstacle_depths(q, NO_CYL, rect, H_OBS)
    assert np.all(dr == 0.0)


def test_depths_inside_below_h_obs():
    cyl = np.array([[0.0, 0.0, 30.0]])
    rect = np.array([[200.0, 200.0, 20.0, 10.0]])
    q = np.array([[10.0, 0.0, 110.0], [205.0, 203.0, 120.0], [300.0, 300.0, 105.0]])
    dc, dr = obstacle_depths(q, cyl, rect, H_OBS)
    np.testing.assert_allclose(dc[:, 0], [20.0, 0.0, 0.0])
    np.testing.assert_allclose(dr[:, 0], [0.0, 7.0, 0.0])  # z = h_obs counts as inside


def test_uav_above_h_obs_has_zero_depths():
    cyl = np.array([[0.0, 0.0, 30.0]])
    rect = np.array([[0.0, 0.0, 20.0, 10.0]])
    q = np.array([[0.0, 0.0, 120.001], [5.0, 5.0, 150.0]])
    dc, dr = obstacle_depths(q, cyl, rect, H_OBS)
    assert np.all(dc == 0) and np.all(dr == 0)


def test_box_overshoot_hand_values():
    lo, hi = np.array([0.0, 0.0, 100.0]), np.array([500.0, 500.0, 150.0])
    q = np.array(
        [
            [250.0, 250.0, 120.0],  # inside
            [500.0, 0.0, 100.0],  # on a corner of the box
            [505.0, 250.0, 120.0],  # 5 m past x_max
            [-3.0, 504.0, 120.0],  # past two faces: √(3² + 4²)
            [250.0, 250.0, 90.0],  # 10 m below h_min
            [-1.0, -2.0, 152.0],  # past three faces: √(1 + 4 + 4)
        ]
    )
    np.testing.assert_allclose(box_overshoot(q, lo, hi), [0, 0, 5, 5, 10, 3], atol=1e-12)


# ---------------------------------------------------------------- blockage


def test_segment_tangent_to_cylinder_is_not_blocked():
    # UAV below h_obs at (−20, 10), UD at (20, 10); circle centre (0, 0), R = 10:
    # the segment touches it at (0, 10) only.
    cyl = [[0.0, 0.0, 10.0]]
    assert not blocked((-20.0, 10.0, 100.0), (20.0, 10.0), cyl)
    assert blocked((-20.0, 9.9, 100.0), (20.0, 9.9), cyl)
    assert blocked((-20.0, 0.0, 100.0), (20.0, 0.0), cyl)


def test_segment_along_rect_edge_or_through_corner_is_not_blocked():
    rect = [[0.0, 0.0, 10.0, 10.0]]
    assert not blocked((-20.0, 10.0, 100.0), (20.0, 10.0), rect=rect)  # along the top edge
    assert not blocked((0.0, 20.0, 100.0), (20.0, 0.0), rect=rect)  # through the corner (10, 10)
    assert blocked((0.0, 19.0, 100.0), (19.0, 0.0), rect=rect)  # cuts the corner
    assert blocked((-20.0, 0.0, 100.0), (20.0, 0.0), rect=rect)  # straight through
    assert blocked((0.0, -30.0, 100.0), (0.0, 30.0), rect=rect)  # vertical segment through


def test_ud_inside_obstacle_is_always_blocked():
    cyl = [[100.0, 100.0, 20.0]]
    rect = [[300.0, 300.0, 30.0, 15.0]]
    # Directly overhead, high above h_obs (a zero-length horizontal part).
    assert blocked((100.0, 100.0, 150.0), (100.0, 100.0), cyl)
    assert blocked((300.0, 300.0, 150.0), (300.0, 300.0), rect=rect)
    assert blocked((105.0, 95.0, 149.0), (101.0, 99.0), cyl)
    assert blocked((310.0, 305.0, 149.0), (305.0, 302.0), rect=rect)
    # From far away.
    assert blocked((0.0, 0.0, 150.0), (110.0, 100.0), cyl)
    assert blocked((500.0, 500.0, 150.0), (290.0, 310.0), rect=rect)


def test_uav_above_h_obs_passes_over_then_descends():
    """UAV at (0, 0, 150) to a UD at (100, 0): the line is at z = 150(1 − x/100) and crosses
    h_obs = 120 at x = 20. An obstacle spanning x ∈ [5, 15] is flown over (z ∈ [127.5,
    142.5] there); one spanning x ∈ [45, 55] is below 120 m and blocks."""
    uav, ud = (0.0, 0.0, 150.0), (100.0, 0.0)
    assert not blocked(uav, ud, [[10.0, 0.0, 5.0]])
    assert not blocked(uav, ud, rect=[[10.0, 0.0, 5.0, 5.0]])
    assert blocked(uav, ud, [[50.0, 0.0, 5.0]])
    assert blocked(uav, ud, rect=[[50.0, 0.0, 5.0, 5.0]])
    # An obstacle straddling the crossing point x = 20 (x ∈ [15, 25]) blocks.
    assert blocked(uav, ud, rect=[[20.0, 0.0, 5.0, 5.0]])
    # A lower obstacle (h_obs = 60, crossed at x = 60) no longer blocks at x ∈ [45, 55].
    assert not blocked(uav, ud, [[50.0, 0.0, 5.0]], h_obs=60.0)


def test_los_blocked_batched_shapes():
    cyl = np.array([[[50.0, 0.0, 5.0]], [[500.0, 500.0, 5.0]]])  # (B=2, I=1, 3)
    rect = np.zeros((2, 0, 4))
    uav = np.array([[[0.0, 0.0, 110.0]], [[0.0, 0.0, 110.0]]])  # (2, N=1, 3)
    ud = np.array([[[100.0, 0.0], [0.0, 100.0]], [[100.0, 0.0], [0.0, 100.0]]])  # (2, K=2, 2)
    out = los_blocked(uav, ud, cyl, rect, H_OBS)
    assert out.shape == (2, 1, 2)
    np.testing.assert_array_equal(out, [[[True, False]], [[False, False]]])


def _sampled_blocked(uav, ud, cyl, rect, h_obs, grow, step=0.2):
    """Brute force: sample the 3-D segment every ≤ ``step`` m and test whether any sample
    lies strictly inside an obstacle volume grown by ``grow`` m (in footprint and height)."""
    p0 = np.asarray(uav, dtype=float)
    p1 = np.array([ud[0], ud[1], 0.0])
    n = int(np.ceil(np.linalg.norm(p1 - p0) / step)) + 1
    tau = np.linspace(0.0, 1.0, n + 1)[:, None]
    pts = p0 + tau * (p1 - p0)
    low = pts[:, 2] < h_obs + grow
    hit = np.zeros(len(pts), dtype=bool)
    for cx, cy, r in cyl:
        hit |= np.hypot(pts[:, 0] - cx, pts[:, 1] - cy) < r + grow
    for cx, cy, w, h in rect:
        hit |= (np.abs(pts[:, 0] - cx) < w + grow) & (np.abs(pts[:, 1] - cy) < h + grow)
    return bool(np.any(hit & low))


@settings(max_examples=150)
@given(
    seed=st.integers(0, 2**32 - 1),
    n_cyl=st.integers(0, 2),
    n_rect=st.integers(0, 2),
)
def test_los_blocked_matches_brute_force_sampling(seed, n_cyl, n_rect):
    """Oracle: dense sampling of the 3-D segment against the obstacle volumes. Only cases
    that are robust (the same verdict for obstacles shrunk and grown by 0.5 m) are
    compared; sampling every 0.2 m cannot miss a volume grown by 0.5 m."""
    rng = np.random.default_rng(seed)
    cyl = np.column_stack([rng.uniform(0, 200, (n_cyl, 2)), rng.uniform(5, 40, n_cyl)])
    rect = np.column_stack([rng.uniform(0, 200, (n_rect, 2)), rng.uniform(5, 40, (n_rect, 2))])
    h_obs = rng.uniform(105, 145)
    uav = np.array([*rng.uniform(0, 200, 2), rng.uniform(100, 150)])
    ud = rng.uniform(0, 200, 2)
    inner = _sampled_blocked(uav, ud, cyl, rect, h_obs, grow=-0.5)
    outer = _sampled_blocked(uav, ud, cyl, rect, h_obs, grow=+0.5)
    assume(inner == outer)
    assert blocked(uav, ud, cyl, rect, h_obs) == inner


@settings(max_examples=100)
@given(seed=st.integers(0, 2**32 - 1), kind=st.sampled_from(["cyl", "rect"]))
def test_ud_inside_footprint_blocked_from_anywhere(seed, kind):
    rng = np.random.default_rng(seed)
    if kind == "cyl":
        c = np.array([[250.0, 250.0, rng.uniform(20, 50)]])
        r = c[0, 2] * np.sqrt(rng.uniform(0, 0.99))
        phi = rng.uniform(0, 2 * np.pi)
        ud = c[0, :2] + r * np.array([np.cos(phi), np.sin(phi)])
        args = (c, NO_RECT)
    else:
        rc = np.array([[250.0, 250.0, *rng.uniform(20, 60, 2)]])
        ud = rc[0, :2] + rng.uniform(-0.99, 0.99, 2) * rc[0, 2:]
        args = (NO_CYL, rc)
    uav = np.array([*rng.uniform(0, 500, 2), rng.uniform(100, 150)])
    assert blocked(uav, ud, *args, h_obs=rng.uniform(101, 149))


# ------------------------------------------------------------ overlap helper


def test_footprints_overlap_hand_cases():
    c1 = np.array([0.0, 0.0, 10.0])
    assert footprints_overlap("cyl", c1, "cyl", np.array([19.0, 0.0, 10.0]))
    assert not footprints_overlap("cyl", c1, "cyl", np.array([21.0, 0.0, 10.0]))
    r1 = np.array([0.0, 0.0, 10.0, 5.0])
    assert footprints_overlap("rect", r1, "rect", np.array([19.0, 9.0, 10.0, 5.0]))
    assert not footprints_overlap("rect", r1, "rect", np.array([19.0, 11.0, 10.0, 5.0]))
    # Circle near a rectangle corner: centre (17, 9) is √(7² + 4²) ≈ 8.06 m from corner.
    assert footprints_overlap("cyl", np.array([17.0, 9.0, 8.5]), "rect", r1)
    assert not footprints_overlap("rect", r1, "cyl", np.array([17.0, 9.0, 8.0]))
