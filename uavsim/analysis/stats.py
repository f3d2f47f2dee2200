"""Seed-level statistics of evaluation results: means, paired differences and fitted trends,
each with a 95 % interval.

The data of one scheme at one point (a *cell*) is a score matrix of shape (seeds ×
episodes): row s is the policy trained with seed s, column j is evaluation episode j,
which every scheme, seed and point plays with the same seed (common random numbers,
:mod:`uavsim.runner.evaluation`).

Intervals (:data:`METHOD`) are Student-t intervals whose variance comes from a **two-way
bootstrap over training seeds and evaluation episodes**, the two parts resampled
separately: the seed part redraws whole seeds (one trained policy plays every episode),
each cell on its own; the episode part redraws one set of episode columns shared by every
cell of the comparison, so paired differences stay paired. Each part's bootstrap variance
is n−1 corrected, and the t quantile takes Welch–Satterthwaite degrees of freedom, so a
part estimated from 3 seeds carries the t tails of 2 degrees of freedom.

Why not a plain percentile bootstrap: with 3 seeds its seed part cannot reach beyond the
range of the seed means, and on normal data whose seed spread dominates it covered the
mean in 74 % of repetitions (this interval: 92 %; ``tests/test_stats.py``). rliable's
stratified bootstrap redraws the runs of each task independently; here it would treat
one policy's episodes as independent runs and hide the seed spread. ``scipy.stats.
bootstrap`` resamples one level only. The generator is seeded (:data:`BOOT_SEED`), so
the same result files give byte-identical intervals.

Bounded quantities keep their intervals inside their range: the interval of a mean is
intersected with the range of its metric (:data:`METRIC_RANGE`; satisfaction in [0, 1],
counts ≥ 0), and that of a paired difference with the range of a difference. The true
value lies in that range, so the intersection covers it whenever the interval does: the
coverage is kept.

A learned scheme with fewer than :data:`MIN_SEEDS` seeds has no seed part worth the name
(one seed: none; two: a t interval with one degree of freedom): the tables print "too few
seeds" in place of its interval (:func:`interval_text`) and the claim rules call such
comparisons inconclusive (:mod:`uavsim.analysis.claims`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd
from scipy import stats

N_BOOT = 2000
BOOT_SEED = 0
LEVEL = 0.95
MIN_SEEDS = 3  # seeds of a learned scheme before its interval covers the seed spread
METHOD = (
    "Student-t interval with a two-way bootstrap variance (seeds and evaluation episodes "
    f"resampled separately, {N_BOOT} resamples each, seed {BOOT_SEED}; episodes shared "
    "across schemes; Welch–Satterthwaite degrees of freedom)"
)


INF = float("inf")
# the range of each per-episode metric of metrics.csv (a metric not named: unbounded)
METRIC_RANGE: dict[str, tuple[float, float]] = {
    **{m: (0.0, 1.0) for m in ("mean_satisfaction", "sat_low", "sat_medium", "sat_high")},
    "served_fraction": (0.0, 1.0),
    **{m: (0.0, INF) for m in ("viol_boundary", "viol_obstacle", "viol_collision")},
    "violations": (0.0, INF),
    "uav_failures": (0.0, INF),
    "energy_used_j": (0.0, INF),
    "approach_ratio": (0.0, INF),
}


def metric_range(metric: str) -> tuple[float, float]:
    """The range of a per-episode metric, hence of its mean."""
    return METRIC_RANGE.get(metric, (-INF, INF))


def difference_range(metric: str) -> tuple[float, float]:
    """The range of a difference of two means of ``metric``: satisfaction in [−1, 1]."""
    lo, hi = metric_range(metric)
    return (lo - hi, hi - lo)


@dataclass(frozen=True)
class Estimate:
    """A statistic, its 95 % interval and the smallest number of seeds behind it."""

    value: float
    low: float
    high: float
    n_seeds: int
    n_episodes: int

    def side(self, threshold: float) -> int:
        """+1 if the interval lies above ``threshold``, −1 if below, 0 if it spans it."""
        if self.low > threshold:
            return 1
        if self.high < threshold:
            return -1
        return 0

    def __format__(self, spec: str) -> str:
        """``f"{e:+.3f}"`` → "+0.123 [+0.100, +0.146]" (default spec .3f)."""
        spec = spec or ".3f"
        return f"{self.value:{spec}} [{self.low:{spec}}, {self.high:{spec}}]"

    def __str__(self) -> str:
        return format(self)

    def signed(self) -> str:
        return format(self, "+.3f")

    def within(self, bounds: tuple[float, float]) -> Estimate:
        """The interval intersected with ``bounds`` (the range of the statistic)."""
        lo, hi = bounds
        return replace(self, low=min(max(self.low, lo), hi), high=max(min(self.high, hi), lo))


def interval_text(
    value: float, low: float, high: float, n_seeds: int, learns: bool = True, spec: str = ".3f"
) -> str:
    """ "0.531 [0.509, 0.552]", or "0.296 (too few seeds: 2)" for a learned scheme with
    fewer than MIN_SEEDS seeds (its interval would not cover the seed spread)."""
    if learns and n_seeds < MIN_SEEDS:
        return f"{value:{spec}} (too few seeds: {n_seeds})"
    return f"{value:{spec}} [{low:{spec}}, {high:{spec}}]"


def iqm(scores: np.ndarray, axis: int | tuple[int, ...] | None = None) -> np.ndarray:
    """Interquartile mean (the mean of the middle 50 %) over ``axis`` (rliable's IQM)."""
    x = np.asarray(scores)
    if axis is None:
        return stats.trim_mean(x.ravel(), 0.25)
    axes = (axis,) if isinstance(axis, int) else tuple(a % x.ndim for a in axis)
    rest = [a for a in range(x.ndim) if a not in axes]
    flat = np.transpose(x, [*rest, *axes]).reshape(*[x.shape[a] for a in rest], -1)
    return stats.trim_mean(flat, 0.25, axis=-1)


STATISTICS: dict[str, Callable[..., np.ndarray]] = {"mean": np.nanmean, "iqm": iqm}


def bootstrap(
    cells: Sequence[np.ndarray],
    statistic: str = "mean",
    n_boot: int = N_BOOT,
    seed: int = BOOT_SEED,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Each cell's statistic (C,), its seed-part replicates (n_boot, C: that cell's seeds
    redrawn, its episodes kept) and the episode-part replicates (n_boot, C: one draw of
    episodes shared by every cell, seeds kept).

    Every cell is a (seeds × episodes) matrix over the same episodes (same columns); the
    number of seeds may differ."""
    mats = [np.atleast_2d(np.asarray(c, dtype=float)) for c in cells]
    if not mats:
        raise ValueError("no cells to bootstrap")
    n_ep = {m.shape[1] for m in mats}
    if len(n_ep) != 1:
        raise ValueError(f"cells over different numbers of episodes: {sorted(n_ep)}")
    (E,) = n_ep
    f = STATISTICS[statistic]
    rng = np.random.default_rng(seed)
    ep = rng.integers(0, E, size=(n_boot, E))
    point = np.array([f(m) for m in mats])
    seed_reps = np.empty((n_boot, len(mats)))
    ep_reps = np.empty((n_boot, len(mats)))
    for c, m in enumerate(mats):
        rows = rng.integers(0, m.shape[0], size=(n_boot, m.shape[0]))
        seed_reps[:, c] = f(m[rows], axis=(1, 2))
        ep_reps[:, c] = f(m[:, ep].transpose(1, 0, 2), axis=(1, 2))
    return point, seed_reps, ep_reps


def estimate(
    cells: Sequence[np.ndarray],
    combine: Callable[[np.ndarray], np.ndarray] = lambda m: m[..., 0],
    statistic: str = "mean",
    bounds: tuple[float, float] = (-INF, INF),
) -> Estimate:
    """``combine`` (cell statistics (..., C) → (...)) with its 95 % interval (METHOD),
    intersected with ``bounds``, the range of the statistic."""
    mats = [np.atleast_2d(np.asarray(c, dtype=float)) for c in cells]
    point, seed_reps, ep_reps = bootstrap(mats, statistic)
    value = float(combine(point))
    E = mats[0].shape[1]
    parts: list[tuple[float, int]] = []  # (variance, degrees of freedom) of each part
    for c, m in enumerate(mats):
        S = m.shape[0]
        if S > 1:
            varied = np.tile(point, (len(seed_reps), 1))
            varied[:, c] = seed_reps[:, c]
            parts.append((float(np.var(combine(varied), ddof=1)) * S / (S - 1), S - 1))
    if E > 1:
        parts.append((float(np.var(combine(ep_reps), ddof=1)) * E / (E - 1), E - 1))
    var = sum(v for v, _ in parts)
    if var > 0:
        dof = var**2 / sum(v**2 / d for v, d in parts)
        half = float(stats.t.ppf(0.5 + LEVEL / 2, dof)) * np.sqrt(var)
    else:
        half = 0.0
    n_seeds = min(m.shape[0] for m in mats)
    return Estimate(value, value - half, value + half, n_seeds, E).within(bounds)


def mean_interval(
    scores: np.ndarray, statistic: str = "mean", bounds: tuple[float, float] = (-INF, INF)
) -> Estimate:
    """The mean (or IQM) over seeds and episodes of one cell, with its interval inside
    ``bounds`` (e.g. ``metric_range("mean_satisfaction")``)."""
    return estimate([scores], statistic=statistic, bounds=bounds)


def paired_difference(
    a: np.ndarray, b: np.ndarray, bounds: tuple[float, float] = (-INF, INF)
) -> Estimate:
    """mean(a) − mean(b) over the same evaluation episodes, with its interval inside
    ``bounds`` (e.g. ``difference_range("mean_satisfaction")``)."""
    return estimate([a, b], lambda m: m[..., 0] - m[..., 1], bounds=bounds)


def slope(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Least-squares slope of y (..., P) against x (P,); NaN when x has a single value (a
    sweep with one finished point)."""
    xc = np.asarray(x, dtype=float) - np.mean(x)
    with np.errstate(invalid="ignore", divide="ignore"):
        return (y - y.mean(-1, keepdims=True)) @ xc / (xc @ xc)


def fitted_change(
    x: Sequence[float],
    cells: Sequence[np.ndarray],
    baselines: Sequence[Sequence[np.ndarray]] = (),
) -> Estimate:
    """The least-squares line's change from the first to the last x, (x_max − x_min) ×
    slope, of the cells' means (one cell per x). With ``baselines`` (per x, a list of
    cells) the line is fitted to mean − (mean of the baselines' means) instead: a gain."""
    x = np.asarray(x, dtype=float)
    P = len(x)
    nb = [len(b) for b in baselines] if baselines else [0] * P
    if baselines and len(set(nb)) != 1:
        raise ValueError("every point needs the same baselines")
    k = nb[0]
    flat = [*cells, *(c for b in baselines for c in b)]

    def combine(m: np.ndarray) -> np.ndarray:
        y = m[..., :P]
        if k:
            base = m[..., P:].reshape(*m.shape[:-1], P, k).mean(-1)
            y = y - base
        return slope(x, y) * (x.max() - x.min())

    return estimate(flat, combine)


def score_matrix(df: pd.DataFrame, metric: str) -> np.ndarray:
    """(seeds × episodes) matrix of ``metric`` from a long table with columns seed,
    episode and ``metric`` (one scheme at one point)."""
    wide = df.pivot(index="seed", columns="episode", values=metric)
    return wide.sort_index().sort_index(axis=1).to_numpy(dtype=float)
