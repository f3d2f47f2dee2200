"""The paper's claims C1–C10 (docs/model.md §8.9), judged from result files only.

Each rule compares a statistic's 95 % interval (:mod:`uavsim.analysis.stats`) with a fixed
threshold: the claim **holds** when the interval lies on the claimed side, **fails** when
it lies on the other side, and is **inconclusive** when it spans the threshold, or when
the data cannot decide (a learned scheme with fewer than ``MIN_SEEDS`` seeds, a trend
over fewer than ``MIN_POINTS`` points, missing runs). Every rule is fixed here, before
looking at any result, and stated in one sentence (``Claim.rule``) in claims.md.

The per-episode data comes from each run's ``eval/metrics.csv``
(:mod:`uavsim.analysis.episodes`): episode j is the same scenario for every scheme and seed,
so differences between schemes are paired.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from uavsim.analysis.budgets import plateau_rise
from uavsim.analysis.episodes import (
    cells,
    common_episodes,
    default_episodes,
    learned,
    sweep_episodes,
    too_few_seeds,
)
from uavsim.analysis.stats import (
    METHOD,
    MIN_SEEDS,
    Estimate,
    difference_range,
    estimate,
    fitted_change,
    mean_interval,
    metric_range,
    paired_difference,
)
from uavsim.errors import UserError
from uavsim.paper import Metas, beyond_paper, paper_baselines, paper_schemes, recorded_metas
from uavsim.result_files import (
    RunFolder,
    find_training_runs,
    manifest_preset,
    read_curve,
    read_result_json,
)

PAPER_SWEEPS = ("uav-count", "ud-count", "antennas", "power", "obstacle-height", "rect-count")
HOLDS, FAILS, INCONCLUSIVE = "holds", "fails", "inconclusive"
MIN_POINTS = 5  # points of a sweep before a trend is judged
TREND = 0.02  # smallest change of satisfaction over a sweep's range that counts as a trend
SAT = "mean_satisfaction"
SYSTEM, LEARNED, UNDECIDED = "system-level", "learned", "undecided"
BOTH = f"{SYSTEM} + {LEARNED}"  # random meets the rule, and proposed's trend exceeds it
NULL = "random"  # the scheme a learned trend must beat: uniform random actions
BESIDE = ("random", "heuristic-sat")  # judged beside proposed in every trend claim
# C10's "zero violations in evaluation", within evaluation noise: violations per episode of
# each kind (obstacle, boundary, collision) whose interval must lie below it
C10_LIMIT = 0.1
VIOLATIONS = {
    "viol_obstacle": "obstacle",
    "viol_boundary": "boundary",
    "viol_collision": "collision",
}


@dataclass
class Claim:
    cid: str
    text: str
    verdict: str
    evidence: str
    rule: str = ""
    label: str = ""  # of a verdict that holds: SYSTEM, BOTH, LEARNED or UNDECIDED; else ""

    @property
    def shown(self) -> str:
        """The verdict column: "holds (system-level)", "fails", …"""
        return f"{self.verdict} ({self.label})" if self.label else self.verdict


def _verdict(side: int) -> str:
    """+1 (interval on the claimed side of the threshold), −1 (other side), 0 (spans)."""
    return {1: HOLDS, -1: FAILS}.get(side, INCONCLUSIVE)


def _all_of(sides: list[int]) -> int:
    """Every part holds → +1; any part fails → −1; else 0."""
    return -1 if -1 in sides else (1 if sides and all(s == 1 for s in sides) else 0)


def _seeds(df: pd.DataFrame, schemes: tuple[str, ...] | list[str]) -> str:
    """'' if every learned scheme among ``schemes`` has MIN_SEEDS seeds at every point of
    ``df``, else the reason a verdict must be inconclusive."""
    d = df[df["scheme"].isin(schemes)]
    keys = [k for k in ("x",) if k in d.columns]
    n = d.groupby([*keys, "scheme"])["seed"].nunique().groupby("scheme").min()
    few = too_few_seeds(n.items(), learned(d))
    if not few:
        return ""
    return "too few seeds: " + ", ".join(f"{s} {n[s]}" for s in few) + f" (need ≥ {MIN_SEEDS})"


# ---------------------------------------------------------------- C1, C2: training
def _smooth(curve: pd.DataFrame, window: int = 10) -> pd.DataFrame:
    c = curve[["env_steps"]].copy()
    c["sat"] = curve["mean_satisfaction"].rolling(window, min_periods=1).mean()
    return c


def steps_to_converge(curve: pd.DataFrame, frac: float = 0.9) -> tuple[float, float]:
    """First step at which the smoothed curve covers ``frac`` of its rise from the first
    5 % to the last 10 % of training; also returns that rise."""
    c = _smooth(curve)
    n = len(c)
    s0 = c["sat"].iloc[: max(1, n // 20)].mean()
    s1 = c["sat"].iloc[-max(1, n // 10) :].mean()
    rise = s1 - s0
    reached = c["env_steps"][c["sat"] >= s0 + frac * rise]
    return (float(reached.iloc[0]) if len(reached) else float("nan")), float(rise)


def late_instability(curve: pd.DataFrame) -> float:
    """Std of the raw (unsmoothed) curve over the last 30 % of its rows: smoothing a short
    curve (e.g. 15 rows by a window of 10) would flatten the very wobble it measures."""
    sat = curve["mean_satisfaction"]
    return float(sat.iloc[-max(2, int(0.3 * len(sat))) :].std(ddof=0))


def common_budget(curves: Sequence[pd.DataFrame]) -> float:
    """The smallest final budget (last ``env_steps``) among ``curves``."""
    return float(min(c["env_steps"].max() for c in curves))


def cut_at(curve: pd.DataFrame, budget: float) -> pd.DataFrame:
    """The rows of ``curve`` at or before ``budget`` environment steps."""
    return curve[curve["env_steps"] <= budget].reset_index(drop=True)


def _per_seed(values: list[float]) -> np.ndarray:
    """Per-seed values as a (seeds × 1) cell: intervals over seeds only."""
    return np.asarray(values, dtype=float)[:, None]


def c1_convergence(curves: dict[str, list[pd.DataFrame]]) -> Claim:
    rule = (
        "Every curve of proposed, pure-ppo and ddpg is first cut at the smallest final budget "
        "among their runs (equal budgets). Holds if the interval over seeds of (pure-ppo's − "
        "proposed's steps to 90 % of the rise of the smoothed curve) lies above 0 and that of "
        "(ddpg's late-training std − 1.5 × proposed's, the std of the raw, unsmoothed curve "
        "over its last 30 %) lies above 0; fails if either lies below 0; inconclusive "
        f"otherwise, with < {MIN_SEEDS} seeds of a scheme, or if proposed or pure-ppo "
        "rises by < 0.02."
    )
    text = "proposed converges in fewer steps than pure-ppo; ddpg does not converge stably"
    schemes = ("proposed", "pure-ppo", "ddpg")
    if not all(curves.get(s) for s in schemes):
        return Claim("C1", text, INCONCLUSIVE, "needs runs of proposed, pure-ppo and ddpg", rule)
    budget = common_budget([c for s in schemes for c in curves[s]])
    finals = ", ".join(
        f"{s} {'/'.join(f'{c.env_steps.max():,.0f}' for c in curves[s])}" for s in schemes
    )
    cut = {s: [cut_at(c, budget) for c in curves[s]] for s in schemes}
    conv = {s: [steps_to_converge(c) for c in cut[s]] for s in ("proposed", "pure-ppo")}
    rise = {s: float(np.mean([r for _, r in v])) for s, v in conv.items()}
    steps = {s: _per_seed([x for x, _ in v]) for s, v in conv.items()}
    inst = {s: _per_seed([late_instability(c) for c in cut[s]]) for s in ("proposed", "ddpg")}
    plateau = ", ".join(f"{plateau_rise(c):+.3f}" for c in curves["proposed"])
    ev = (
        f"common budget {budget:,.0f} steps (final budgets per seed: {finals}); "
        f"rise proposed {rise['proposed']:+.3f}, pure-ppo {rise['pure-ppo']:+.3f}; "
        f"raw late std ddpg {inst['ddpg'].mean():.4f} vs proposed {inst['proposed'].mean():.4f}"
        f"; proposed's plateau criterion over its full budget (last 20 % − preceding 20 %, "
        f"< 0.01 is a plateau) per seed {plateau}"
    )
    flat = [s for s, r in rise.items() if r < 0.02]
    if flat:
        return Claim("C1", text, INCONCLUSIVE, ev + f" ({flat[0]} barely learns)", rule)
    faster = paired_difference(steps["pure-ppo"], steps["proposed"])
    unstable = estimate([inst["ddpg"], inst["proposed"]], lambda m: m[..., 0] - 1.5 * m[..., 1])
    ev = (
        f"steps to 90 % of the rise, pure-ppo − proposed {faster:+.0f}; late std ddpg − "
        f"1.5 × proposed {unstable:+.4f}; " + ev
    )
    few = too_few_seeds((s, len(curves[s])) for s in schemes)  # trained runs: all learn
    if few:
        return Claim("C1", text, INCONCLUSIVE, ev + f"; too few seeds of {', '.join(few)}", rule)
    side = _all_of([faster.side(0.0), unstable.side(0.0)])
    return Claim("C1", text, _verdict(side), ev, rule)


def c2_seed_consistency(default: pd.DataFrame | None, span: float = 0.05) -> Claim:
    rule = (
        f"On the default scenario, holds if the interval of the largest paired difference "
        f"between two proposed seeds (over the evaluation episodes) lies below {span}; fails "
        f"if it lies above {span}; inconclusive otherwise or with < {MIN_SEEDS} seeds."
    )
    text = "training seeds converge to a similar range"
    d = None if default is None else default[default["scheme"] == "proposed"]
    if d is None or d.empty:
        return Claim("C2", text, INCONCLUSIVE, "no evaluated proposed runs", rule)
    per_seed = cells(common_episodes(d), SAT, ["seed"])
    if len(per_seed) < MIN_SEEDS:
        return Claim("C2", text, INCONCLUSIVE, f"{len(per_seed)} proposed seeds", rule)
    means = {k[0]: m.mean() for k, m in per_seed.items()}
    hi = max(means, key=means.get)
    lo = min(means, key=means.get)
    diff = paired_difference(per_seed[(hi,)], per_seed[(lo,)], difference_range(SAT))
    ev = (
        "mean satisfaction per seed "
        + ", ".join(f"s{s} {v:.3f}" for s, v in means.items())
        + f"; largest difference s{hi} − s{lo} {diff.signed()}"
    )
    return Claim("C2", text, _verdict(-diff.side(span)), ev, rule)


# ------------------------------------------------------------------ sweeps
def _points(df: pd.DataFrame, scheme: str) -> tuple[list[float], list[np.ndarray]]:
    by_x = cells(df[df["scheme"] == scheme], SAT, ["x"])
    return [k[0] for k in by_x], list(by_x.values())


LABELS = (
    f"A verdict that holds is labelled {SYSTEM} when {NULL} (uniform random actions) meets "
    f"the same rule, {LEARNED} when the paired interval of (proposed's − {NULL}'s fitted "
    f"change), signed like the claim, lies above 0, {BOTH} when both are true, else "
    f"{UNDECIDED}."
)


def _trend_rule(what: str, sign: int, beside: str) -> str:
    way = "a rise" if sign > 0 else "a fall"
    return (
        f"Holds if the interval of the change in {what} over the sweep's range (least-"
        f"squares line through the point means) lies beyond {way} of {TREND}; fails if it "
        f"lies short of it; inconclusive otherwise, with < {MIN_POINTS} points or < "
        f"{MIN_SEEDS} seeds of a learned scheme. The same rule is applied to {beside}. " + LABELS
    )


def _signed(e: Estimate, sign: int) -> Estimate:
    """``e`` turned so that the claimed direction is positive."""
    if sign > 0:
        return e
    return Estimate(-e.value, -e.high, -e.low, e.n_seeds, e.n_episodes)


@dataclass
class _Trend:
    """One scheme's fitted change over a sweep (of its satisfaction, or of its gain over
    ``base``) and the verdict of the trend rule on it."""

    xs: list[float]
    cells: list[np.ndarray]
    change: Estimate | None
    verdict: str
    why: str = ""  # why the verdict is inconclusive although the interval decides


def _trend(
    df: pd.DataFrame, scheme: str, sign: int, base: Sequence[str] = (), xs_of: list | None = None
) -> _Trend | None:
    """None if ``scheme`` is not in the sweep; ``df``: common episodes only."""
    if scheme not in set(df["scheme"]):
        return None
    xs, pts = _points(df, scheme)
    if xs_of is not None:  # the points of the claim (those with every baseline)
        keep = [i for i, x in enumerate(xs) if x in xs_of]
        xs, pts = [xs[i] for i in keep], [pts[i] for i in keep]
    if len(xs) < 2:
        return _Trend(xs, pts, None, INCONCLUSIVE, f"{len(xs)} point")
    by = cells(df[df["scheme"].isin(base)], SAT, ["x", "scheme"]) if base else {}
    change = fitted_change(xs, pts, [[by[(x, b)] for b in base] for x in xs] if base else ())
    why = f"{len(xs)} points" if len(xs) < MIN_POINTS else _seeds(df, [scheme, *base])
    verdict = INCONCLUSIVE if why else _verdict(_signed(change, sign).side(TREND))
    return _Trend(xs, pts, change, verdict, why)


def _versus_null(df: pd.DataFrame, main: _Trend) -> Estimate | None:
    """Proposed's fitted change minus ``NULL``'s: the line through the per-point paired
    differences (episodes are shared, so the differences are paired); None without NULL
    at each of proposed's points."""
    if NULL not in set(df["scheme"]) or main.change is None:
        return None
    have = dict(zip(*_points(df, NULL), strict=True))
    if not all(x in have for x in main.xs):
        return None
    return fitted_change(main.xs, main.cells, [[have[x]] for x in main.xs])


