"""Shared matplotlib set-up: headless backend, a paper-column style, PNG + PDF output."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from uavsim.result_files import atomic_write

COLUMN_WIDTH_IN = 3.5  # IEEE single column

URGENCY_COLORS = ("#4c9be8", "#f2a541", "#d64545", "#7d5ba6", "#3aa17e")
SCHEME_COLORS = {
    "proposed": "#d62728",
    "pure-ppo": "#1f77b4",
    "ddpg": "#2ca02c",
    "fixed": "#7f7f7f",
    "equal-bf": "#9467bd",
    "heuristic": "#ff7f0e",
    "proposed-sat": "#17becf",
    "proposed-shared": "#8c564b",
    "random": "#bcbd22",
    "heuristic-sat": "#000000",
    "residual-sat": "#e377c2",
    "plan-search": "#006d2c",
    "shared-sat": "#98df8a",
    "equal-ones": "#c5b0d5",
}


def apply_style() -> None:
    plt.rcParams.update(
        {
            "font.size": 8,
            "axes.titlesize": 8,
            "axes.labelsize": 8,
            "legend.fontsize": 7,
            "xtick.labelsize": 7,
            "ytick.labelsize": 7,
            "lines.linewidth": 1.2,
            "figure.dpi": 150,
            "savefig.dpi": 300,
            "savefig.bbox": "tight",
        }
    )


def save_figure(fig: plt.Figure, out: Path) -> list[Path]:
    """Write ``out`` as given (PNG by default) and a PDF twin; returns the paths."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    if out.suffix == "":
        out = out.with_suffix(".png")
    paths = [out]
    if out.suffix.lower() != ".pdf":
        paths.append(out.with_suffix(".pdf"))
    for path in paths:
        _atomic_savefig(fig, path)
    plt.close(fig)
    return paths


def _atomic_savefig(fig: plt.Figure, path: Path) -> None:
    """A killed ``plot`` never leaves a truncated figure in place of a good one."""
    fmt = path.suffix.lstrip(".").lower()
    # no creation date in PDFs: the same result files redraw byte-identical figures
    meta = {"CreationDate": None} if fmt == "pdf" else None
    atomic_write(path, lambda tmp: fig.savefig(tmp, format=fmt, metadata=meta))
