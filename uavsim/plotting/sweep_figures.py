"""Figs. 5–10, the spectrum study and any sweep or study: mean satisfaction over seeds per
point, drawn from the sweep's result files only (``sweeps/NAME.csv``, ``NAME.summary.csv``,
``NAME.json`` and, to tell learned schemes from learning-free ones and for each scheme's
style and role, the manifests of the run folders the CSV names).

The footnote of a sweep figure states the budget of its learned schemes, DDPG's update
ratio and how many runs of each learned scheme had not plateaued
(:mod:`uavsim.analysis.budgets`).

The 95 % intervals come from ``NAME.summary.csv``, which the sweep writes next to
``NAME.csv`` (method in ``NAME.json``). A point with ≥ 2 training seeds gets a filled
marker and a solid bar (interval over seeds and episodes); a point with one seed a hollow
marker and a thin capless bar (interval over evaluation episodes only), and the footnote
says what that means for learned and learning-free schemes.
"""

from __future__ import annotations

import textwrap
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.lines import Line2D

from uavsim.analysis.budgets import budget_note, learned_runs
from uavsim.errors import UserError
from uavsim.plotting.registry import FigureSpec, any_sweep_figure
from uavsim.plotting.style import (
    COLUMN_WIDTH_IN,
    apply_style,
    line_style,
    read_manifest,
    scheme_order,
)
from uavsim.registry import SCHEME_META, SchemeMeta
from uavsim.result_files import read_result_csv, read_result_json

SUMMARY_REQUIRED = ["x", "scheme", "n_seeds", "mean", "ci_low", "ci_high"]
MS = 3.5  # marker size
SEEDS_BAR = {"capsize": 2, "elinewidth": 0.9}  # ≥ 2 seeds: over seeds and episodes
EPISODES_BAR = {"capsize": 0, "elinewidth": 0.5}  # one seed: over episodes only
GREY = "0.35"  # the legend's key to the marks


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
    interval (NaN when the summary file is missing or older than the CSV), ``learns``
    (True, False, or None when no run folder says) and ``meta`` (the scheme's
    :class:`~uavsim.registry.SchemeMeta`); schemes in legend order."""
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
    learns, metas = _recorded(csv, df)
    out = out.assign(
        learns=out["scheme"].map(learns).astype(object),
        meta=out["scheme"].map(metas).astype(object),
    )
    order = {s: scheme_order(s, m) for s, m in metas.items()}
    return out.sort_values(
        ["scheme", "x"], key=lambda c: c.map(order) if c.name == "scheme" else c
    ).reset_index(drop=True)


def _recorded(csv: Path, df: pd.DataFrame) -> tuple[dict[str, bool | None], dict[str, SchemeMeta]]:
    """Per scheme, from the manifest of its first run folder in the CSV: whether it
    learns (``algo``: None for a scheme without training; None when no folder is at
    hand), and its metadata (:meth:`~uavsim.registry.SchemeMetas.get`)."""
    learns: dict[str, bool | None] = {}
    metas: dict[str, SchemeMeta] = {}
    for scheme, rows in df.groupby("scheme"):
        run = csv.parent / str(rows["run_dir"].iloc[0]) if "run_dir" in rows else None
        manifest = read_manifest(run)  # read once for both
        metas[scheme] = SCHEME_META.get(scheme, manifest)
        learns[scheme] = None if manifest is None else manifest.get("algo") is not None
    return learns, metas


def _seeds_label(n: pd.Series) -> str:
    if n.empty:  # a partial sweep: this series has no finished run yet
        return "no runs yet"
    lo, hi = int(n.min()), int(n.max())
    return f"n={lo}" if lo == hi else f"n={lo}–{hi}"


def _marks(ax, x: np.ndarray, g: pd.DataFrame, joined: bool) -> None:
    """One scheme's points (``g``) at positions ``x``: the means, joined by its line if
    ``joined``, with filled marks and solid bars where ≥ 2 seeds give an interval over
    seeds and episodes, hollow marks and thin bars where one seed gives one over
    episodes only."""
    meta: SchemeMeta = g["meta"].iloc[0]
    color, marker = meta.colour, meta.marker
    mean, low, high = (g[c].to_numpy(float) for c in ("mean", "low", "high"))
    if joined:
        ax.plot(x, mean, color=color, ls=line_style(meta), lw=1.0, zorder=2)
    for many in (True, False):
        sel = (g["n"].to_numpy() >= 2) == many
        if not sel.any():
            continue
        yerr = np.abs(np.nan_to_num([mean[sel] - low[sel], high[sel] - mean[sel]]))
        ax.errorbar(
            x[sel], mean[sel], yerr=yerr, ls="none", color=color, marker=marker, ms=MS,
            mfc=color if many else "white", mec=color, zorder=3,
            **(SEEDS_BAR if many else EPISODES_BAR),
        )  # fmt: skip


def _scheme_key(scheme: str, g: pd.DataFrame, joined: bool) -> Line2D:
    """The legend entry of a scheme: its colour, marker (filled if it has any point
    with ≥ 2 seeds) and line, and its seeds per point."""
    meta: SchemeMeta = g["meta"].iloc[0]
    color = meta.colour
    filled = bool((g["n"] >= 2).any())
    return Line2D(
        [], [], color=color, marker=meta.marker, ms=MS, mfc=color if filled else "white",
        ls=line_style(meta) if joined else "none", lw=1.0,
        label=f"{scheme} ({_seeds_label(g['n'])})",
    )  # fmt: skip


def _mark_keys(agg: pd.DataFrame) -> list[Line2D]:
    """The legend's key to filled and hollow marks, for those the figure has."""
    keys = []
    if (agg["n"] >= 2).any():
        keys.append(Line2D([], [], color=GREY, marker="o", ms=MS, ls="none",
                           label="filled: n ≥ 2, bar over seeds and episodes"))  # fmt: skip
    if (agg["n"] == 1).any():
        keys.append(Line2D([], [], color=GREY, marker="o", ms=MS, mfc="white", ls="none",
                           label="hollow: n = 1, bar over episodes only"))  # fmt: skip
    return keys


