"""Violations checked along the slot's path: a UAV's chord against obstacle
volumes and the closest approach of two UAVs, against hand cases and dense sampling."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from uavsim.config import load_config
from uavsim.envs import UAVNetworkEnv
from uavsim.physics import obstacle_depths
from uavsim.physics.geometry import min_pair_distance, segment_obstacle_depths

H_OBS = 120.0
NO_CYL = np.zeros((0, 3))
NO_RECT = np.zeros((0, 4))
RECT = np.array([[200.0, 200.0, 20.0, 10.0]])  # x in (180, 220), y in (190, 210)
CYL = np.array([[300.0, 300.0, 30.0]])


def depths(p0, p1, cyl=NO_CYL, rect=NO_RECT, h_obs=H_OBS):
    dc, dr = segment_obstacle_depths(
        np.array([p0], float),
        np.array([p1], float),
        np.asarray(cyl, float).reshape(-1, 3),
        np.asarray(rect, float).reshape(-1, 4),
        h_obs,
    )
    return dc[0], dr[0]


def test_a_straight_pass_through_a_corner_is_counted_where_the_end_check_was_not():
    # (170, 205) → (190, 185) cuts the corner (180, 190): inside for τ ∈ (0.5, 0.75)
    p0, p1 = [170.0, 205.0, 110.0], [190.0, 185.0, 110.0]
    _, dr = depths(p0, p1, rect=RECT)
    # both ends are outside: the old slot-end check saw nothing
    assert obstacle_depths(np.array([p0, p1]), NO_CYL, RECT, H_OBS)[1].max() == 0.0
    # depth min(x − 180, y − 190) = min(20τ − 10, 15 − 20τ) peaks at τ = 0.625: 2.5 m
    assert dr[0] == pytest.approx(2.5)


def test_a_chord_through_a_cylinder_has_depth_r_minus_its_distance_from_the_centre():
    dc, _ = depths([250.0, 310.0, 105.0], [350.0, 310.0, 105.0], cyl=CYL)
    assert dc[0] == pytest.approx(30.0 - 10.0)


@pytest.mark.parametrize(
    ("p0", "p1"),
    [
        ([250.0, 330.0, 110.0], [350.0, 330.0, 110.0]),  # tangent to the cylinder
        ([150.0, 210.0, 110.0], [250.0, 210.0, 110.0]),  # along the rectangle's top edge
        ([170.0, 200.0, 110.0], [190.0, 180.0, 110.0]),  # touches the corner (180, 190)
        ([190.0, 200.0, 125.0], [210.0, 200.0, 125.0]),  # over the rectangle, above H_obs
    ],
)
def test_a_path_that_only_grazes_a_footprint_or_passes_above_is_not_counted(p0, p1):
    dc, dr = depths(p0, p1, cyl=CYL, rect=RECT)
    assert dc[0] == 0.0 and dr[0] == 0.0


def test_only_the_part_of_the_chord_below_h_obs_counts():
    # descends from 130 m to 110 m across the rectangle: below 120 m only for x > 200
    _, dr = depths([180.0, 200.0, 130.0], [220.0, 200.0, 110.0], rect=RECT)
    assert dr[0] == pytest.approx(10.0)  # at (200, 200): min(20 − 0, 10 − 0)
    _, dr = depths([180.0, 200.0, 130.0], [195.0, 200.0, 121.0], rect=RECT)
    assert dr[0] == 0.0


@st.composite
def segments(draw):
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    p0 = rng.uniform([150.0, 150.0, 100.0], [350.0, 350.0, 140.0], (4, 3))
    step = rng.uniform(-20.0, 20.0, (4, 3)) * draw(st.sampled_from([0.0, 0.3, 1.0]))
    cyl = np.column_stack([rng.uniform(200, 300, (2, 2)), rng.uniform(10, 40, 2)])
    rect = np.column_stack([rng.uniform(200, 300, (2, 2)), rng.uniform(5, 40, (2, 2))])
    return p0, p0 + step, cyl, rect


@settings(max_examples=150, deadline=None)
@given(segments())
def test_path_depth_is_the_maximum_of_the_point_depth_along_the_chord(case):
    p0, p1, cyl, rect = case
    dc, dr = segment_obstacle_depths(p0, p1, cyl, rect, H_OBS)
    tau = np.linspace(0.0, 1.0, 4001)[:, None, None]
    path = p0 + tau * (p1 - p0)  # (T, N, 3)
    sc, sr = obstacle_depths(path, cyl, rect, H_OBS)  # (T, N, I), (T, N, J)
    # exact maximum ≥ the sampled one, and within the sampling step of it
    assert np.all(dc >= sc.max(axis=0) - 1e-9) and np.all(dr >= sr.max(axis=0) - 1e-9)
    np.testing.assert_allclose(dc, sc.max(axis=0), atol=0.02)
    np.testing.assert_allclose(dr, sr.max(axis=0), atol=0.02)
    # a hovering UAV (zero-length chord) has its point's depth
    hc, hr = segment_obstacle_depths(p0, p0, cyl, rect, H_OBS)
    pc, pr = obstacle_depths(p0, cyl, rect, H_OBS)
    np.testing.assert_allclose(hc, pc, atol=1e-12)
    np.testing.assert_allclose(hr, pr, atol=1e-12)


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_each_chord_gets_the_same_bits_in_a_batch_as_alone(seed):
    """The check computes only the chords (and chord–rectangle pairs) that can meet a
    footprint; that choice must never change a chord's numbers, far chords included."""
    rng = np.random.default_rng(seed)
    B, N = 3, 4
    p0 = rng.uniform([0.0, 0.0, 100.0], [500.0, 500.0, 140.0], (B, N, 3))
    p1 = p0 + rng.uniform(-20.0, 20.0, (B, N, 3)) * rng.choice([0.0, 1.0], (B, N, 1))
    cyl = np.concatenate([rng.uniform(150, 350, (B, 2, 2)), rng.uniform(10, 40, (B, 2, 1))], -1)
    rect = np.concatenate([rng.uniform(150, 350, (B, 3, 2)), rng.uniform(5, 40, (B, 3, 2))], -1)
    dc, dr = segment_obstacle_depths(p0, p1, cyl, rect, H_OBS)
    for b in range(B):
        for n in range(N):
            c1, r1 = segment_obstacle_depths(
                p0[b, n : n + 1], p1[b, n : n + 1], cyl[b], rect[b], H_OBS
            )
            assert dc[b, n].tobytes() == c1[0].tobytes() and dr[b, n].tobytes() == r1[0].tobytes()


