"""Satisfaction sigmoid (docs/model.md §8.6)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from uavsim.physics import satisfaction

CLASSES = [(6.0, 2.0), (8.0, 3.0), (12.0, 4.0)]  # (λ, R_target) of docs/model.md §8.6


@settings(max_examples=300)
@given(
    rate=st.floats(-1e300, 1e300, allow_nan=False),
    lam=st.floats(1e-3, 1e3),
    target=st.floats(1e-3, 1e3),
    c=st.floats(0.0, 50.0),
)
def test_satisfaction_in_unit_interval(rate, lam, target, c):
    f = float(satisfaction(rate, lam, target, c))
    assert 0.0 <= f <= 1.0


@settings(max_examples=50)
@given(st.lists(st.floats(-1e6, 1e6, allow_nan=False), min_size=2, max_size=20))
def test_satisfaction_monotone_in_rate(rates):
    r = np.sort(np.array(rates))
    f = satisfaction(r, 8.0, 3.0)
    assert np.all(np.diff(f) >= 0)


@pytest.mark.parametrize(("lam", "target"), CLASSES)
def test_satisfaction_at_target_is_one_minus_exp_minus_c(lam, target):
    # f(R_target) = 1/(1 + e^−8) = 1 − e^−8 + O(e^−16).
    assert float(satisfaction(target, lam, target)) == pytest.approx(1 - math.exp(-8), abs=1e-6)
    assert float(satisfaction(target, lam, target)) == pytest.approx(
        1 / (1 + math.exp(-8)), rel=1e-15
    )


@pytest.mark.parametrize(("lam", "target"), [(8.0, 3.0), (4.0, 2.0), (2.0, 5.0), (0.5, 20.0)])
def test_satisfaction_exactly_half_at_target_minus_c_over_lambda(lam, target):
    # These λ make C/λ and R_target − C/λ exact in binary, so the argument is exactly 0.
    assert float(satisfaction(target - 8.0 / lam, lam, target, 8.0)) == 0.5


@pytest.mark.parametrize(
    ("lam", "target", "half_at"), [(6.0, 2.0, 2 / 3), (8.0, 3.0, 2.0), (12.0, 4.0, 10 / 3)]
)
def test_half_points_of_spec_classes(lam, target, half_at):
    # docs/model.md §8.6: f = ½ at 0.67, 2.0 and 3.33 Mbit/s for the three classes.
    assert float(satisfaction(half_at, lam, target)) == pytest.approx(0.5, abs=1e-12)


def test_satisfaction_broadcasts_and_matches_formula():
    rate = np.array([[0.0, 1.0, 2.5], [3.0, 4.0, 10.0]])
    lam = np.array([6.0, 8.0, 12.0])
    target = np.array([2.0, 3.0, 4.0])
    out = satisfaction(rate, lam, target, 8.0)
    ref = np.array(
        [
            [1 / (1 + math.exp(-lam[j] * (rate[i, j] - target[j]) - 8.0)) for j in range(3)]
            for i in range(2)
        ]
    )
    np.testing.assert_allclose(out, ref, rtol=1e-13)


def test_satisfaction_extremes_do_not_overflow():
    with np.errstate(all="raise"):
        assert float(satisfaction(-1e300, 12.0, 4.0)) == 0.0
        assert float(satisfaction(1e300, 12.0, 4.0)) == 1.0