def _label(verdict: str, null: _Trend | None, diff: Estimate | None, sign: int) -> str:
    if verdict != HOLDS:
        return ""
    beyond = diff is not None and _signed(diff, sign).side(0.0) == 1
    if null is not None and null.verdict == HOLDS:
        return BOTH if beyond else SYSTEM
    return LEARNED if beyond else UNDECIDED


def _beside(t: _Trend | None, scheme: str) -> str:
    if t is None:
        return f"{scheme} not in the sweep"
    if t.change is None:
        return f"{scheme} {t.verdict} ({t.why})"
    return f"{scheme} {t.change.signed()} {t.verdict}" + (f" ({t.why})" if t.why else "")


def _null_part(diff: Estimate | None) -> str:
    if diff is None:
        return f"proposed − {NULL}: no {NULL} at every point"
    return f"proposed − {NULL} (paired) {diff.signed()}"


def trend_claim(
    cid: str, text: str, df: pd.DataFrame | None, sign: int, per_scheme: bool = False
) -> Claim:
    """Proposed's satisfaction rises (sign +1) or falls (−1) with the swept x; judged
    beside it for BESIDE (or, with ``per_scheme``, for every scheme of the sweep) and
    labelled against NULL (:func:`_label`)."""
    beside = "every scheme of the sweep" if per_scheme else " and ".join(BESIDE)
    rule = _trend_rule("proposed's satisfaction", sign, beside)
    if df is None or "proposed" not in set(df["scheme"]):
        return Claim(cid, text, INCONCLUSIVE, "sweep not run for proposed", rule)
    df = common_episodes(df)
    main = _trend(df, "proposed", sign)
    assert main is not None
    means = ", ".join(f"{x:g}: {m.mean():.3f}" for x, m in zip(main.xs, main.cells, strict=True))
    if main.change is None:
        return Claim(cid, text, INCONCLUSIVE, f"proposed at {means} only", rule)
    change = main.change
    ev = (
        f"proposed ({means}): fitted change {change.signed()} over x = "
        f"{min(main.xs):g}…{max(main.xs):g} (n = {change.n_seeds} "
        f"seed{'s' * (change.n_seeds != 1)})"
    )
    if main.why:
        ev += f"; {main.why}"
    trends = {s: _trend(df, s, sign) for s in sorted(set(df["scheme"]) - {"proposed"})}
    diff = _versus_null(df, main)
    shown = list(trends) if per_scheme else list(BESIDE)
    ev += "; " + ", ".join(_beside(trends.get(s), s) for s in shown)
    ev += "; " + _null_part(diff)
    if not per_scheme:
        others = [
            f"{s} {t.change.value:+.3f}"
            for s, t in trends.items()
            if s not in BESIDE and t is not None and t.change is not None
        ]
        if others:
            ev += "; others: " + ", ".join(others)
    label = _label(main.verdict, trends.get(NULL), diff, sign)
    return Claim(cid, text, main.verdict, ev, rule, label)


