"""Learning curves of the PPO training studies (rollout shape, epochs, discount) from runs.

    uavsim sweep experiments/studies/STUDY.yaml --preset quick --results results/benchmarks
    python studies/learning_curves.py --study STUDY [--results results/benchmarks] [--out DIR]

The x column, the points' legend labels (the first point is the paired table's
reference) and the figure's title come from the study's YAML (:func:`read_study`).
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
from typing import NamedTuple

import numpy as np
import pandas as pd

from uavsim.config.loader import EXPERIMENTS
from uavsim.runner.sweep import load_sweep

REPO = Path(__file__).resolve().parents[1]
WINDOW = 20_000  # env steps of the trailing moving average (shapes log at other rates)
STUDY_FILES = EXPERIMENTS / "studies"


class Study(NamedTuple):
    """What a study's tables and figure take from its YAML: the column its x is (the
    last part of its swept key), each point's legend label in the file's order (the
    first point is the paired table's reference) and the figure's title."""

    column: str
    labels: dict[int | float, str]
    title: str


def read_study(name: str) -> Study:
    """The :class:`Study` of ``experiments/studies/NAME.yaml``: a point without a
    ``label`` is named by its x, a file without a ``title`` by its x label. The column:
    the file's ``key``, else the first override whose value differs between its points
    (of a single point: its first override)."""
    _, sweep = load_sweep(str(STUDY_FILES / f"{name}.yaml"))
    if sweep.key is not None:
        key, points = sweep.key, [(x, None) for x in sweep.values or []]
    else:
        pts = sweep.points or []
        keys = list(dict.fromkeys(k for p in pts for k in p.set))
        varied = [k for k in keys if len({repr(p.set.get(k)) for p in pts}) > 1]
        key, points = (varied or keys)[0], [(p.x, p.label) for p in pts]
    column = key.rsplit(".", 1)[-1]
    labels = {_num(x): label or f"{column} = {x:g}" for x, label in points}
    return Study(column, labels, sweep.title or sweep.label)


def _num(x: float) -> int | float:
    """A whole x as an int, as the sweep CSV and the committed tables write it."""
    return int(x) if float(x).is_integer() else x


# metrics paired beyond satisfaction, failures and boundary violations, per study
EXTRA_METRICS: dict[str, tuple[str, ...]] = {
    "ppo-gamma": ("first_failure_slot",),
    "energy-shaping": ("first_failure_slot",),
    "cruise-actions": ("first_failure_slot",),
    "shared-sat-cruise": ("first_failure_slot",),
}


def collect(results: Path, sweep: pd.DataFrame, column: str) -> pd.DataFrame:
    """Every run's curve.csv of the sweep table ``sweep`` (its CSV, read once by main),
    its x in ``column``."""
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


def paired(results: Path, study: str, spec: Study) -> pd.DataFrame:
    """Per point, its final evaluation minus the reference point's, paired over the same
    evaluation episodes of the same training seeds (the policies differ; the episodes,
    seeded alike, do not)."""
    from uavsim.analysis.episodes import sweep_episodes

    evals = sweep_episodes(results / "sweeps" / f"{study}.csv")
    if evals["scheme"].nunique() > 1:
        return _per_scheme(evals, lambda g: _paired(g, study, spec))
    return _paired(evals, study, spec)


def _per_scheme(df: pd.DataFrame, table) -> pd.DataFrame:
    """``table`` of each scheme's rows (without the scheme column), stacked, scheme first."""
    parts = [
        table(g.drop(columns="scheme")).assign(scheme=name)
        for name, g in df.groupby("scheme", sort=False)
    ]
    out = pd.concat(parts, ignore_index=True)
    return out[["scheme", *[c for c in out.columns if c != "scheme"]]]


def _paired(evals: pd.DataFrame, study: str, spec: Study) -> pd.DataFrame:
    from uavsim.analysis.stats import paired_difference, score_matrix

    column, labels = spec.column, spec.labels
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


def draw(curves: pd.DataFrame, spec: Study, scheme: str, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    column, labels, title = spec.column, spec.labels, spec.title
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
    ap.add_argument("--study", default="rollout-shape", help="a study of experiments/studies")
    ap.add_argument("--results", type=Path, default=REPO / "results" / "benchmarks")
    ap.add_argument("--out", type=Path, default=None, help="default: the results folder")
    args = ap.parse_args(argv)
    if not (STUDY_FILES / f"{args.study}.yaml").is_file():
        known = ", ".join(sorted(p.stem for p in STUDY_FILES.glob("*.yaml")))
        ap.error(f"no study {args.study!r} in {STUDY_FILES}; known: {known}")
    spec = read_study(args.study)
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
    curves = collect(args.results, sweep, spec.column)
    curves.to_csv(out / f"{stem}_curves.csv", index=False)
    table = summary(curves, spec.column)
    table.to_csv(out / f"{stem}_summary.csv", index=False, float_format="%.4f")
    draw(curves, spec, ", ".join(sweep["scheme"].unique()), out / f"{stem}.png")
    print(table.to_string(index=False))
    if len(spec.labels) > 1:  # a single-point study has nothing to pair
        diffs = paired(args.results, args.study, spec)
        diffs.to_csv(out / f"{stem}_paired.csv", index=False, float_format="%.4f")
        print(diffs.to_string(index=False))
    return table


if __name__ == "__main__":
    main()
