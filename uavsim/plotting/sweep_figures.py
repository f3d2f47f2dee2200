"""Figs. 5–10 and the spectrum study: mean satisfaction over seeds vs a swept parameter,
drawn from the sweep CSVs only.

The 95 % intervals come from ``sweeps/NAME.summary.csv``, which the sweep writes next to
``NAME.csv`` (method in ``NAME.json``); a point with one training seed gets no bar.
"""

from __future__ import annotations

import textwrap
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from uavsim.errors import UserError
from uavsim.paper import PAPER_SCHEMES, REFERENCE, beyond_paper  # line styles
from uavsim.plotting.registry import FigureSpec, any_sweep_figure
from uavsim.plotting.style import COLUMN_WIDTH_IN, SCHEME_COLORS, apply_style
from uavsim.result_files import read_result_csv, read_result_json

MARKERS = "osD^v<>ph*"
SUMMARY_REQUIRED = ["x", "scheme", "n_seeds", "mean", "ci_low", "ci_high"]


def sweep_command_hint(csv: Path) -> str:
    """The command that writes ``csv`` = RESULTS/sweeps/NAME.csv."""
    results = csv.parent.parent
    where = (
        f"--preset {results.name}"
        if results.parent.name == "results"
        else f"--preset P --results {results}"
    )
    return f"run `uavsim sweep {csv.stem} {where}`"


def summary_path(csv: Path) -> Path:
    return csv.with_suffix(".summary.csv")


def point_means(csv: Path) -> pd.DataFrame:
    """Per (scheme, x): seeds ``n``, ``mean`` over seeds, ``low``/``high`` of its 95 %
    interval (NaN when the summary file is missing or older than the CSV)."""
    df = read_result_csv(csv, ["x", "scheme", "seed", "mean_satisfaction"], sweep_command_hint(csv))
    if df.empty:
        raise UserError(f"{csv} has no finished runs yet; {sweep_command_hint(csv)}")
    g = df.groupby(["scheme", "x"])["mean_satisfaction"]
    out = g.agg(mean="mean", n="count").reset_index()
    out["low"] = out["high"] = np.nan
    path = summary_path(csv)
    if path.is_file():
        s = read_result_csv(path, SUMMARY_REQUIRED, sweep_command_hint(csv))
        s = s.rename(columns={"n_seeds": "n", "ci_low": "low", "ci_high": "high"})
        merged = out[["scheme", "x", "n"]].merge(s, on=["scheme", "x", "n"], how="left")
        if merged["mean"].notna().all():  # the summary describes exactly these runs
            out = merged[["scheme", "x", "mean", "n", "low", "high"]]
    order = {s: i for i, s in enumerate(SCHEME_COLORS)}
    return out.sort_values(["scheme", "x"], key=lambda c: c.map(order) if c.name == "scheme" else c)


def _seeds_label(n: pd.Series) -> str:
    if n.empty:  # a partial sweep: this series has no finished run yet
        return "no runs yet"
    lo, hi = int(n.min()), int(n.max())
    return f"n={lo}" if lo == hi else f"n={lo}–{hi}"