def c4_small_k(df: pd.DataFrame | None, level: float = 0.8, metas: Metas | None = None) -> Claim:
    rule = (
        f"At the smallest K, holds if the interval of every paper scheme (proposed and its "
        f"four baselines) lies above {level}; fails if one lies below {level}; inconclusive "
        f"otherwise. A learned scheme with < {MIN_SEEDS} seeds counts toward neither "
        "verdict (while one is among them, the claim cannot hold)."
    )
    text = "at small K all schemes are near-optimal"
    if df is None:
        return Claim("C4", text, INCONCLUSIVE, "ud-count sweep not run", rule)
    k_min = df["x"].min()
    d = common_episodes(
        df[(df["x"] == k_min) & df["scheme"].isin(paper_schemes(df["scheme"], metas))]
    )
    sides, parts = [], []
    for (scheme,), m in cells(d, SAT, ["scheme"]).items():
        e = mean_interval(m, bounds=metric_range(SAT))
        counted = not too_few_seeds([(scheme, e.n_seeds)], learned(d))
        side = e.side(level)
        sides.append(side if counted else 0)
        parts.append(f"{scheme} {e} (n={e.n_seeds}{'' if counted else ', too few seeds'})")
    ev = f"K={k_min:g}: " + "; ".join(parts)
    return Claim("C4", text, _verdict(_all_of(sides) if sides else 0), ev, rule)