def test_two_uavs_crossing_paths_at_the_same_time_meet():
    p0 = np.array([[0.0, 0.0, 120.0], [10.0, 0.0, 120.0]])
    p1 = np.array([[10.0, 0.0, 120.0], [0.0, 0.0, 120.0]])  # they swap places
    d = min_pair_distance(p0, p1)
    assert d[0, 1] == pytest.approx(0.0, abs=1e-12) and d[1, 0] == d[0, 1]
    # both move 5 m sideways in parallel: always 10 m apart
    d = min_pair_distance(p0, p0 + np.array([0.0, 5.0, 0.0]))
    assert d[0, 1] == pytest.approx(10.0)


@settings(max_examples=100, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_closest_approach_matches_dense_sampling(seed):
    rng = np.random.default_rng(seed)
    p0 = rng.uniform(0.0, 30.0, (2, 4, 3))
    p1 = p0 + rng.uniform(-20.0, 20.0, (2, 4, 3))
    d = min_pair_distance(p0, p1)
    tau = np.linspace(0.0, 1.0, 20001)[:, None, None, None]
    path = p0 + tau * (p1 - p0)  # (T, 2, 4, 3)
    sampled = np.linalg.norm(path[:, :, :, None] - path[:, :, None, :], axis=-1).min(axis=0)
    assert np.all(d <= sampled + 1e-9)
    np.testing.assert_allclose(d, sampled, atol=2e-3)


def test_the_simulator_counts_a_corner_cut_within_one_slot():
    """A UAV flying at 20 m/s through a rectangle's corner in one slot, starting and
    ending outside it, is an obstacle violation with the chord's depth."""
    cfg = load_config(
        overrides=["scene.n_uavs=1", "action.association=gain", "action.motion_mode=velocity"]
    )
    env = UAVNetworkEnv(cfg)
    env.reset(seed=0)
    st_ = env.sim.state
    cx, cy, w, h = st_.rects[0, 0]
    start = np.array([cx - w - 6.0, cy - h + 8.0, 110.0])  # 6 m left of the left edge
    st_.q[0, 0] = start
    v = np.array([14.0, -14.0, 0.0])  # (19.8 m/s) ends at (cx − w + 8, cy − h − 6): outside
    st_.v[0, 0] = v
    action = np.zeros(env.action_space.shape, np.float32)
    action[:3] = v / cfg.kinematics.v_max  # hold the velocity
    _, _, _, _, info = env.step(action)
    end = env.sim.state.q[0, 0]
    assert obstacle_depths(end[None], NO_CYL, st_.rects[0], cfg.obstacles.h_obs)[1].max() == 0
    assert info["violations"]["obstacle"] == 1
    # the chord x − (cx − w) = −6 + 14τ, y − (cy − h) = 8 − 14τ is deepest where both
    # equal 1 (τ = 0.5): depth 1 m
    assert info["reward_terms"]["rectangle"] == pytest.approx(cfg.reward.kappa3 * 0.1**2)
