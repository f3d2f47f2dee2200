"""At which budget a sweep compares its learned schemes, and which runs had plateaued.

A learned run has plateaued when its training curve's mean episode satisfaction over the
last 20 % of the budget exceeds that over the preceding 20 % by less than
:data:`PLATEAU` (:func:`plateau_rise`). Sweep figures state the budget, DDPG's update
ratio and, per learned scheme, how many runs had not plateaued
(:func:`budget_note`), so a comparison at a budget below some scheme's plateau says so.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from uavsim.result_files import RunFolder, read_result_csv

PLATEAU = 0.01  # plateau criterion: last 20 % − preceding 20 % of the curve below this


def plateau_rise(curve: pd.DataFrame) -> float:
    """The plateau criterion of a training curve (columns env_steps, mean_satisfaction):
    the mean episode satisfaction over the last 20 % of the budget minus that over the
    preceding 20 % (a plateau: < PLATEAU)."""
    end = float(curve["env_steps"].max())
    sat, steps = curve["mean_satisfaction"], curve["env_steps"]
    last = sat[steps > 0.8 * end].mean()
    before = sat[(steps > 0.6 * end) & (steps <= 0.8 * end)].mean()
    return float(last - before)


def learned_runs(csv: Path, df: pd.DataFrame) -> pd.DataFrame:
    """Per learned run of a sweep CSV (``df``, its rows; run folders relative to the
    CSV's folder): scheme, x, seed, its budget (training.total_steps), DDPG's update ratio (NaN for
    other learners) and its plateau criterion. A run without a curve is left out."""
    rows = []
    for r in df.itertuples():
        run = RunFolder(csv.parent / str(r.run_dir))
        if not run.curve.is_file():
            continue  # a scheme that does not learn
        manifest = run.read_manifest()
        algo = manifest.get("algo")
        if algo is None:
            continue
        curve = read_result_csv(run.curve, ["env_steps", "mean_satisfaction"], "rerun it")
        training = run.read_config().training
        utd = training.ddpg.utd_ratio if algo == "ddpg" else float("nan")
        rows.append([r.scheme, r.x, r.seed, training.total_steps, utd, plateau_rise(curve)])
    columns = ["scheme", "x", "seed", "budget", "utd_ratio", "plateau_rise"]
    return pd.DataFrame(rows, columns=columns)


def _steps(n: float) -> str:
    return f"{n / 1e6:g} M" if n >= 1e6 else f"{n / 1e3:g} K"


def budget_note(runs: pd.DataFrame) -> str:
    """E.g. "learned schemes at 150 K env steps (DDPG 0.05 updates per step); not
    plateaued (curve's last 20 % − preceding 20 % ≥ 0.01): proposed 5/15, pure-ppo 0/5";
    '' without learned runs."""
    if runs.empty:
        return ""
    budgets = sorted(set(runs["budget"]))
    at = (
        f"at {_steps(budgets[0])} env steps"
        if len(budgets) == 1
        else "at " + "–".join(_steps(b) for b in (budgets[0], budgets[-1])) + " env steps"
    )
    utd = sorted(set(runs["utd_ratio"].dropna()))
    ddpg = f" (DDPG {', '.join(f'{u:g}' for u in utd)} updates per env step)" if utd else ""
    counts = [
        f"{s} {int((g['plateau_rise'] >= PLATEAU).sum())}/{len(g)}"
        for s, g in runs.groupby("scheme", sort=False)
    ]
    return (
        f"learned schemes {at}{ddpg}; not plateaued (curve's last 20 % − preceding 20 % "
        f"≥ {PLATEAU:g}): " + ", ".join(counts)
    )