C6_BESIDE = ("random", "heuristic")  # their gain over the same baselines, beside proposed's


def c6_power_gain(df: pd.DataFrame | None, metas: Metas | None = None) -> Claim:
    rule = _trend_rule(
        "proposed's gain over the mean of the paper baselines",
        +1,
        "the gain of " + " and of ".join(C6_BESIDE) + " over the same baselines",
    )
    text = "the proposed scheme's gain over the baselines grows with P_max"
    if df is None or "proposed" not in set(df["scheme"]):
        return Claim("C6", text, INCONCLUSIVE, "power sweep not run for proposed", rule)
    df = common_episodes(df)
    xs, _ = _points(df, "proposed")
    have = set(df[["x", "scheme"]].itertuples(index=False, name=None))
    base = [b for b in paper_baselines(df["scheme"], metas) if all((x, b) in have for x in xs)]
    if not base:
        return Claim("C6", text, INCONCLUSIVE, "no paper baseline at every power", rule)
    by = cells(df, SAT, ["x", "scheme"])
    gains = [by[(x, "proposed")].mean() - np.mean([by[(x, b)].mean() for b in base]) for x in xs]
    main = _trend(df, "proposed", +1, base)
    assert main is not None and main.change is not None
    ev = (
        "gain vs mean of "
        + "/".join(base)
        + ": "
        + ", ".join(f"{x:g} dBm {g:+.3f}" for x, g in zip(xs, gains, strict=True))
        + f"; fitted change {main.change.signed()}"
    )
    if main.why:
        ev += f"; {main.why}"
    gain_of = {s: _trend(df, s, +1, base, xs_of=xs) for s in C6_BESIDE}
    ev += "".join("; " + _beside(gain_of[s], f"{s}'s gain") for s in C6_BESIDE)
    null = gain_of[NULL]
    # proposed's gain − random's gain over the same baselines = proposed − random
    diff = _versus_null(df, main) if null is not None and null.xs == xs else None
    ev += "; " + _null_part(diff)
    return Claim("C6", text, main.verdict, ev, rule, _label(main.verdict, null, diff, +1))


