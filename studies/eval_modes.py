"""Mean action or sampled action: how each trained Gaussian policy scores both ways.

    python studies/eval_modes.py [--runs results/quick/runs]
        [--out results/quick/studies/eval-modes] [--episodes 20] [--only RUN]…
        [--summary-only]

Every trained policy of ``--runs`` whose actions come from a Gaussian (the PPO schemes;
DDPG's actor is deterministic and is left out) is evaluated with
``training.eval_policy`` = ``mean`` (its deterministic mean action) and ``sample`` (a
draw of its Gaussian each slot, as in training, the noise from each episode's own
stream), on the validation and on the test episodes. The test split's episodes in the
mode the run was evaluated with (its own ``training.eval_policy``) are the committed
``eval/metrics.csv`` (this machine's re-evaluation agrees within the cross-CPU
tolerance); the rest is evaluated here.

Writes into ``--out``: ``episodes.csv`` (one row per scheme, seed, split, mode and
episode: mean satisfaction, UAV failures, first failure slot, violations) and
``summary.csv`` (per scheme and split: each mode's mean over seeds and episodes with its
95 % interval, the paired difference sample − mean, failures per episode, and the mode
chosen from the validation split: ``sample`` when its paired interval there lies above 0
over at least ``MIN_SEEDS`` training seeds, else ``mean``; a scheme with fewer seeds keeps
``mean``, since one seed's interval covers episode noise only). Nothing is trained.
``--summary-only`` recomputes ``summary.csv`` from an existing ``episodes.csv``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

from uavsim.analysis.stats import mean_interval, paired_difference, score_matrix
from uavsim.errors import UserError, run_script
from uavsim.result_files import read_result_csv
from uavsim.runner.controllers import scheme_controller
from uavsim.runner.evaluation import evaluate_controller
from uavsim.runner.run_folder import atomic_write_csv, read_manifest, read_run_config
from uavsim.schemes import get_scheme

MODES = ("mean", "sample")
SPLITS = ("validation", "test")
COLUMNS = ["mean_satisfaction", "uav_failures", "first_failure_slot",
           "viol_boundary", "viol_obstacle", "viol_collision"]  # fmt: skip


def gaussian_runs(runs: Path, only: list[str]) -> list[Path]:
    """The run folders below ``runs`` of PPO schemes (a Gaussian policy), or ``only``."""
    if not runs.is_dir():
        raise UserError(f"no folder {runs}: give --runs the runs/ folder of a reproduction")
    folders = [runs / name for name in only] if only else sorted(runs.iterdir())
    out = []
    for f in folders:
        if not (f / "model.zip").is_file():
            continue
        if get_scheme(read_manifest(f)["scheme"]).algo == "ppo":
            out.append(f)
    if not out:
        raise UserError(f"no trained PPO run folder with a model.zip in {runs}")
    return out


def run_episodes(folder: Path, split: str, mode: str, episodes: int) -> pd.DataFrame:
    """One run's episodes in one split and mode (its committed files for the test split
    in the mode the run was evaluated with, ``training.eval_policy``)."""
    manifest = read_manifest(folder)
    cfg = read_run_config(folder)
    own = split == "test" and mode == cfg.training.eval_policy
    if own and episodes == _committed_episodes(folder):
        m = read_result_csv(folder / "eval" / "metrics.csv", ["episode", "mean_satisfaction"])
    else:
        scheme = get_scheme(manifest["scheme"])
        cfg = cfg.model_copy(
            update={"training": cfg.training.model_copy(update={"eval_policy": mode})}
        )
        m = evaluate_controller(
            cfg, scheme_controller(scheme, cfg, folder), episodes, 0, split=split
        ).metrics
    return m[["episode", *COLUMNS]].assign(
        scheme=manifest["scheme"], seed=int(manifest["seed"]), split=split, mode=mode
    )


def _committed_episodes(folder: Path) -> int:
    return len((folder / "eval" / "metrics.csv").read_text().splitlines()) - 1


MIN_SEEDS = 3  # training seeds a decision needs (one seed's interval is episode noise)


def summary(episodes: pd.DataFrame) -> pd.DataFrame:
    """Per scheme and split: both modes with intervals, sample − mean, and the choice."""
    rows = []
    for (scheme, split), g in episodes.groupby(["scheme", "split"], sort=True):
        mats = {m: score_matrix(g[g["mode"] == m], "mean_satisfaction") for m in MODES}
        diff = paired_difference(mats["sample"], mats["mean"])
        row = {"scheme": scheme, "split": split, "n_seeds": diff.n_seeds,
               "episodes": diff.n_episodes}  # fmt: skip
        for m in MODES:
            e = mean_interval(mats[m])
            row |= {f"{m}": e.value, f"{m}_low": e.low, f"{m}_high": e.high}
            row[f"{m}_failures"] = g[g["mode"] == m]["uav_failures"].mean()
        row |= {"sample_minus_mean": diff.value, "diff_low": diff.low, "diff_high": diff.high}
        rows.append(row)
    table = pd.DataFrame(rows)
    valid = table[table["split"] == "validation"].set_index("scheme")
    chosen = {
        s: "sample" if r["diff_low"] > 0 and r["n_seeds"] >= MIN_SEEDS else "mean"
        for s, r in valid.iterrows()
    }
    table["chosen_on_validation"] = table["scheme"].map(chosen)
    return table


def main(argv: list[str] | None = None) -> pd.DataFrame:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=Path, default=Path("results/quick/runs"))
    ap.add_argument("--out", type=Path, default=Path("results/quick/studies/eval-modes"))
    ap.add_argument("--episodes", type=int, default=20)
    ap.add_argument("--only", action="append", default=[], metavar="RUN")
    ap.add_argument(
        "--summary-only",
        action="store_true",
        help="recompute summary.csv from --out's episodes.csv; evaluate nothing",
    )
    args = ap.parse_args(argv)
    if args.summary_only:
        fix = "run python studies/eval_modes.py without --summary-only"
        front = ["scheme", "seed", "split", "mode", "episode"]
        table = summary(read_result_csv(args.out / "episodes.csv", front, fix))
        atomic_write_csv(table, args.out / "summary.csv")
        print(table.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
        return table
    frames = []
    for folder in gaussian_runs(args.runs, args.only):
        for split in SPLITS:
            for mode in MODES:
                frames.append(run_episodes(folder, split, mode, args.episodes))
        print(f"evaluated {folder.name} in both modes on both splits", file=sys.stderr)
    episodes = pd.concat(frames, ignore_index=True)
    front = ["scheme", "seed", "split", "mode", "episode"]
    episodes = episodes[[*front, *COLUMNS]].sort_values(front)
    table = summary(episodes)
    atomic_write_csv(episodes, args.out / "episodes.csv")
    atomic_write_csv(table, args.out / "summary.csv")
    print(table.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    return table


if __name__ == "__main__":
    run_script(main)
