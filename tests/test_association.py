"""Greedy capacity-constrained association (docs/model.md §8.5) against the literal greedy loop."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from uavsim.physics import greedy_association, slot_layout
from uavsim.physics.association import _best_uav, greedy_association_reference


def literal_greedy(scores, capacity, available=None):
    """An independent greedy loop (sort all pairs by descending score, assign if the UD is
    free, the UAV is live and has room, and the pair is allowed)."""
    N, K = scores.shape
    pairs = sorted(
        ((scores[n, k], n, k) for n in range(N) for k in range(K) if np.isfinite(scores[n, k])),
        reverse=True,
    )
    serving = [-1] * K
    load = [0] * N
    for _, n, k in pairs:
        if available is not None and not available[n]:
            continue
        if serving[k] == -1 and load[n] < capacity:
            serving[k] = n
            load[n] += 1
    return np.array(serving)


def test_hand_case_capacity_binds():
    # Pairs by score: (0,0)=5 → UD0→0; (0,1)=4 → UD1→0; (0,2)=3: UAV 0 full;
    # (1,1)=2, (1,0)=1: UDs taken; (1,2)=0 → UD2→1.
    s = np.array([[5.0, 4.0, 3.0], [1.0, 2.0, 0.0]])
    np.testing.assert_array_equal(greedy_association(s, 2), [0, 0, 1])
    # UAV 0 failed: UAV 1 takes UD1 (2) and UD0 (1), then it is full: UD2 unserved.
    np.testing.assert_array_equal(greedy_association(s, 2, np.array([False, True])), [1, 1, -1])
    # No UAV available: nobody is served.
    np.testing.assert_array_equal(greedy_association(s, 2, np.array([False, False])), [-1] * 3)
    # Capacity 3: all to UAV 0.
    np.testing.assert_array_equal(greedy_association(s, 3), [0, 0, 0])


def test_hand_case_greedy_is_not_per_ud_argmax():
    # UD0 prefers UAV0 (10 > 9) and so does UD1 (11 > 1), capacity 1: UD1 wins UAV0 by
    # the higher pair score, UD0 falls back to UAV1.
    s = np.array([[10.0, 11.0], [9.0, 1.0]])
    np.testing.assert_array_equal(greedy_association(s, 1), [1, 0])


def test_forbidden_pairs_are_never_assigned():
    s = np.array([[-np.inf, 1.0], [-np.inf, 2.0]])
    np.testing.assert_array_equal(greedy_association(s, 2), [-1, 1])


@st.composite
def assoc_problems(draw, batch: bool):
    B = draw(st.integers(1, 4)) if batch else None
    N = draw(st.integers(1, 6))
    K = draw(st.integers(1, 12))
    shape = (B, N, K) if batch else (N, K)
    scores = draw(
        hnp.arrays(np.float64, shape, elements=st.floats(-100.0, 100.0, width=64), unique=True)
    )
    forbid = draw(hnp.arrays(np.bool_, shape, elements=st.booleans()))
    if draw(st.booleans()):
        scores = np.where(forbid & (scores > 50), -np.inf, scores)
    capacity = draw(st.integers(1, K + 1))
    available = draw(hnp.arrays(np.bool_, shape[:-1], elements=st.booleans()))
    return scores, capacity, available


def _check_constraints(serving, scores, capacity, available):
    N = scores.shape[-2]
    assert serving.dtype.kind == "i"
    assert np.all((serving >= -1) & (serving < N))
    served = serving >= 0
    # Never an unavailable UAV, never a forbidden pair.
    assert np.all(available[serving[served]])
    assert np.all(np.isfinite(scores[serving[served], np.nonzero(served)[0]]))
    # Load ≤ capacity.
    load = np.bincount(serving[served], minlength=N)
    assert np.all(load <= capacity)


@settings(max_examples=200)
@given(assoc_problems(batch=False))
def test_vectorised_equals_reference_loop(problem):
    scores, capacity, available = problem
    got = greedy_association(scores, capacity, available)
    ref = greedy_association_reference(scores, capacity, available)
    np.testing.assert_array_equal(got, ref)
    np.testing.assert_array_equal(got, literal_greedy(scores, capacity, available))
    _check_constraints(got, scores, capacity, available)


@settings(max_examples=100)
@given(assoc_problems(batch=True))
def test_vectorised_batched_equals_reference_per_row(problem):
    scores, capacity, available = problem
    got = greedy_association(scores, capacity, available)
    assert got.shape == (scores.shape[0], scores.shape[2])
    for b in range(scores.shape[0]):
        np.testing.assert_array_equal(
            got[b], greedy_association_reference(scores[b], capacity, available[b])
        )
        np.testing.assert_array_equal(got[b], literal_greedy(scores[b], capacity, available[b]))
        _check_constraints(got[b], scores[b], capacity, available[b])


@settings(max_examples=60)
@given(assoc_problems(batch=False))
def test_no_available_uav_with_spare_capacity_is_left_idle(problem):
    """Maximality: an unserved UD has no allowed live UAV with spare capacity."""
    scores, capacity, available = problem
    serving = greedy_association(scores, capacity, available)
    load = np.bincount(serving[serving >= 0], minlength=scores.shape[0])
    for k in np.nonzero(serving < 0)[0]:
        for n in range(scores.shape[0]):
            assert not (available[n] and np.isfinite(scores[n, k]) and load[n] < capacity)


def test_without_available_argument_all_uavs_live(rng):
    s = rng.standard_normal((3, 7))
    np.testing.assert_array_equal(
        greedy_association(s, 2), greedy_association_reference(s, 2, np.ones(3, dtype=bool))
    )


# ---------------------------------------------------------------- slot layout


def test_slot_layout_hand_case():
    serving = np.array([1, -1, 0, 1, 1, 0])
    idx, valid = slot_layout(serving, n_uavs=3, capacity=4)
    np.testing.assert_array_equal(valid, [[1, 1, 0, 0], [1, 1, 1, 0], [0, 0, 0, 0]])
    np.testing.assert_array_equal(idx, [[2, 5, 0, 0], [0, 3, 4, 0], [0, 0, 0, 0]])


def test_slot_layout_capacity_larger_than_k():
    idx, valid = slot_layout(np.array([0, 0]), n_uavs=1, capacity=5)
    assert idx.shape == (1, 5) and valid.shape == (1, 5)
    np.testing.assert_array_equal(valid, [[1, 1, 0, 0, 0]])
    np.testing.assert_array_equal(idx, [[0, 1, 0, 0, 0]])


@settings(max_examples=60)
@given(assoc_problems(batch=True))
def test_slot_layout_consistent_with_serving(problem):
    scores, capacity, available = problem
    B, N, K = scores.shape
    serving = greedy_association(scores, capacity, available)
    idx, valid = slot_layout(serving, N, capacity)
    assert idx.shape == (B, N, capacity) and valid.shape == (B, N, capacity)
    for b in range(B):
        for n in range(N):
            members = [k for k in range(K) if serving[b, k] == n]
            m = len(members)
            # Valid slots come first and list the UAV's UDs in increasing index order.
            assert valid[b, n].tolist() == [True] * m + [False] * (capacity - m)
            assert idx[b, n, :m].tolist() == members
            assert np.all(idx[b, n, m:] == 0)


@pytest.mark.parametrize("capacity", [1, 2])
def test_greedy_reference_docstring_example(capacity):
    # A 2 × 2 check of the reference oracle itself.
    s = np.array([[4.0, 3.0], [2.0, 1.0]])
    expected = [0, 0] if capacity == 2 else [0, 1]
    np.testing.assert_array_equal(greedy_association_reference(s, capacity), expected)


@given(
    hnp.arrays(
        np.float64,
        hnp.array_shapes(min_dims=2, max_dims=4, max_side=6),
        elements=st.sampled_from([-np.inf, 0.0, 1.0, 2.0]),  # many ties
    )
)
def test_each_uds_best_uav_is_numpys_argmax_ties_included(cand):
    best, top = _best_uav(cand)
    np.testing.assert_array_equal(best, np.argmax(cand, axis=-2))
    np.testing.assert_array_equal(top, cand.max(-2))