def c9_dominance(
    sweeps: dict[str, pd.DataFrame], default: pd.DataFrame | None, metas: Metas | None = None
) -> Claim:
    rule = (
        "Over the unique (point, baseline) pairs of the six paper sweeps and the default "
        "scenario (runs of identical configs counted once), holds if the interval of the "
        "paired difference proposed − baseline lies above 0 at every pair; fails if it lies "
        f"below 0 at a pair (a learned scheme counts with ≥ {MIN_SEEDS} seeds); inconclusive "
        "otherwise."
    )
    text = "proposed ≥ every baseline at every sweep point"
    points = [(f"{n} x={x:g}", g) for n, df in sweeps.items() for x, g in df.groupby("x")]
    if default is not None and not default.empty:
        points.append(("default scenario", default))
    seen: set[tuple] = set()
    better, worse, open_, dup = [], [], [], 0
    for where, g in points:
        g = common_episodes(g)
        if "proposed" not in set(g["scheme"]):
            continue
        for b in paper_baselines(g["scheme"], metas):
            key = tuple(sorted(set(g[g["scheme"].isin(("proposed", b))]["config_hash"])))
            if (key, b) in seen:
                dup += 1
                continue
            seen.add((key, b))
            by = cells(g[g["scheme"].isin(("proposed", b))], SAT, ["scheme"])
            d = paired_difference(by[("proposed",)], by[(b,)], difference_range(SAT))
            seeds = [("proposed", by[("proposed",)].shape[0]), (b, by[(b,)].shape[0])]
            few = too_few_seeds(seeds, learned(g))
            side = d.side(0.0)
            item = f"{where} vs {b} {d.signed()}"
            if side == -1 and not few:
                worse.append(item)
            elif side == 1 and not few:
                better.append(item)
            else:
                open_.append(item + (" (too few seeds)" if few else ""))
    total = len(better) + len(worse) + len(open_)
    if total == 0:
        return Claim("C9", text, INCONCLUSIVE, "no point with proposed and a baseline", rule)
    ev = (
        f"of {total} unique (point, baseline) pairs ({dup} repeated runs left out), proposed "
        f"is better at {len(better)}, worse at {len(worse)}, undecided at {len(open_)}"
    )
    if worse:
        ev += "; worse: " + "; ".join(worse[:6]) + (" …" if len(worse) > 6 else "")
    elif open_:
        ev += "; undecided, e.g. " + "; ".join(open_[:3])
    if default is not None and not default.empty:
        g = common_episodes(default)
        by = cells(g, SAT, ["scheme"])
        beyond = beyond_paper((s for (s,) in by), metas) if ("proposed",) in by else []
        if beyond:
            gain = {
                s: paired_difference(by[(s,)], by[("proposed",)], difference_range(SAT))
                for s in beyond
            }
            ev += "; default scenario, beyond the paper: " + ", ".join(
                f"{s} − proposed {gain[s].signed()}" for s in beyond
            )
    side = -1 if worse else (1 if len(better) == total else 0)
    return Claim("C9", text, _verdict(side), ev, rule)


