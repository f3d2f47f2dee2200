"""How fast the committed runs actually trained, against the rates `--dry-run` assumes.

Reads every run folder (curve.csv, manifest.json, config.yaml) under the given results
folders; nothing is trained here. For each run, the measured rate is its training env
steps over the wall time in its curve.csv (cumulative over resumes; each worker is one
single-threaded process, so a wall second of a worker is a CPU second), and the assumed
rate is what :mod:`uavsim.runner.cost` prices it at. Runs are grouped by the cost model's
rate class (``ppo``, ``per-uav``, ``ddpg`` and the schemes priced on their own):

    python benchmarks/run_rates.py [results/quick ...] \\
        [--json results/benchmarks/run_rates.json]

For each class (DDPG by UTD ratio) it prints the runs and the median measured/assumed
ratio with its quartiles. The test suite checks the cost model's constants against the
committed JSON (tests/test_benchmarks.py).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import pandas as pd

from uavsim.config.loader import config_to_dict
from uavsim.result_files import atomic_write_text
from uavsim.runner.cost import assumed_rate, rate_class
from uavsim.runner.run_folder import read_run_config

REPO = Path(__file__).resolve().parents[1]


def run_rows(roots: list[Path]) -> pd.DataFrame:
    """One row per trained run folder: scheme, class, steps, wall time and both rates."""
    rows = []
    for root in roots:
        for curve in sorted(Path(root).rglob("curve.csv")):
            run = curve.parent
            if not (run / "manifest.json").is_file():
                continue
            scheme = json.loads((run / "manifest.json").read_text())["scheme"]
            config = config_to_dict(read_run_config(run))
            last = pd.read_csv(curve).iloc[-1]
            if last["wall_time_s"] <= 0:
                continue
            measured = float(last["env_steps"] / last["wall_time_s"])
            assumed = assumed_rate(scheme, config)
            key = rate_class(scheme, config)
            if key == "ddpg":  # the cost model is fitted at two UTD ratios: check each
                key = f"ddpg utd {config['training']['ddpg']['utd_ratio']:g}"
            rows.append(
                {
                    "run": str(run),
                    "scheme": scheme,
                    "rate_class": key,
                    "env_steps": int(last["env_steps"]),
                    "wall_time_s": float(last["wall_time_s"]),
                    "measured": measured,
                    "assumed": assumed,
                    "ratio": measured / assumed,
                }
            )
    return pd.DataFrame(rows)


def summarise(rows: pd.DataFrame) -> dict[str, dict]:
    """Per rate class: runs, quartiles of measured/assumed, and the median measured rate."""
    out = {}
    for key, g in rows.groupby("rate_class"):
        q1, med, q3 = np.percentile(g["ratio"], [25, 50, 75])
        out[str(key)] = {
            "runs": len(g),
            "median_ratio": float(med),
            "ratio_q1": float(q1),
            "ratio_q3": float(q3),
            "median_measured": float(g["measured"].median()),
        }
    return out


def main(argv: list[str] | None = None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", nargs="*", type=Path, default=[REPO / "results" / "quick"])
    ap.add_argument("--json", type=Path, default=None, help="write the summary here")
    args = ap.parse_args(argv)
    rows = run_rows(args.results)
    if rows.empty:
        raise SystemExit(f"no trained run folders (curve.csv + manifest.json) in {args.results}")
    summary = summarise(rows)
    print(f"{'rate class':<16} {'runs':>5} {'measured/assumed':>17} {'(quartiles)':>15}")
    for key, s in summary.items():
        print(
            f"{key:<16} {s['runs']:>5} {s['median_ratio']:>17.2f} "
            f"  [{s['ratio_q1']:.2f}, {s['ratio_q3']:.2f}]"
        )
    out = {"classes": summary, "roots": [str(p) for p in args.results]}
    if args.json:
        atomic_write_text(args.json, json.dumps(out, indent=2) + "\n")
    return out


if __name__ == "__main__":
    main()