def _names(schemes: list[str], one: str, many: str) -> str:
    """E.g. "ddpg learns", "fixed, random learn": the names with the verb agreeing."""
    return f"{', '.join(schemes)} {one if len(schemes) == 1 else many}"


def one_seed_note(agg: pd.DataFrame) -> str:
    """What n = 1 means, for each kind of scheme with one seed somewhere in ``agg``."""
    ones = agg[agg["n"] == 1].drop_duplicates("scheme")
    if ones.empty:
        return ""
    free = ones.loc[ones["learns"] == False, "scheme"].tolist()  # noqa: E712 (None: unknown)
    learned = ones.loc[ones["learns"] == True, "scheme"].tolist()  # noqa: E712
    unknown = ones.loc[ones["learns"].isna(), "scheme"].tolist()
    parts = []
    if free:
        parts.append(
            f"{_names(free, 'learns', 'learn')} nothing, so the training seed does not matter"
        )
    if learned:
        parts.append(
            f"{_names(learned, 'learns', 'learn')}, and one seed's interval over episodes only "
            "understates the seed-to-seed spread"
        )
    if unknown:
        parts.append(
            f"for {', '.join(unknown)}: a learning-free scheme does not depend on the "
            "training seed; a learned one's interval over episodes only understates the "
            "seed-to-seed spread"
        )
    return "n = 1: " + "; ".join(parts)


def _note(agg: pd.DataFrame, line_styles: bool) -> str:
    """The footnote: n, the bars, what n = 1 means, and the line styles."""
    bars = (
        "bars: 95 % intervals"
        if agg["low"].notna().any()
        else "no intervals (the summary file is missing or older than the CSV)"
    )
    parts = [f"n: training seeds per point; {bars}", one_seed_note(agg)]
    roles = agg.drop_duplicates("scheme").set_index("scheme")["meta"].map(lambda m: m.role)
    if line_styles and (roles == "beyond").any():
        parts.append("dashed: beyond the paper")
    if line_styles and (refs := roles.index[roles == "reference"].tolist()):
        parts.append(f"dotted: {', '.join(sorted(refs))} actions")
    return "; ".join(p for p in parts if p)


