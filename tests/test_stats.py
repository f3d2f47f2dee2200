"""Seed-level intervals against data with known answers (uavsim.analysis.stats)."""

from __future__ import annotations

import numpy as np
import pytest

from uavsim.analysis.stats import (
    Estimate,
    difference_range,
    estimate,
    fitted_change,
    interval_text,
    iqm,
    mean_interval,
    metric_range,
    paired_difference,
)

MU = 0.5


def crossed(rng, seeds, episodes, sd_seed, sd_episode, sd_noise, mu=MU, ep_effect=None):
    """Normal scores with a seed effect (one policy), an episode effect (common random
    numbers: the same for every seed and scheme) and residual noise."""
    ep = sd_episode * rng.standard_normal((1, episodes)) if ep_effect is None else ep_effect
    return (
        mu
        + sd_seed * rng.standard_normal((seeds, 1))
        + ep
        + sd_noise * rng.standard_normal((seeds, episodes))
    )


def coverage(make, truth, reps=200) -> float:
    rng = np.random.default_rng(7)
    hits = 0
    for _ in range(reps):
        e = make(rng)
        hits += e.low <= truth <= e.high
    return hits / reps


@pytest.mark.parametrize(
    ("seeds", "sd_seed", "sd_episode", "lo", "hi"),
    [
        (10, 0.05, 0.05, 0.90, 0.99),  # both parts matter
        (3, 0.05, 0.02, 0.87, 0.99),  # 3 seeds, the seed spread dominates (t with ~2 dof)
        (3, 0.0, 0.03, 0.90, 0.99),  # a deterministic controller: no seed spread
        (1, 0.0, 0.03, 0.90, 0.99),  # one seed of a controller: episodes only
    ],
)
def test_mean_interval_covers_the_true_mean_95_percent(seeds, sd_seed, sd_episode, lo, hi):
    cov = coverage(
        lambda rng: mean_interval(crossed(rng, seeds, 20, sd_seed, sd_episode, 0.02)), MU
    )
    assert lo <= cov <= hi, cov


def test_three_seeds_whose_spread_dominates_still_get_about_95_percent() -> None:
    """A plain percentile bootstrap covers 74 % here (module docstring): its seed part
    cannot reach beyond the range of 3 seed means; the t interval's 2 dof can."""
    cov = coverage(lambda rng: mean_interval(crossed(rng, 3, 20, 0.05, 0.0, 0.001)), MU)
    assert cov >= 0.88, cov


def test_paired_difference_finds_a_known_shift_and_uses_the_pairing() -> None:
    shift = 0.03

    def pair(rng):
        ep = 0.1 * rng.standard_normal((1, 20))  # large episode effect, shared (CRN)
        a = crossed(rng, 3, 20, 0.005, 0, 0.01, mu=MU + shift, ep_effect=ep)
        b = crossed(rng, 3, 20, 0.005, 0, 0.01, ep_effect=ep)
        return a, b

    assert 0.88 <= coverage(lambda rng: paired_difference(*pair(rng)), shift) <= 0.99
    a, b = pair(np.random.default_rng(3))
    d = paired_difference(a, b)
    assert d.side(0.0) == 1  # the shift is detected ...
    ea, eb = mean_interval(a), mean_interval(b)
    unpaired = np.hypot(ea.high - ea.value, eb.high - eb.value)
    assert d.high - d.value < 0.5 * unpaired  # ... because the episode effect cancels


def test_fitted_change_of_a_known_line() -> None:
    x = [1, 2, 3, 4, 5]

    def line(rng):
        return fitted_change(x, [crossed(rng, 3, 20, 0.01, 0.01, 0.02, mu=0.1 * v) for v in x])

    assert 0.88 <= coverage(line, 0.4, reps=150) <= 0.99
    flat = fitted_change(x, [np.full((3, 20), 0.5) for _ in x])
    assert flat == Estimate(0.0, 0.0, 0.0, 3, 20)


def test_fitted_change_of_a_gain_over_baselines() -> None:
    x = [20, 30, 40]
    cells = [np.full((2, 4), 0.1 * i) for i in range(3)]  # 0, 0.1, 0.2
    base = [[np.full((1, 4), 0.05 * i), np.full((1, 4), 0.0)] for i in range(3)]  # mean 0.025 i
    assert fitted_change(x, cells, base).value == pytest.approx(0.2 - 0.05)


def test_intervals_are_deterministic_and_degenerate_data_has_zero_width() -> None:
    data = crossed(np.random.default_rng(1), 3, 20, 0.05, 0.02, 0.02)
    assert mean_interval(data) == mean_interval(data)
    const = mean_interval(np.full((3, 20), 0.25))
    assert (const.value, const.low, const.high) == (0.25, 0.25, 0.25)
    e = Estimate(0.1, 0.05, 0.15, 3, 20)
    assert (e.side(0.0), e.side(0.1), e.side(0.2)) == (1, 0, -1)


def test_iqm_is_the_mean_of_the_middle_half() -> None:
    assert iqm(np.arange(1.0, 9.0)) == pytest.approx(4.5)
    scores = np.arange(1.0, 9.0).reshape(2, 4)
    e = mean_interval(scores, statistic="iqm")
    assert e.value == pytest.approx(4.5) and e.low < 4.5 < e.high
    with pytest.raises(ValueError, match="different numbers of episodes"):
        estimate([np.zeros((2, 3)), np.zeros((2, 4))])


def test_bounded_intervals_stay_inside_their_range_and_keep_their_coverage() -> None:
    """Two seeds far apart: the t interval with ~1 dof leaves [0, 1] (the committed ddpg
    row reached −0.096). Inside the range it stops at the bounds, and since the true mean
    lies in the range the intersection covers it whenever the raw interval does."""
    scores = np.array([[0.02] * 20, [0.6] * 20]) + np.linspace(0, 0.01, 20)
    raw = mean_interval(scores)
    bounded = mean_interval(scores, bounds=metric_range("mean_satisfaction"))
    assert raw.low < 0 and raw.high > 1
    assert (bounded.low, bounded.high, bounded.value) == (0.0, 1.0, raw.value)
    counts = np.array([[0.0] * 19 + [3.0]])  # violations: one episode with 3
    assert mean_interval(counts, bounds=metric_range("viol_obstacle")).low == 0.0
    a, b = np.full((2, 5), 0.99), np.array([[0.0] * 5, [0.9] * 5])
    d = paired_difference(a, b, difference_range("mean_satisfaction"))
    assert -1.0 <= d.low <= d.high == 1.0
    rng = np.random.default_rng(3)
    for _ in range(100):
        m = crossed(rng, 2, 20, 0.05, 0.02, 0.02, mu=0.03)
        r, c = mean_interval(m), mean_interval(m, bounds=(0.0, 1.0))
        assert 0.0 <= c.low <= c.high <= 1.0
        assert (r.low <= 0.03 <= r.high) == (c.low <= 0.03 <= c.high)


def test_a_learned_scheme_with_too_few_seeds_prints_no_interval() -> None:
    assert interval_text(0.296, -0.096, 0.688, 2) == "0.296 (too few seeds: 2)"
    assert interval_text(0.531, 0.509, 0.552, 3) == "0.531 [0.509, 0.552]"
    # a controller plays the same policy with every seed: its episode interval is whole
    assert interval_text(0.952, 0.944, 0.96, 1, learns=False) == "0.952 [0.944, 0.960]"
