"""Re-check on validation episodes: plan-search's sweep budget against its default one.

    python studies/plan_search_budget.py [--results results/quick]
        [--out results/quick/studies/plan-search-budget] [--episodes 20]

The quick sweeps fit ``plan-search`` with 8 candidates × 8 fitting episodes per
generation over 150 K steps, a budget a pilot chose on the test episodes for scoring as
well as the default scenario's 16 × 16 over 1,024,000 steps. This re-reads that choice
on the validation episodes from the committed plans, without training: the default
scenario's runs (``runs/plan-search-s*``), the sweeps' runs at the default point
(``sweeps/power/plan-search/x30-s*``, P_max = 30 dBm) and ``heuristic-sat`` (the plans'
base) are evaluated on the same validation episodes (no network in the loop: the
numbers are the same on every machine).

Writes ``--out``/``episodes.csv`` (one row per budget, seed and episode) and
``summary.csv`` (per budget: mean satisfaction with its 95 % interval, failures,
violations, and the paired differences to heuristic-sat and between the budgets).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

from uavsim.analysis.stats import mean_interval, paired_difference, score_matrix
from uavsim.errors import UserError, run_script
from uavsim.runner.controllers import scheme_controller
from uavsim.runner.evaluation import evaluate_controller
from uavsim.runner.run_folder import atomic_write_csv, read_manifest, read_run_config
from uavsim.schemes import get_scheme

BUDGETS = {  # label → run folders below --results
    "16 × 16, 1 M (default scenario)": "runs/plan-search-s*",
    "8 × 8, 150 K (quick sweeps)": "sweeps/power/plan-search/x30-s*",
    "heuristic-sat (no search)": "runs/heuristic-sat-s0",
}
COLUMNS = ["mean_satisfaction", "uav_failures", "viol_boundary", "viol_obstacle", "viol_collision"]


def validation_episodes(folder: Path, episodes: int) -> pd.DataFrame:
    scheme = get_scheme(read_manifest(folder)["scheme"])
    cfg = read_run_config(folder)
    controller = scheme_controller(scheme, cfg, folder)
    m = evaluate_controller(cfg, controller, episodes, 0, split="validation").metrics
    return m[["episode", *COLUMNS]].assign(seed=int(read_manifest(folder)["seed"]))


def main(argv: list[str] | None = None) -> pd.DataFrame:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", type=Path, default=Path("results/quick"))
    ap.add_argument("--out", type=Path, default=Path("results/quick/studies/plan-search-budget"))
    ap.add_argument("--episodes", type=int, default=20)
    ap.add_argument("--seeds", type=int, default=3, help="runs per budget (the first N)")
    args = ap.parse_args(argv)
    frames = []
    for label, pattern in BUDGETS.items():
        folders = sorted(args.results.glob(pattern))[: args.seeds]
        if not folders:
            raise UserError(f"no run folder {args.results / pattern}")
        for f in folders:
            frames.append(validation_episodes(f, args.episodes).assign(budget=label))
            print(f"evaluated {f} on the validation episodes", file=sys.stderr)
    episodes = pd.concat(frames, ignore_index=True)[["budget", "seed", "episode", *COLUMNS]]
    mats = {b: score_matrix(g, "mean_satisfaction") for b, g in episodes.groupby("budget")}
    base, (big, small) = list(BUDGETS)[2], list(BUDGETS)[:2]
    rows = []
    for b in BUDGETS:
        g = episodes[episodes["budget"] == b]
        e = mean_interval(mats[b])
        d = paired_difference(mats[b], mats[base])
        row = {"budget": b, "n_seeds": e.n_seeds, "episodes": e.n_episodes,
               "mean": e.value, "ci_low": e.low, "ci_high": e.high,
               "minus_heuristic_sat": d.value, "vs_hs_low": d.low, "vs_hs_high": d.high,
               **{c: g[c].mean() for c in COLUMNS[1:]}}  # fmt: skip
        rows.append(row)
    table = pd.DataFrame(rows)
    gap = paired_difference(mats[small], mats[big])
    table["small_minus_default"] = [gap.value if b == small else None for b in BUDGETS]
    table["gap_low"] = [gap.low if b == small else None for b in BUDGETS]
    table["gap_high"] = [gap.high if b == small else None for b in BUDGETS]
    atomic_write_csv(episodes, args.out / "episodes.csv")
    atomic_write_csv(table, args.out / "summary.csv")
    print(table.to_string(index=False, float_format=lambda v: f"{v:.4f}"))
    return table


if __name__ == "__main__":
    run_script(main)