def sweep_figure(root: Path, spec: FigureSpec) -> plt.Figure:
    """Mean satisfaction vs x for every scheme; error bars: the 95 % interval over seeds
    and evaluation episodes, where a point has ≥ 2 seeds."""
    csv = root / "sweeps" / f"{spec.sweep}.csv"
    agg = point_means(csv)
    apply_style()
    fig, ax = plt.subplots(figsize=(COLUMN_WIDTH_IN, 2.4))
    bars_drawn = False
    for i, (scheme, g) in enumerate(agg.groupby("scheme", sort=False)):
        style = {
            "color": SCHEME_COLORS.get(scheme),
            "marker": MARKERS[i % len(MARKERS)],
            "ms": 3.5,
            "lw": 1.0,
            "ls": "-" if scheme in PAPER_SCHEMES else (":" if scheme == REFERENCE else "--"),
            "label": f"{scheme} ({_seeds_label(g['n'])})",
        }
        has_bar = (g["n"] >= 2) & g["low"].notna()
        if has_bar.any():
            yerr = np.where(has_bar, [g["mean"] - g["low"], g["high"] - g["mean"]], 0.0)
            ax.errorbar(g["x"], g["mean"], yerr=yerr, capsize=2, **style)
            bars_drawn = True
        else:
            ax.plot(g["x"], g["mean"], **style)
    xs = np.sort(agg["x"].unique())
    if len(xs) <= 8:
        ax.set_xticks(xs, [f"{x:g}" for x in xs])
    elif spec.integer_x:
        ax.xaxis.get_major_locator().set_params(integer=True)
    ax.set_xlabel(spec.xlabel or "x")
    ax.set_ylabel("mean user satisfaction")
    ax.set_title(spec.title)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    note = "n: training seeds per point (1 for schemes that do not learn)" + (
        "; bars: 95 % interval over seeds and episodes" if bars_drawn else ""
    )
    if beyond_paper(agg["scheme"]):
        note += "; dashed: beyond the paper"
    if REFERENCE in set(agg["scheme"]):
        note += f"; dotted: {REFERENCE} actions"
    legend = ax.legend(
        loc="upper center",
        bbox_to_anchor=(0.5, -0.2),
        ncol=3,
        fontsize=6,
        frameon=False,
        title=textwrap.fill(note, 100),  # at most the width of a column figure
        title_fontsize=6,
    )
    legend.get_title().set_multialignment("center")
    return fig


def any_sweep(root: Path, name: str) -> plt.Figure:
    """Any sweep's CSV (say of your own sweep file), labelled from its ``NAME.json``."""
    meta = root / "sweeps" / f"{name}.json"
    label = read_result_json(meta).get("label", "x") if meta.is_file() else "x"
    return sweep_figure(root, any_sweep_figure(name, label))


def spectrum_study(root: Path, spec: FigureSpec) -> plt.Figure:
    """Beyond the paper: each scheme's satisfaction with orthogonal vs shared spectrum
    (default point), mean over seeds with its 95 % interval."""
    csv = root / "sweeps" / f"{spec.sweep}.csv"
    agg = point_means(csv)
    schemes = list(dict.fromkeys(agg["scheme"]))
    apply_style()
    fig, ax = plt.subplots(figsize=(COLUMN_WIDTH_IN, 2.4))
    width = 0.38
    for j, (x, label) in enumerate(((0, "orthogonal"), (1, "shared"))):
        g = agg[agg["x"] == x].set_index("scheme").reindex(schemes)
        has_bar = (g["n"] >= 2) & g["low"].notna()
        yerr = np.where(has_bar, [g["mean"] - g["low"], g["high"] - g["mean"]], 0.0)
        ax.bar(
            np.arange(len(schemes)) + (j - 0.5) * width,
            g["mean"],
            width,
            yerr=yerr if has_bar.any() else None,
            capsize=2,
            label=f"{label} ({_seeds_label(g['n'].dropna())})",
            color=("#4c72b0", "#dd8452")[j],
        )
    ax.set_xticks(np.arange(len(schemes)), schemes, rotation=20)
    ax.set_xlabel("scheme")
    ax.set_ylabel("mean user satisfaction")
    ax.set_title(spec.title)
    ax.grid(alpha=0.3, axis="y")
    with_bars = ((agg["n"] >= 2) & agg["low"].notna()).any()
    note = "n: training seeds (1 for schemes that do not learn)" + (
        "; bars: 95 % interval" if with_bars else ""
    )
    ax.legend(
        loc="upper center",
        bbox_to_anchor=(0.5, -0.3),
        ncol=2,
        frameon=False,
        title=textwrap.fill(note, 100),  # at most the width of a column figure
        title_fontsize=6,
        fontsize=6,
    )
    return fig
