"""Figs. 5–10: mean satisfaction vs a swept parameter for every scheme, mean ± 95 % CI
over seeds, drawn from the sweep CSVs only."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from scipy import stats

from uavsim.errors import UserError
from uavsim.plotting.style import COLUMN_WIDTH_IN, SCHEME_COLORS, apply_style
from uavsim.result_files import read_result_csv, read_result_json

MARKERS = "osD^v<>ph*"


def ci95(values: np.ndarray) -> float:
    """Half-width of the 95 % t-interval of the mean (0 for a single seed)."""
    n = len(values)
    if n < 2:
        return 0.0
    return float(stats.t.ppf(0.975, n - 1) * np.std(values, ddof=1) / np.sqrt(n))


def aggregate(df: pd.DataFrame, metric: str = "mean_satisfaction") -> pd.DataFrame:
    """Per (scheme, x): mean over seeds, 95 % CI half-width, number of seeds."""
    g = df.groupby(["scheme", "x"])[metric]
    out = g.agg(mean="mean", n="count").reset_index()
    out["ci"] = g.apply(lambda s: ci95(s.to_numpy())).to_numpy()
    return out


def sweep_command_hint(csv: Path) -> str:
    """The command that writes ``csv`` = RESULTS/sweeps/NAME.csv."""
    results = csv.parent.parent
    where = (
        f"--preset {results.name}"
        if results.parent.name == "results"
        else f"--preset P --results {results}"
    )
    return f"run `uavsim sweep {csv.stem} {where}`"


def sweep_figure(csv: Path, xlabel: str, title: str) -> plt.Figure:
    df = read_result_csv(csv, ["x", "scheme", "seed", "mean_satisfaction"], sweep_command_hint(csv))
    if df.empty:
        raise UserError(f"{csv} has no finished runs yet; {sweep_command_hint(csv)}")
    agg = aggregate(df)
    apply_style()
    fig, ax = plt.subplots(figsize=(COLUMN_WIDTH_IN, 2.6))
    for i, (scheme, g) in enumerate(agg.groupby("scheme", sort=False)):
        g = g.sort_values("x")
        ax.errorbar(
            g["x"],
            g["mean"],
            yerr=g["ci"],
            color=SCHEME_COLORS.get(scheme),
            marker=MARKERS[i % len(MARKERS)],
            ms=3.5,
            capsize=2,
            lw=1.0,
            label=f"{scheme} (n={int(g['n'].min())})",
        )
    ax.set_xlabel(xlabel)
    ax.set_ylabel("mean user satisfaction")
    ax.set_title(title)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6, ncol=2)
    return fig


def fig5(root: Path) -> plt.Figure:
    """Satisfaction vs the number of UAVs N (K = 30)."""
    return sweep_figure(root / "sweeps" / "uav-count.csv", "number of UAVs N", "Fig. 5")


def fig6(root: Path) -> plt.Figure:
    """Satisfaction vs the number of UDs K."""
    return sweep_figure(root / "sweeps" / "ud-count.csv", "number of UDs K", "Fig. 6")


def fig7(root: Path) -> plt.Figure:
    """Satisfaction vs the number of antennas N_r (K = 30, N = 3)."""
    return sweep_figure(root / "sweeps" / "antennas.csv", "antennas per UAV N_r", "Fig. 7")


def fig8(root: Path) -> plt.Figure:
    """Satisfaction vs P_max."""
    return sweep_figure(root / "sweeps" / "power.csv", "P_max per UAV (dBm)", "Fig. 8")


def fig9(root: Path) -> plt.Figure:
    """Satisfaction vs the obstacle height H_obs."""
    return sweep_figure(
        root / "sweeps" / "obstacle-height.csv", "obstacle height H_obs (m)", "Fig. 9"
    )


def fig10(root: Path) -> plt.Figure:
    """Satisfaction vs the number of rectangular obstacles J."""
    return sweep_figure(root / "sweeps" / "rect-count.csv", "rectangular obstacles J", "Fig. 10")


def any_sweep(root: Path, name: str) -> plt.Figure:
    """Any sweep's CSV (say of your own sweep file), labelled from its ``NAME.json``."""
    csv = root / "sweeps" / f"{name}.csv"
    meta = root / "sweeps" / f"{name}.json"
    label = read_result_json(meta).get("label", "x") if meta.is_file() else "x"
    return sweep_figure(csv, label, name)


def spectrum_study(root: Path) -> plt.Figure:
    """Beyond the paper: each scheme's satisfaction with orthogonal vs shared spectrum
    (default point), mean ± 95 % CI over seeds."""
    csv = root / "sweeps" / "spectrum.csv"
    df = read_result_csv(csv, ["x", "scheme", "seed", "mean_satisfaction"], sweep_command_hint(csv))
    if df.empty:
        raise UserError(f"the spectrum study has no finished runs; {sweep_command_hint(csv)}")
    agg = aggregate(df)
    schemes = list(dict.fromkeys(agg["scheme"]))
    apply_style()
    fig, ax = plt.subplots(figsize=(COLUMN_WIDTH_IN, 2.4))
    width = 0.38
    for j, (x, label) in enumerate(((0, "orthogonal"), (1, "shared"))):
        g = agg[agg["x"] == x].set_index("scheme").reindex(schemes)
        ax.bar(
            np.arange(len(schemes)) + (j - 0.5) * width,
            g["mean"],
            width,
            yerr=g["ci"],
            capsize=2,
            label=label,
            color=("#4c72b0", "#dd8452")[j],
        )
    ax.set_xticks(np.arange(len(schemes)), schemes, rotation=20)
    ax.set_ylabel("mean user satisfaction")
    ax.set_title("Spectrum: orthogonal bands vs shared")
    ax.grid(alpha=0.3, axis="y")
    ax.legend()
    return fig
