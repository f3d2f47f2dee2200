"""Learning curves of the PPO training studies (issue 9's defaults, the discount) from runs.

    uavsim sweep experiments/studies/STUDY.yaml --preset quick --results results/benchmarks
    python studies/learning_curves.py --study STUDY [--results results/benchmarks] [--out DIR]

STUDY is ``rollout-shape`` (8 envs × 256 steps against 64 × 32), ``ppo-epochs`` (10, 5,
3, 2 and 1 epochs per update), ``ppo-epochs-plateau``, ``ppo-epochs-4m``,
``ppo-epochs-8m``, ``ppo-epochs-16m`` (3 epochs to 2, 4, 8 or 16 M steps) or
``ppo-gamma`` (the discount γ at 3 epochs; its paired table adds the first failure
slot), ``energy-shaping`` (the weight of the potential-based energy shaping at 3
epochs; its paired table adds the first failure slot too), ``cruise-actions`` (the
acceleration action against cruise commands about the energy-optimal speed, at 3 epochs;
with the first failure slot as well), ``shared-sat-cruise`` (shared-sat's velocity
command against the cruise at V*), ``shared-sat-cruise-1m`` (the latter to 1 M steps),
``residual-epochs`` and
``shared-sat-epochs`` (10 against 3 epochs for those schemes), or ``baselines-epochs``
(the same for proposed-sat, proposed-shared and pure-ppo: its tables have a scheme
column, one block per scheme); the other studies train ``proposed``. Writes
``STUDY_curves.csv`` (every run's curve.csv with its point and seed),
``STUDY_summary.csv`` (per point, the last 20 % of the budget over seeds, and the
wall-clock time), ``STUDY_paired.csv`` (studies of several points: per point, the final
evaluation's satisfaction, UAV failures and boundary violations against the study's
reference point, paired over the same seeds' evaluation episodes, with the 95 % interval
of ``uavsim.analysis.stats``) and ``STUDY.png`` (episode satisfaction against env steps and
against wall-clock time, mean over seeds and the seeds' range, trailing 20 K-step
average), with ``-`` as ``_`` in the names, into ``--out`` (default: the results folder).
Nothing is trained here.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

REPO = Path(__file__).resolve().parents[1]
WINDOW = 20_000  # env steps of the trailing moving average (shapes log at other rates)
# per study: the column its x is, the legend label of each point (the first is the
# reference of the paired table), the figure's title
STUDIES: dict[str, tuple[str, dict[int, str], str]] = {
    "rollout-shape": (
        "n_envs",
        {8: "old: 8 envs × 256 steps", 64: "new: 64 envs × 32 steps"},
        "rollout shape at the same budget",
    ),
    "ppo-epochs": (
        "n_epochs",
        {10: "10 epochs (default)", 5: "5 epochs", 3: "3 epochs", 2: "2 epochs", 1: "1 epoch"},
        "epochs per update at the same budget",
    ),
    "ppo-epochs-plateau": (
        "n_epochs",
        {3: "3 epochs, to 2 M steps"},
        "3 epochs per update, to 2 M steps",
    ),
    "ppo-epochs-4m": (
        "n_epochs",
        {3: "3 epochs, to 4 M steps"},
        "3 epochs per update, to 4 M steps",
    ),
    "ppo-epochs-8m": (
        "n_epochs",
        {3: "3 epochs, to 8 M steps"},
        "3 epochs per update, to 8 M steps",
    ),
    "ppo-epochs-16m": (
        "n_epochs",
        {3: "3 epochs, to 16 M steps"},
        "3 epochs per update, to 16 M steps",
    ),
    "ppo-gamma": (
        "gamma",
        {0.99: "γ 0.99 (SPEC)", 0.995: "γ 0.995", 0.999: "γ 0.999"},
        "discount γ at 3 epochs per update",
    ),
    "energy-shaping": (
        "energy_shaping",
        {0: "no energy shaping", 5: "energy shaping w = 5", 20: "energy shaping w = 20"},
        "potential-based energy shaping at 3 epochs per update",
    ),
    "cruise-actions": (
        "motion_mode",
        {0: "acceleration (SPEC)", 1: "cruise, speed V* ± 50 %", 2: "cruise at V*"},
        "the motion action at 3 epochs per update",
    ),
    "shared-sat-cruise": (
        "motion_mode",
        {0: "velocity command (shared-sat)", 2: "cruise at V*"},
        "shared-sat's motion action",
    ),
    "shared-sat-cruise-1m": (
        "motion_mode",
        {2: "cruise at V*, to 1 M steps"},
        "shared-sat with the cruise at V*, to 1 M steps",
    ),
    **dict.fromkeys(
        ("residual-epochs", "shared-sat-epochs", "baselines-epochs"),
        (
            "n_epochs",
            {10: "10 epochs (default)", 3: "3 epochs"},
            "epochs per update at the same budget",
        ),
    ),
}
# metrics paired beyond satisfaction, failures and boundary violations, per study
EXTRA_METRICS: dict[str, tuple[str, ...]] = {
    "ppo-gamma": ("first_failure_slot",),
    "energy-shaping": ("first_failure_slot",),
    "cruise-actions": ("first_failure_slot",),
    "shared-sat-cruise": ("first_failure_slot",),
}


def collect(results: Path, sweep: pd.DataFrame, study: str) -> pd.DataFrame:
    """Every run's curve.csv of the sweep table ``sweep`` (its CSV, read once by main)."""
    column = STUDIES[study][0]
    parts = []
    for row in sweep.itertuples():
        run = (results / "sweeps" / row.run_dir).resolve()
        curve = pd.read_csv(run / "curve.csv")
        curve.insert(0, "seed", int(row.seed))
        curve.insert(0, column, row.x)  # as the sweep CSV has it (int or float)
        if sweep["scheme"].nunique() > 1:  # a study of several schemes: per scheme
            curve.insert(0, "scheme", row.scheme)
        parts.append(curve)
    return pd.concat(parts, ignore_index=True)