def c10_obstacles(
    default: pd.DataFrame | None,
    limit: float = C10_LIMIT,
    trained: frozenset[str] = frozenset(),
    metas: Metas | None = None,
) -> Claim:
    """C10 for ``proposed``; the evidence also lists every scheme of ``trained`` (schemes
    with a training curve) beyond the paper."""
    rule = (
        "On the default scenario, over every evaluation episode: holds if the upper end of "
        "the interval of proposed's violations per episode lies below "
        f"{limit:g} (the spec's zero violations, within evaluation noise) for each of "
        "obstacle, boundary (avoiding obstacles includes staying in the box) and collision "
        "violations, and that of its approach ratio (UD-holding obstacles' distance to the "
        "nearest UAV, mean of the last half / first slot) lies below 1; fails if any "
        f"violations' interval lies entirely above {limit:g} or the ratio's above 1; "
        f"inconclusive otherwise or with < {MIN_SEEDS} seeds."
    )
    text = "trained UAVs avoid obstacles and approach obstacles that hold UDs"
    if default is None or "proposed" not in set(default["scheme"]):
        return Claim("C10", text, INCONCLUSIVE, "no evaluated proposed run", rule)

    def evidence(scheme: str) -> tuple[list[int], str]:
        d = common_episodes(default[default["scheme"] == scheme])
        sides, parts, n_seeds = [], [], int(d["seed"].nunique())
        for col, name in VIOLATIONS.items():
            if col not in d.columns:
                parts.append(f"{name} not in eval/metrics.csv")
                sides.append(0)
                continue
            viol = mean_interval(cells(d, col, ["scheme"])[(scheme,)], bounds=metric_range(col))
            n_seeds = viol.n_seeds
            parts.append(f"{name} {viol:.2f}")
            sides.append(-viol.side(limit))
        ev = f"{scheme} ({n_seeds} seeds): violations per episode " + ", ".join(parts)
        if "approach_ratio" in d.columns:
            ratio = mean_interval(
                cells(d, "approach_ratio", ["scheme"])[(scheme,)],
                bounds=metric_range("approach_ratio"),
            )
            ev += f"; approach ratio {ratio:.2f}"
            sides.append(-ratio.side(1.0))
        else:
            ev += "; no approach_ratio in eval/metrics.csv (rerun the evaluation)"
            sides.append(0)
        return sides, ev

    sides, ev = evidence("proposed")
    for other in beyond_paper(set(default["scheme"]) & trained, metas):
        ev += "; beyond the paper, " + evidence(other)[1]
    side = _all_of(sides)
    if why := _seeds(default, ["proposed"]):
        return Claim("C10", text, INCONCLUSIVE if side != -1 else FAILS, ev + f"; {why}", rule)
    return Claim("C10", text, _verdict(side), ev, rule)


