"""Learning curves of the rollout-shape study (issue 9, item 4), from its run folders.

    uavsim sweep experiments/studies/rollout-shape.yaml --preset quick --results results/benchmarks
    python benchmarks/rollout_shape.py [--results results/benchmarks]

Writes ``rollout_shape_curves.csv`` (every run's curve.csv with its shape and seed) and
``rollout_shape.png`` (episode satisfaction against env steps and against wall-clock
time, mean over seeds and the seeds' range, trailing 20 K-step average) next to the
study's CSV. Nothing is trained here.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

REPO = Path(__file__).resolve().parents[1]
STUDY = "rollout-shape"
WINDOW = 20_000  # env steps of the trailing moving average (shapes log at other rates)


def collect(results: Path) -> pd.DataFrame:
    sweep = pd.read_csv(results / "sweeps" / f"{STUDY}.csv")
    parts = []
    for row in sweep.itertuples():
        run = (results / "sweeps" / row.run_dir).resolve()
        curve = pd.read_csv(run / "curve.csv")
        curve.insert(0, "seed", int(row.seed))
        curve.insert(0, "n_envs", int(row.x))
        parts.append(curve)
    return pd.concat(parts, ignore_index=True)


def summary(curves: pd.DataFrame) -> pd.DataFrame:
    """Per shape: the last 20 % of the budget, mean over seeds (and their min, max)."""
    out = []
    for n, g in curves.groupby("n_envs"):
        last = g[g.env_steps > 0.8 * g.env_steps.max()]
        per_seed = last.groupby("seed")["mean_satisfaction"].mean()
        wall = g.groupby("seed")["wall_time_s"].max()
        out.append(
            {
                "n_envs": n,
                "late_satisfaction": per_seed.mean(),
                "late_min": per_seed.min(),
                "late_max": per_seed.max(),
                "wall_time_s": wall.mean(),
                "seeds": len(per_seed),
            }
        )
    return pd.DataFrame(out)


def draw(curves: pd.DataFrame, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(9.5, 3.6), sharey=True)
    for n, g in curves.groupby("n_envs"):
        label = {8: "old: 8 envs × 256 steps", 64: "new: 64 envs × 32 steps"}.get(n, f"{n} envs")
        smooth = []
        for _, s in g.groupby("seed"):
            s = s.sort_values("env_steps")
            x, y = s["env_steps"].to_numpy(), s["mean_satisfaction"].to_numpy()
            y = np.array([y[(x > xi - WINDOW) & (x <= xi)].mean() for xi in x])
            smooth.append((x, s["wall_time_s"].to_numpy(), y))
        grid = np.linspace(0, min(x[-1] for x, _, _ in smooth), 200)
        ys = np.array([np.interp(grid, x, y) for x, _, y in smooth])
        walls = np.array([np.interp(grid, x, w) for x, w, _ in smooth]).mean(0)
        for ax, xs in ((axes[0], grid / 1e3), (axes[1], walls / 60)):
            line = ax.plot(xs, ys.mean(0), label=f"{label} ({len(smooth)} seeds)")[0]
            ax.fill_between(xs, ys.min(0), ys.max(0), color=line.get_color(), alpha=0.2)
    axes[0].set_xlabel("env steps (×10³)")
    axes[1].set_xlabel("wall-clock minutes (one worker of two)")
    axes[0].set_ylabel("episode mean satisfaction")
    axes[0].legend(fontsize=8, loc="lower right")
    fig.suptitle(
        f"proposed: rollout shape at the same budget (mean and range over seeds, "
        f"trailing {WINDOW // 1000} K-step average)",
        fontsize=9,
    )
    fig.tight_layout()
    fig.savefig(out, dpi=130, metadata={"Software": None})
    plt.close(fig)


def main(argv: list[str] | None = None) -> pd.DataFrame:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--results", type=Path, default=REPO / "results" / "benchmarks")
    args = ap.parse_args(argv)
    curves = collect(args.results)
    curves.to_csv(args.results / "rollout_shape_curves.csv", index=False)
    table = summary(curves)
    table.to_csv(args.results / "rollout_shape_summary.csv", index=False, float_format="%.4f")
    draw(curves, args.results / "rollout_shape.png")
    print(table.to_string(index=False))
    return table


if __name__ == "__main__":
    main()
