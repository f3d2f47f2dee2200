"""Seeded scenario layouts (docs/model.md §8.1): obstacles, UDs, UAV starts."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from uavsim.config import Config, load_config
from uavsim.sim import Simulator, make_streams, sample_layout, sample_uav_starts
from uavsim.sim.layout import seeded_layout


def _circle_circle_overlap(a, b):
    return np.hypot(a[0] - b[0], a[1] - b[1]) < a[2] + b[2]


def _rect_rect_overlap(a, b):
    return abs(a[0] - b[0]) < a[2] + b[2] and abs(a[1] - b[1]) < a[3] + b[3]


def _circle_rect_overlap(c, r):
    # Closest point of the rectangle to the circle centre (clamp), then compare with R.
    px = min(max(c[0], r[0] - r[2]), r[0] + r[2])
    py = min(max(c[1], r[1] - r[3]), r[1] + r[3])
    return np.hypot(c[0] - px, c[1] - py) < c[2]


def _inside_circle(p, c):
    return np.hypot(p[0] - c[0], p[1] - c[1]) < c[2]


def _inside_rect(p, r):
    return abs(p[0] - r[0]) < r[2] and abs(p[1] - r[1]) < r[3]


def _inside_any(p, cyl, rect):
    return any(_inside_circle(p, c) for c in cyl) or any(_inside_rect(p, r) for r in rect)


def check_layout(cfg: Config, lay) -> None:
    s, o, u = cfg.scene, cfg.obstacles, cfg.users
    assert lay.cylinders.shape == (o.n_cylinders, 3)
    assert lay.rects.shape == (o.n_rectangles, 4)
    # Sizes in their ranges, footprints inside the area (not over its edge).
    for cx, cy, r in lay.cylinders:
        assert o.cylinder_radius[0] <= r <= o.cylinder_radius[1]
        assert r <= cx <= s.x_max - r and r <= cy <= s.y_max - r
    for cx, cy, w, h in lay.rects:
        assert o.rect_half_side[0] <= w <= o.rect_half_side[1]
        assert o.rect_half_side[0] <= h <= o.rect_half_side[1]
        assert w <= cx <= s.x_max - w and h <= cy <= s.y_max - h
    # No two obstacles overlap.
    for a, b in itertools.combinations(lay.cylinders, 2):
        assert not _circle_circle_overlap(a, b)
    for a, b in itertools.combinations(lay.rects, 2):
        assert not _rect_rect_overlap(a, b)
    for c in lay.cylinders:
        for r in lay.rects:
            assert not _circle_rect_overlap(c, r)
    # UDs: in the area; the first round(fraction·K) are drawn inside an obstacle; any
    # other UD is indoor exactly when it stands in a footprint (indoor by geometry).
    K = u.n_users
    assert lay.ud_xy.shape == (K, 2)
    assert np.all((lay.ud_xy >= 0) & (lay.ud_xy <= [s.x_max, s.y_max]))
    assert np.all(lay.indoor[: u.n_indoor])
    shapes = [("cyl", c) for c in lay.cylinders] + [("rect", r) for r in lay.rects]
    for k in range(K):
        p = lay.ud_xy[k]
        j = lay.ud_obstacle[k]
        if j >= 0:
            kind, sh = shapes[j]
            assert (_inside_circle if kind == "cyl" else _inside_rect)(p, sh)
        else:
            assert not _inside_any(p, lay.cylinders, lay.rects)
    assert lay.urgency.shape == (K,)
    assert np.all((lay.urgency >= 0) & (lay.urgency < len(u.classes)))


def check_starts(cfg: Config, lay, starts: np.ndarray) -> None:
    s = cfg.scene
    assert starts.shape == (s.n_uavs, 3)
    assert np.all(starts >= [0, 0, s.h_min]) and np.all(starts <= [s.x_max, s.y_max, s.h_max])
    for q in starts:
        if q[2] <= cfg.obstacles.h_obs:
            assert not _inside_any(q[:2], lay.cylinders, lay.rects)
    for a, b in itertools.combinations(starts, 2):
        assert np.linalg.norm(a - b) >= cfg.kinematics.d_min


def test_default_layout_seed_2018():
    cfg = Config()
    lay = seeded_layout(cfg)
    check_layout(cfg, lay)
    # round(0.2·30) = 6 drawn indoors, and two outdoor draws land in a rectangle
    assert np.all(lay.indoor[:6]) and int(lay.indoor.sum()) == 8
    starts = sample_uav_starts(cfg, lay, make_streams(0, 1)[0])
    check_starts(cfg, lay, starts)


@settings(max_examples=40)
@given(
    seed=st.integers(0, 2**31),
    n_cyl=st.integers(0, 5),
    n_rect=st.integers(0, 6),
    k=st.integers(1, 60),
    frac=st.sampled_from([0.0, 0.1, 0.2, 0.5, 1.0]),
    n_uavs=st.integers(1, 8),
)
def test_random_layouts_satisfy_constraints(seed, n_cyl, n_rect, k, frac, n_uavs):
    if n_cyl + n_rect == 0:
        frac = 0.0
    cfg = load_config(
        overrides=[
            f"obstacles.n_cylinders={n_cyl}",
            f"obstacles.n_rectangles={n_rect}",
            f"users.n_users={k}",
            f"users.indoor_fraction={frac}",
            f"scene.n_uavs={n_uavs}",
            f"users.layout_seed={seed}",
        ]
    )
    rng = np.random.default_rng(seed)
    lay = sample_layout(cfg, rng)
    check_layout(cfg, lay)
    check_starts(cfg, lay, sample_uav_starts(cfg, lay, rng))


def test_uav_starts_keep_large_d_min():
    cfg = load_config(overrides=["scene.n_uavs=20", "kinematics.d_min=20"])
    lay = sample_layout(cfg, np.random.default_rng(1))
    for s in range(5):
        check_starts(cfg, lay, sample_uav_starts(cfg, lay, np.random.default_rng(s)))


def test_starts_avoid_obstacle_volumes_when_obstacles_dominate():
    # Tall obstacles over the whole band below h_obs = 149: most draws land low.
    cfg = load_config(overrides=["obstacles.h_obs=149", "obstacles.n_rectangles=6"])
    lay = sample_layout(cfg, np.random.default_rng(7))
    for s in range(10):
        check_starts(cfg, lay, sample_uav_starts(cfg, lay, np.random.default_rng(s)))


def test_same_layout_seed_same_layout():
    cfg = Config()
    a = sample_layout(cfg, np.random.default_rng(2018))
    b = sample_layout(cfg, np.random.default_rng(2018))
    for name in ("cylinders", "rects", "ud_xy", "ud_obstacle", "urgency"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    c = sample_layout(cfg, np.random.default_rng(2019))
    assert not np.array_equal(a.ud_xy, c.ud_xy)


def test_fixed_layout_shared_across_episode_seeds():
    cfg = Config()
    s1 = Simulator(cfg, make_streams(0, 2))
    s2 = Simulator(cfg, make_streams(99, 1))
    s1.reset()
    s2.reset()
    for name in ("cylinders", "rects", "ud", "ud_obstacle", "urgency"):
        a, b = getattr(s1.state, name), getattr(s2.state, name)
        np.testing.assert_array_equal(a[0], b[0])
        np.testing.assert_array_equal(a[1], b[0])
    # UAV starts do depend on the episode seed.
    assert not np.array_equal(s1.state.q[0], s2.state.q[0])
    assert not np.array_equal(s1.state.q[0], s1.state.q[1])


def test_per_episode_layout_differs_between_streams():
    cfg = load_config(overrides=["users.layout=per-episode"])
    sim = Simulator(cfg, make_streams(0, 2))
    sim.reset()
    assert not np.array_equal(sim.state.ud[0], sim.state.ud[1])
    for b in range(2):
        from uavsim.sim.layout import Layout

        lay = Layout(
            sim.state.cylinders[b],
            sim.state.rects[b],
            sim.state.ud[b],
            sim.state.ud_obstacle[b],
            sim.state.urgency[b],
        )
        check_layout(cfg, lay)
        check_starts(cfg, lay, sim.state.q[b])


@pytest.mark.parametrize(
    ("k", "expected"), [(30, 6), (10, 2), (7, 1), (1, 0), (50, 10), (8, 2), (13, 3)]
)  # 8 and 13: round(1.6) = 2 and round(2.6) = 3, where truncation would give 1 and 2
def test_indoor_count(k, expected):
    cfg = load_config(overrides=[f"users.n_users={k}"])
    assert cfg.users.n_indoor == expected  # round(0.2·K)
    lay = sample_layout(cfg, np.random.default_rng(3))
    assert np.all(lay.indoor[:expected])  # drawn indoors; more may be covered by geometry
    assert int(lay.indoor.sum()) >= expected


def _layout(*overrides: str):
    return seeded_layout(load_config(overrides=list(overrides)))


@pytest.mark.parametrize("k_small", [10, 20, 25])
def test_layouts_nest_across_k(k_small):
    """The indoor and the outdoor UDs of K' < K are the first ones of K, with
    the same initial urgency; the obstacles do not change."""
    big, small = _layout("users.n_users=30"), _layout(f"users.n_users={k_small}")
    n_big, n_small = round(0.2 * 30), round(0.2 * k_small)
    np.testing.assert_array_equal(small.ud_xy[:n_small], big.ud_xy[:n_small])
    np.testing.assert_array_equal(small.urgency[:n_small], big.urgency[:n_small])
    n_out = k_small - n_small
    np.testing.assert_array_equal(small.ud_xy[n_small:], big.ud_xy[n_big : n_big + n_out])
    np.testing.assert_array_equal(small.urgency[n_small:], big.urgency[n_big : n_big + n_out])
    np.testing.assert_array_equal(small.cylinders, big.cylinders)
    np.testing.assert_array_equal(small.rects, big.rects)


def test_layouts_nest_across_j_and_covered_uds_become_indoor():
    """The first J rectangles are the same at J' > J, the cylinders and the outdoor draws
    never move, and an outdoor UD that an added rectangle covers becomes indoor."""
    layouts = {j: _layout(f"obstacles.n_rectangles={j}") for j in (0, 3, 8)}
    base = layouts[0]
    n_in = round(0.2 * 30)
    for j, lay in layouts.items():
        np.testing.assert_array_equal(lay.cylinders, base.cylinders)
        np.testing.assert_array_equal(lay.rects, layouts[8].rects[:j])
        np.testing.assert_array_equal(lay.ud_xy[n_in:], base.ud_xy[n_in:])
        np.testing.assert_array_equal(lay.urgency, base.urgency)
    covered = layouts[8].indoor[n_in:] & ~base.indoor[n_in:]
    assert covered.any()  # (with layout seed 2018 some outdoor draws fall in new rectangles)
    idx = n_in + np.flatnonzero(covered)
    n_cyl = len(base.cylinders)
    assert np.all(layouts[8].ud_obstacle[idx] >= n_cyl)  # held by a rectangle
    assert np.all(layouts[3].indoor[idx] == (layouts[3].ud_obstacle[idx] >= 0))


def test_changing_one_count_leaves_the_other_kinds_draws_alone():
    base = _layout()
    more_cyl = _layout("obstacles.n_cylinders=3")
    np.testing.assert_array_equal(more_cyl.cylinders[:2], base.cylinders)
    n_in = round(0.2 * 30)
    np.testing.assert_array_equal(more_cyl.ud_xy[n_in:], base.ud_xy[n_in:])
    np.testing.assert_array_equal(more_cyl.urgency, base.urgency)