# ------------------------------------------------------------------ all
def judge_all(results: Path) -> list[Claim]:
    """Every claim from ``results`` (runs/ and sweeps/*.csv with their run folders); a
    UserError if it holds none of them."""
    curves: dict[str, list[pd.DataFrame]] = {}
    runs_root = results / "runs"
    if runs_root.is_dir():
        for r in find_training_runs(runs_root):
            curves.setdefault(r.scheme, []).append(read_curve(r))
    default = default_episodes(runs_root)
    default = None if default.empty else default
    sweeps = {}
    for name in PAPER_SWEEPS:
        p = results / "sweeps" / f"{name}.csv"
        if p.is_file():
            df = sweep_episodes(p)
            if not df.empty:
                sweeps[name] = df
    metas = recorded_metas(results)  # the schemes' roles, from their manifests
    if not curves and default is None and not sweeps:
        raise UserError(
            f"no results in {results} (no trained or evaluated run in runs/, no sweep CSV "
            f"of the paper's in sweeps/); run `uavsim reproduce --results {results}` first"
        )
    return [
        c1_convergence(curves),
        c2_seed_consistency(default),
        trend_claim("C3", "satisfaction rises with N", sweeps.get("uav-count"), +1),
        c4_small_k(sweeps.get("ud-count"), metas=metas),
        trend_claim("C5", "satisfaction rises with N_r", sweeps.get("antennas"), +1),
        c6_power_gain(sweeps.get("power"), metas),
        trend_claim(
            "C7",
            "satisfaction falls with H_obs",
            sweeps.get("obstacle-height"),
            -1,
            per_scheme=True,
        ),
        trend_claim("C8", "satisfaction falls with J", sweeps.get("rect-count"), -1),
        c9_dominance(sweeps, default, metas),
        c10_obstacles(default, trained=frozenset(curves), metas=metas),
    ]