def summary(curves: pd.DataFrame, column: str) -> pd.DataFrame:
    """Per point: the last 20 % of the budget, mean over seeds (and their min, max); per
    scheme and point when the curves have a scheme column."""
    if "scheme" in curves:
        return _per_scheme(curves, lambda g: summary(g, column))
    out = []
    for n, g in curves.groupby(column, sort=False):
        last = g[g.env_steps > 0.8 * g.env_steps.max()]
        per_seed = last.groupby("seed")["mean_satisfaction"].mean()
        wall = g.groupby("seed")["wall_time_s"].max()
        out.append(
            {
                column: n,
                "late_satisfaction": per_seed.mean(),
                "late_min": per_seed.min(),
                "late_max": per_seed.max(),
                "wall_time_s": wall.mean(),
                "seeds": len(per_seed),
            }
        )
    return pd.DataFrame(out)


def paired(results: Path, study: str) -> pd.DataFrame:
    """Per point, its final evaluation minus the reference point's, paired over the same
    evaluation episodes of the same training seeds (the policies differ; the episodes,
    seeded alike, do not)."""
    from uavsim.analysis.episodes import sweep_episodes

    evals = sweep_episodes(results / "sweeps" / f"{study}.csv")
    if evals["scheme"].nunique() > 1:
        return _per_scheme(evals, lambda g: _paired(g, study))
    return _paired(evals, study)


def _per_scheme(df: pd.DataFrame, table) -> pd.DataFrame:
    """``table`` of each scheme's rows (without the scheme column), stacked, scheme first."""
    parts = [
        table(g.drop(columns="scheme")).assign(scheme=name)
        for name, g in df.groupby("scheme", sort=False)
    ]
    out = pd.concat(parts, ignore_index=True)
    return out[["scheme", *[c for c in out.columns if c != "scheme"]]]


def _paired(evals: pd.DataFrame, study: str) -> pd.DataFrame:
    from uavsim.analysis.stats import paired_difference, score_matrix

    column, labels, _ = STUDIES[study]
    ref = next(iter(labels))
    others = [x for x in labels if x != ref and x in set(evals.x)]
    out = []
    for metric in (
        "mean_satisfaction",
        "uav_failures",
        "viol_boundary",
        *EXTRA_METRICS.get(study, ()),
    ):
        base = score_matrix(evals[evals.x == ref], metric)
        for x in others:
            scores = score_matrix(evals[evals.x == x], metric)
            if np.isnan(scores).all() or np.isnan(base).all():
                continue  # undefined on one side (a first failure slot where none fails)
            d = paired_difference(scores, base)
            out.append(
                {
                    column: x,
                    "reference": ref,
                    "metric": metric,
                    "difference": d.value,
                    "ci_low": d.low,
                    "ci_high": d.high,
                    "seeds": d.n_seeds,
                    "episodes": d.n_episodes,
                }
            )
    return pd.DataFrame(out)