def _y_limits(ax, agg: pd.DataFrame, from_zero: bool) -> None:
    """A y range that shows every mean and interval whole, with a margin; from 0 if
    ``from_zero``."""
    values = agg[["mean", "low", "high"]].to_numpy(float)
    lo, hi = np.nanmin(values), np.nanmax(values)
    pad = max(0.08 * (hi - lo), 0.01)
    ax.set_ylim(0.0 if from_zero else lo - pad, hi + pad)


def _legend(ax, handles: list | None, note: str) -> None:
    """The legend (of ``handles``, else of the labelled artists) under the axes' tick
    labels and x label, titled by the footnote."""
    fig = ax.figure
    fig.draw_without_rendering()  # where the tick labels and x label end
    bottom = ax.get_tightbbox(fig.canvas.get_renderer()).y0
    below = ax.transAxes.inverted().transform((0, bottom))[1] - 0.03
    handles = handles or ax.get_legend_handles_labels()[0]
    legend = ax.legend(
        handles=handles,
        loc="upper center",
        bbox_to_anchor=(0.5, below),
        ncol=3 if len(handles) > 4 else 2,
        fontsize=6,
        frameon=False,
        title=textwrap.fill(note, 100, break_on_hyphens=False),  # a column figure wide
        title_fontsize=6,
    )
    legend.get_title().set_multialignment("center")


def sweep_figure(root: Path, spec: FigureSpec) -> plt.Figure:
    """Mean satisfaction vs x for every scheme, joined by its line; bars: the 95 %
    interval of each point (over seeds and episodes, or over episodes only for one
    seed, drawn apart)."""
    csv = root / "sweeps" / f"{spec.sweep}.csv"
    agg = point_means(csv)
    apply_style()
    fig, ax = plt.subplots(figsize=(COLUMN_WIDTH_IN, 2.4))
    keys = []
    for scheme, g in agg.groupby("scheme", sort=False):
        _marks(ax, g["x"].to_numpy(float), g, joined=True)
        keys.append(_scheme_key(scheme, g, joined=True))
    xs = np.sort(agg["x"].unique())
    if len(xs) <= 8:
        ax.set_xticks(xs, [f"{x:g}" for x in xs])
    elif spec.integer_x:
        ax.xaxis.get_major_locator().set_params(integer=True)
    ax.set_xlabel(spec.xlabel or "x")
    ax.set_ylabel("mean user satisfaction")
    ax.set_title(spec.title)
    _y_limits(ax, agg, from_zero=True)
    ax.grid(alpha=0.3)
    note = "; ".join(p for p in (_note(agg, line_styles=True), sweep_budget(csv)) if p)
    _legend(ax, keys + _mark_keys(agg), note)
    return fig


def sweep_budget(csv: Path) -> str:
    """The budget at which the sweep compares its learned schemes, DDPG's update ratio,
    and how many runs of each learned scheme had not plateaued
    (:func:`uavsim.analysis.budgets.budget_note`)."""
    df = read_result_csv(csv, ["x", "scheme", "seed"], sweep_command_hint(csv))
    if "run_dir" not in df.columns:  # a table without its run folders: nothing to read
        return ""
    return budget_note(learned_runs(csv, df))