def results_presets(results: Path) -> list[str | None]:
    """The presets that the run folders of ``results`` (in runs/ and sweeps/) were made
    with, each once, by name (None, no preset named, last)."""
    found = {
        manifest_preset(read_result_json(m, "retrain that run or restore the file"))
        for part in ("runs", "sweeps")
        for m in (Path(results) / part).rglob(RunFolder.MANIFEST)
    }
    return sorted(found, key=lambda p: (p is None, p or ""))


def preset_label(presets: Sequence[str | None]) -> str:
    """``quick preset``, ``no preset``, or ``mixed presets: quick, smoke``."""
    if len(presets) == 1:
        return f"{presets[0]} preset" if presets[0] else "no preset"
    return "mixed presets: " + ", ".join(p or "none" for p in presets)


def claims_csv(claims: list[Claim]) -> str:
    """claims.csv: each claim's id, statement, verdict and label, one row per claim, for
    pages that quote a verdict (``{{ cell claims.csv claim=C3 col=shown fmt=s }}``)."""
    rows = [(c.cid, c.text, c.verdict, c.label, c.shown) for c in claims]
    table = pd.DataFrame(rows, columns=["claim", "statement", "verdict", "label", "shown"])
    return table.to_csv(index=False)


def claims_markdown(claims: list[Claim], presets: str | Sequence[str | None]) -> str:
    """claims.md; ``presets``: those the judged files came from (:func:`results_presets`)."""
    presets = [presets] if isinstance(presets, str) else list(presets)
    single = presets[0] if len(presets) == 1 else None
    made_by = "`uavsim claims`"
    if single:
        made_by = f"`uavsim reproduce --preset {single}` (or {made_by})"
    lines = [
        f"# The paper's claims, tested ({preset_label(presets)})",
        "",
        f"Generated by {made_by} from the "
        "result files in this folder; rules in `uavsim/analysis/claims.py`. Numbers are "
        "means over seeds and evaluation episodes with their 95 % interval in brackets: "
        f"{METHOD}. A claim *holds* or *fails* when the interval lies on one side of its "
        "rule's threshold and is *inconclusive* when it spans it, or when the data cannot "
        f"decide (fewer than {MIN_SEEDS} seeds of a learned scheme, a trend over fewer than "
        f"{MIN_POINTS} points). A trend that holds for proposed is labelled *{SYSTEM}* when "
        f"`{NULL}` (uniform random actions) meets the same rule, so the simulator's "
        f"mechanics alone give it, *{LEARNED}* when proposed's fitted change exceeds "
        f"`{NULL}`'s by a paired interval above 0, *{BOTH}* when both are true (the "
        f"mechanics give the trend and learning steepens it), and *{UNDECIDED}* otherwise.",
        "",
        "| claim | verdict | numbers [95 % interval] | rule |",
        "|---|---|---|---|",
    ]
    for c in claims:
        lines.append(f"| **{c.cid}** {c.text} | {c.shown} | {c.evidence} | {c.rule} |")
    return "\n".join(lines) + "\n"