def draw(curves: pd.DataFrame, study: str, scheme: str, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    column, labels, title = STUDIES[study]
    scale, unit = (1e6, "10⁶") if curves["env_steps"].max() > 1.5e6 else (1e3, "10³")
    fig, axes = plt.subplots(1, 2, figsize=(9.5, 3.6), sharey=True)
    keys = ["scheme", column] if "scheme" in curves else [column]
    for key, g in curves.groupby(keys, sort=False):
        *which, n = key  # which: [the scheme] in a study of several
        label = ", ".join([*which, labels.get(n, f"{column} {n}")])
        smooth = []
        for _, s in g.groupby("seed"):
            s = s.sort_values("env_steps")
            x, y = s["env_steps"].to_numpy(), s["mean_satisfaction"].to_numpy()
            y = np.array([y[(x > xi - WINDOW) & (x <= xi)].mean() for xi in x])
            smooth.append((x, s["wall_time_s"].to_numpy(), y))
        grid = np.linspace(0, min(x[-1] for x, _, _ in smooth), 200)
        ys = np.array([np.interp(grid, x, y) for x, _, y in smooth])
        walls = np.array([np.interp(grid, x, w) for x, w, _ in smooth]).mean(0)
        for ax, xs in ((axes[0], grid / scale), (axes[1], walls / 60)):
            line = ax.plot(xs, ys.mean(0), label=f"{label} ({len(smooth)} seeds)")[0]
            ax.fill_between(xs, ys.min(0), ys.max(0), color=line.get_color(), alpha=0.2)
    axes[0].set_xlabel(f"env steps (×{unit})")
    axes[1].set_xlabel("wall-clock minutes (one worker of two)")
    axes[0].set_ylabel("episode mean satisfaction")
    axes[0].legend(fontsize=8, loc="center right" if "scheme" in curves else "lower right")
    fig.suptitle(
        f"{scheme}: {title} (mean and range over seeds, trailing {WINDOW // 1000} K-step average)",
        fontsize=9,
    )
    fig.tight_layout()
    fig.savefig(out, dpi=130, metadata={"Software": None})
    plt.close(fig)


def main(argv: list[str] | None = None) -> pd.DataFrame:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--study", choices=sorted(STUDIES), default="rollout-shape")
    ap.add_argument("--results", type=Path, default=REPO / "results" / "benchmarks")
    ap.add_argument("--out", type=Path, default=None, help="default: the results folder")
    args = ap.parse_args(argv)
    sweep_csv = args.results / "sweeps" / f"{args.study}.csv"
    if not sweep_csv.is_file():
        ap.error(
            f"no {sweep_csv}; run: uavsim sweep experiments/studies/{args.study}.yaml "
            f"--preset quick --results {args.results}"
        )
    out = args.out or args.results
    out.mkdir(parents=True, exist_ok=True)
    stem = args.study.replace("-", "_")
    sweep = pd.read_csv(sweep_csv)
    curves = collect(args.results, sweep, args.study)
    curves.to_csv(out / f"{stem}_curves.csv", index=False)
    table = summary(curves, STUDIES[args.study][0])
    table.to_csv(out / f"{stem}_summary.csv", index=False, float_format="%.4f")
    draw(curves, args.study, ", ".join(sweep["scheme"].unique()), out / f"{stem}.png")
    print(table.to_string(index=False))
    if len(STUDIES[args.study][1]) > 1:  # a single-point study has nothing to pair
        diffs = paired(args.results, args.study)
        diffs.to_csv(out / f"{stem}_paired.csv", index=False, float_format="%.4f")
        print(diffs.to_string(index=False))
    return table


if __name__ == "__main__":
    main()