def study_figure(root: Path, name: str, meta: dict) -> plt.Figure:
    """A study (a sweep file of ``points:``): one labelled category per point on the x
    axis (its ``label`` in ``NAME.json``, else its x), each scheme's mean as a marker
    with its interval, not joined (the points are separate changes); titled by the
    study's ``title``; the y range shows every interval."""
    agg = point_means(root / "sweeps" / f"{name}.csv")
    labels = {float(p["x"]): p.get("label") for p in meta.get("points") or []}
    xs = np.sort(agg["x"].unique())
    ticks = [labels.get(float(x)) or f"x = {x:g}" for x in xs]
    schemes = list(dict.fromkeys(agg["scheme"]))
    apply_style()
    width = max(COLUMN_WIDTH_IN, 0.45 * len(xs) * max(len(schemes), 1) ** 0.5 + 1.0)
    fig, ax = plt.subplots(figsize=(width, 2.4))
    keys = []
    for j, scheme in enumerate(schemes):
        g = agg[agg["scheme"] == scheme]
        offset = 0.5 * (j - (len(schemes) - 1) / 2) / max(len(schemes), 1)
        _marks(ax, np.searchsorted(xs, g["x"].to_numpy()) + offset, g, joined=False)
        keys.append(_scheme_key(scheme, g, joined=False))
    tilt = max(map(len, ticks)) * len(xs) > 60  # long labels: slanted
    ax.set_xticks(np.arange(len(xs)), ticks)
    if tilt:
        plt.setp(ax.get_xticklabels(), rotation=30, ha="right", rotation_mode="anchor")
    ax.set_xlim(-0.6, len(xs) - 0.4)
    ax.set_xlabel(meta.get("label") or "point")
    ax.set_ylabel("mean user satisfaction")
    ax.set_title(meta.get("title") or name)
    _y_limits(ax, agg, from_zero=False)
    ax.grid(alpha=0.3, axis="y")
    _legend(ax, keys + _mark_keys(agg), _note(agg, line_styles=False))
    return fig


def any_sweep(root: Path, name: str) -> plt.Figure:
    """Any sweep's CSV (say of your own sweep file), labelled from its ``NAME.json``: a
    sweep of ``points:`` (no ``key``) as a study figure, else as a sweep figure."""
    path = root / "sweeps" / f"{name}.json"
    meta = read_result_json(path) if path.is_file() else {}
    if not isinstance(meta, dict):
        raise UserError(f"{path} is corrupted (not a JSON object); rerun the sweep")
    if "key" in meta and meta["key"] is None:
        return study_figure(root, name, meta)
    return sweep_figure(root, any_sweep_figure(name, meta.get("label", "x")))


def spectrum_study(root: Path, spec: FigureSpec) -> plt.Figure:
    """Beyond the paper: each scheme's satisfaction with orthogonal vs shared spectrum
    (default point), mean over seeds with its 95 % interval (thin and capless for one
    seed: over episodes only)."""
    agg = point_means(root / "sweeps" / f"{spec.sweep}.csv")
    schemes = list(dict.fromkeys(agg["scheme"]))
    apply_style()
    fig, ax = plt.subplots(figsize=(COLUMN_WIDTH_IN, 2.4))
    width = 0.38
    for j, (x, label) in enumerate(((0, "orthogonal"), (1, "shared"))):
        g = agg[agg["x"] == x].set_index("scheme").reindex(schemes)
        pos = np.arange(len(schemes)) + (j - 0.5) * width
        ax.bar(pos, g["mean"], width, label=f"{label} ({_seeds_label(g['n'].dropna())})",
               color=("#4c72b0", "#dd8452")[j])  # fmt: skip
        for many in (True, False):
            sel = ((g["n"] >= 2) == many).to_numpy() & g["low"].notna().to_numpy()
            yerr = [(g["mean"] - g["low"])[sel], (g["high"] - g["mean"])[sel]]
            if sel.any():
                ax.errorbar(pos[sel], g["mean"][sel], yerr=yerr, ls="none", color="k",
                            **(SEEDS_BAR if many else EPISODES_BAR))  # fmt: skip
    ax.set_xticks(np.arange(len(schemes)), schemes, rotation=20)
    ax.set_xlabel("scheme")
    ax.set_ylabel("mean user satisfaction")
    ax.set_title(spec.title)
    _y_limits(ax, agg, from_zero=True)
    ax.grid(alpha=0.3, axis="y")
    note = _note(agg, line_styles=False).replace(
        "bars: 95 % intervals", "error bars: 95 % intervals (thin, capless: n = 1)"
    )
    note = "; ".join(p for p in (note, sweep_budget(root / "sweeps" / f"{spec.sweep}.csv")) if p)
    _legend(ax, None, note)
    return fig
