"""``uavsim plot diagnostics RUN…``: SB3's training metrics of runs, from their
``diagnostics.csv`` only (one panel per metric, one line per run, x = env steps); for
``plan-search`` runs, CMA-ES's per-generation ``search.csv``."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd

from uavsim.errors import UserError
from uavsim.plotting.style import COLUMN_WIDTH_IN, apply_style
from uavsim.result_files import RunFolder, read_result_csv, read_result_json

NOT_METRICS = ("env_steps", "n_updates", "wall_time_s", "generation")
LABELS = {
    "explained_variance": "explained variance of V",
    "entropy_loss": "entropy loss (= −entropy)",
    "approx_kl": "approx. KL per update",
    "clip_fraction": "clip fraction",
    "value_loss": "value loss",
    "policy_gradient_loss": "policy-gradient loss",
    "loss": "total loss (last minibatch)",
    "actor_loss": "actor loss",
    "critic_loss": "critic loss",
    "learning_rate": "learning rate",
    "std": "action std (mean of exp(log std))",
    "clip_range": "clip range",
    "sigma_m": "CMA-ES step size σ (m)",
    "best_score": "best candidate's score",
    "mean_score": "mean score of the generation",
    "centre_shift_m": "move of the search mean (m)",
}


def need_runs(runs: list[Path]) -> None:
    if not runs:
        raise UserError("give at least one run folder: uavsim plot diagnostics RUN [RUN…]")


def untrained_reason(run: Path) -> str | None:
    """Why the run folder ``run`` has no training diagnostics, told by its manifest: a
    scheme that does not learn (``algo`` null), or a trained policy evaluated into another
    folder (``policy``); None if the manifest does not tell."""
    manifest = RunFolder(run).manifest
    if not manifest.is_file():
        return None
    info = read_result_json(manifest, "retrain that run or restore the file")
    if "algo" in info and info["algo"] is None:
        return (
            f"{info.get('scheme', Path(run).name)} does not learn: it has no training "
            f"diagnostics ({run} holds its evaluation only); plot a trained run instead"
        )
    if info.get("policy"):
        return (
            f"{run} evaluates the policy of {info['policy']}, which holds its training "
            f"diagnostics: uavsim plot diagnostics {info['policy']}"
        )
    return None


def read_diagnostics(run: Path) -> pd.DataFrame:
    path, search = RunFolder(run).diagnostics, RunFolder(run).search
    if not path.is_file() and not search.is_file() and (why := untrained_reason(run)):
        raise UserError(why)
    if not path.is_file() and search.is_file():  # plan-search: CMA-ES's own diagnostics
        fix = f"it is written while training plan-search; train it again into {run}"
        return read_result_csv(search, ["env_steps", "generation"], fix)
    fix = (
        "it is written while training a PPO or DDPG scheme; "
        f"continue it with `uavsim train --resume --out {run}` or train it again"
    )
    return read_result_csv(path, ["env_steps", "n_updates"], fix)


def run_labels(runs: list[Path]) -> list[str]:
    """The folder names, or more of each path where two runs share a name."""
    for depth in range(1, max(len(Path(r).resolve().parts) for r in runs) + 1):
        labels = ["/".join(Path(r).resolve().parts[-depth:]) for r in runs]
        if len(set(labels)) == len(labels):
            return labels
    return [str(r) for r in runs]


def diagnostics_figure(runs: list[Path], ncols: int = 3) -> plt.Figure:
    """One panel per metric any run logged; one line per run."""
    need_runs(runs)
    frames = [read_diagnostics(r) for r in runs]
    metrics: dict[str, None] = {}
    for df in frames:
        metrics.update(dict.fromkeys(c for c in df.columns if c not in NOT_METRICS))
    if not metrics or all(df.empty for df in frames):
        raise UserError(f"no training updates logged in {', '.join(map(str, runs))} yet")
    apply_style()
    ncols = min(ncols, len(metrics))
    nrows = math.ceil(len(metrics) / ncols)
    fig, axes = plt.subplots(
        nrows, ncols, figsize=(COLUMN_WIDTH_IN * ncols * 0.75, 1.9 * nrows), squeeze=False
    )
    handles: dict[str, object] = {}  # one legend entry per run, whichever panels it has
    for i, (ax, name) in enumerate(zip(axes.flat, metrics, strict=False)):
        for j, (df, label) in enumerate(zip(frames, run_labels(runs), strict=True)):
            if name in df.columns:
                marker = "." if len(df) < 30 else None
                (handles[label],) = ax.plot(
                    df["env_steps"] / 1e3, df[name], color=f"C{j % 10}", lw=1.0, marker=marker
                )
        ax.set_title(LABELS.get(name, name))
        ax.ticklabel_format(axis="y", useOffset=False)
        ax.grid(alpha=0.3)
        if i + ncols >= len(metrics):  # the lowest panel of its column
            ax.set_xlabel("env steps (×10³)")
    for ax in axes.flat[len(metrics) :]:
        ax.set_visible(False)
    fig.tight_layout()
    fig.legend(list(handles.values()), list(handles), loc="lower center", frameon=False,
               ncol=min(len(handles), 3), bbox_to_anchor=(0.5, 1.0))  # fmt: skip
    return fig


def diagnostics_out(runs: list[Path], out: Path | None) -> Path:
    """Where ``plot diagnostics`` writes: ``--out`` (a file, or a folder for
    diagnostics.png), else the single run's ``RUN/diagnostics.png``."""
    need_runs(runs)
    if out is not None:
        return out if out.suffix else out / RunFolder.DIAGNOSTICS_FIGURE
    if len(runs) != 1:
        raise UserError("several runs: say where the figure goes with --out FILE.png")
    return RunFolder(runs[0]).diagnostics_figure
