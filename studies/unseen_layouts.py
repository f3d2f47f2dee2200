"""A policy trained across layouts, on fixed layouts it has never seen.

    python studies/unseen_layouts.py [--runs results/quick/sweeps/unseen-layouts]
        [--plan-search results/quick/sweeps/plan-search-layouts]
        [--layouts 2018 1 2 3 4] [--episodes 20] [--out results/quick/studies/unseen-layouts]

Every trained run of ``--runs`` (the study ``experiments/studies/unseen-layouts.yaml``:
imitation-sat trained on a new layout every episode) is evaluated on the fixed layout of
each layout seed of ``--layouts`` (x = layout seed), on the test episodes, beside
``heuristic`` and ``heuristic-sat`` (they plan each map without training; evaluated here
on the same episodes) and ``plan-search`` (fitted per map by CMA-ES: the committed runs of
``--plan-search``, whose test episodes are the same ones). Nothing is trained.

Writes into ``--out``: ``episodes.csv`` (scheme, layout, seed, episode and the metrics),
``summary.csv`` (per layout and scheme: mean satisfaction over seeds and episodes with its
95 % interval inside [0, 1], UAV failures and violations per episode) and ``paired.csv``
(per layout: the trained scheme − each reference over the same episodes, with its
interval, and the seeds of its learned sides: fewer than 3 is "too few seeds").
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

from uavsim.analysis.stats import (
    MIN_SEEDS,
    difference_range,
    mean_interval,
    metric_range,
    paired_difference,
    score_matrix,
)
from uavsim.errors import UserError, run_script
from uavsim.result_files import read_result_csv
from uavsim.runner.controllers import scheme_controller
from uavsim.runner.evaluation import evaluate_controller
from uavsim.runner.run_folder import atomic_write_csv, read_manifest, read_run_config
from uavsim.schemes import get_scheme

PLANNERS = ("heuristic", "heuristic-sat")  # plan each map, no training: one seed
COLUMNS = ["mean_satisfaction", "uav_failures", "viol_boundary", "viol_obstacle",
           "viol_collision"]  # fmt: skip
SAT = "mean_satisfaction"


def on_layout(cfg, seed: int):
    """``cfg`` on the fixed layout of ``seed``."""
    users = cfg.users.model_copy(update={"layout": "fixed", "layout_seed": seed})
    return cfg.model_copy(update={"users": users})


def trained_runs(runs: Path) -> list[Path]:
    """The run folders below ``runs`` (SCHEME/xX-sS) that hold a trained model."""
    out = sorted(p.parent for p in runs.glob("*/*/model.zip"))
    if not out:
        raise UserError(
            f"no trained run below {runs}; run `uavsim sweep "
            "experiments/studies/unseen-layouts.yaml --preset quick --results results/quick`"
        )
    return out


def evaluate_run(folder: Path, layout: int, episodes: int) -> pd.DataFrame:
    manifest = read_manifest(folder)
    scheme = get_scheme(manifest["scheme"])
    cfg = on_layout(read_run_config(folder), layout)
    m = evaluate_controller(cfg, scheme_controller(scheme, cfg, folder), episodes).metrics
    return m[["episode", *COLUMNS]].assign(
        scheme=manifest["scheme"], seed=int(manifest["seed"]), layout=layout
    )


def evaluate_planner(name: str, layout: int, episodes: int) -> pd.DataFrame:
    scheme = get_scheme(name)
    cfg = on_layout(scheme.load_config(preset="quick"), layout)
    m = evaluate_controller(cfg, scheme_controller(scheme, cfg, None), episodes).metrics
    return m[["episode", *COLUMNS]].assign(scheme=name, seed=0, layout=layout)


def plan_search_episodes(root: Path, layout: int, episodes: int) -> pd.DataFrame:
    """plan-search's committed test episodes on ``layout`` (empty if it has none)."""
    frames = []
    for folder in sorted(root.glob(f"plan-search/x{layout}-s*")):
        m = read_result_csv(folder / "eval" / "metrics.csv", ["episode", *COLUMNS], "")
        if len(m) != episodes:
            continue  # another number of episodes: not the same ones
        seed = int(read_manifest(folder)["seed"])
        rows = m[["episode", *COLUMNS]]
        frames.append(rows.assign(scheme="plan-search", seed=seed, layout=layout))
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()


def summary(episodes: pd.DataFrame) -> pd.DataFrame:
    rows = []
    for (layout, scheme), g in episodes.groupby(["layout", "scheme"], sort=True):
        e = mean_interval(score_matrix(g, SAT), bounds=metric_range(SAT))
        rows.append({
            "layout": layout, "scheme": scheme, "n_seeds": e.n_seeds, "mean": e.value,
            "ci_low": e.low, "ci_high": e.high,
            **{c: g[c].mean() for c in COLUMNS if c != SAT},
        })  # fmt: skip
    return pd.DataFrame(rows)


def paired(episodes: pd.DataFrame, trained: list[str]) -> pd.DataFrame:
    rows = []
    for layout, g in episodes.groupby("layout", sort=True):
        mats = {s: score_matrix(h, SAT) for s, h in g.groupby("scheme")}
        for scheme in trained:
            for ref in (r for r in (*PLANNERS, "plan-search") if r in mats):
                d = paired_difference(mats[scheme], mats[ref], difference_range(SAT))
                learned = [mats[scheme].shape[0]] + (
                    [mats[ref].shape[0]] if ref not in PLANNERS else []
                )
                rows.append({
                    "layout": layout, "scheme": scheme, "reference": ref,
                    "learned_seeds": min(learned), "diff": d.value, "ci_low": d.low,
                    "ci_high": d.high,
                    "verdict": "too few seeds" if min(learned) < MIN_SEEDS
                    else ("above" if d.low > 0 else "below" if d.high < 0 else "undecided"),
                })  # fmt: skip
    return pd.DataFrame(rows)


def main(argv: list[str] | None = None) -> pd.DataFrame:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=Path, default=Path("results/quick/sweeps/unseen-layouts"))
    ap.add_argument(
        "--plan-search", type=Path, default=Path("results/quick/sweeps/plan-search-layouts")
    )
    ap.add_argument("--layouts", type=int, nargs="+", default=[2018, 1, 2, 3, 4])
    ap.add_argument("--episodes", type=int, default=20)
    ap.add_argument("--out", type=Path, default=Path("results/quick/studies/unseen-layouts"))
    args = ap.parse_args(argv)
    frames = []
    runs = trained_runs(args.runs)
    for layout in args.layouts:
        for folder in runs:
            frames.append(evaluate_run(folder, layout, args.episodes))
        for name in PLANNERS:
            frames.append(evaluate_planner(name, layout, args.episodes))
        frames.append(plan_search_episodes(args.plan_search, layout, args.episodes))
        print(f"evaluated layout {layout}", file=sys.stderr)
    trained = sorted({read_manifest(f)["scheme"] for f in runs})
    episodes = pd.concat([f for f in frames if not f.empty], ignore_index=True)
    front = ["layout", "scheme", "seed", "episode"]
    episodes = episodes[[*front, *COLUMNS]].sort_values(front)
    table = paired(episodes, trained)
    atomic_write_csv(episodes, args.out / "episodes.csv")
    means = summary(episodes)
    atomic_write_csv(means, args.out / "summary.csv")
    atomic_write_csv(table, args.out / "paired.csv")
    print(means.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    print(table.to_string(index=False, float_format=lambda v: f"{v:+.3f}"))
    return table


if __name__ == "__main__":
    run_script(main)
