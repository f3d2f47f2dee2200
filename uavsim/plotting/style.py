"""Shared matplotlib set-up: headless backend, a paper-column style, PNG + PDF output."""

from __future__ import annotations

import zlib
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from uavsim.result_files import atomic_write

COLUMN_WIDTH_IN = 3.5  # IEEE single column

URGENCY_COLORS = ("#4c9be8", "#f2a541", "#d64545", "#7d5ba6", "#3aa17e")
# The one (colour, marker) of each scheme, in every figure; also the order in which
# figures list the schemes. A scheme not in it (a plugin) gets :func:`scheme_style`'s
# fallback, whose colours are none of these.
SCHEME_STYLES: dict[str, tuple[str, str | tuple[int, int, int]]] = {
    "proposed": ("#d62728", "o"),
    "pure-ppo": ("#1f77b4", "s"),
    "ddpg": ("#2ca02c", "D"),
    "fixed": ("#7f7f7f", "^"),
    "equal-bf": ("#9467bd", "v"),
    "heuristic": ("#ff7f0e", "<"),
    "proposed-sat": ("#17becf", ">"),
    "proposed-shared": ("#8c564b", "p"),
    "random": ("#bcbd22", "h"),
    "heuristic-sat": ("#000000", "H"),
    "residual-sat": ("#e377c2", "d"),
    "plan-search": ("#006d2c", "8"),
    "shared-sat": ("#98df8a", (5, 0, 180)),  # a pentagon, point down
}
FALLBACK_COLORS = ("#aec7e8", "#ffbb78", "#ff9896", "#c49c94", "#f7b6d2", "#dbdb8d",
                   "#9edae5", "#393b79", "#843c39", "#7b4173", "#637939", "#8c6d31")  # fmt: skip
# markers with an inside, so that a hollow one (one seed) is told from a filled one
FALLBACK_MARKERS = ("o", "s", "D", "^", "v", "<", ">", "p", "h", "H", "8", "d")


def scheme_style(scheme: str) -> tuple[str, str | tuple[int, int, int]]:
    """(colour, marker) of ``scheme``: its entry in SCHEME_STYLES, else one drawn from its
    name (the same in every run and figure; a colour no listed scheme wears)."""
    if scheme in SCHEME_STYLES:
        return SCHEME_STYLES[scheme]
    colour, marker = divmod(zlib.crc32(scheme.encode()), len(FALLBACK_MARKERS))
    return FALLBACK_COLORS[colour % len(FALLBACK_COLORS)], FALLBACK_MARKERS[marker]


def scheme_order(scheme: str) -> tuple[int, str]:
    """Sort key: the listed schemes in SCHEME_STYLES' order, then the others by name."""
    order = list(SCHEME_STYLES)
    return (order.index(scheme), "") if scheme in SCHEME_STYLES else (len(order), scheme)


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


def save_figure(fig: plt.Figure, out: Path, description: str | None = None) -> list[Path]:
    """Write ``out`` as given (PNG by default) and a PDF twin; returns the paths.
    ``description``: a text both files carry (PNG Description, PDF Subject), say what
    the figure was drawn from."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    if out.suffix == "":
        out = out.with_suffix(".png")
    paths = [out]
    if out.suffix.lower() != ".pdf":
        paths.append(out.with_suffix(".pdf"))
    for path in paths:
        _atomic_savefig(fig, path, description)
    plt.close(fig)
    return paths


def _atomic_savefig(fig: plt.Figure, path: Path, description: str | None) -> None:
    """A killed ``plot`` never leaves a truncated figure in place of a good one."""
    fmt = path.suffix.lstrip(".").lower()
    meta: dict[str, str | None] | None = None
    if fmt == "pdf":  # no creation date: the same result files redraw byte-identical PDFs
        meta = {"CreationDate": None, **({"Subject": description} if description else {})}
    elif fmt == "png" and description:
        meta = {"Description": description}
    atomic_write(path, lambda tmp: fig.savefig(tmp, format=fmt, metadata=meta))


def figure_description(path: Path) -> str | None:
    """The ``description`` that :func:`save_figure` wrote into a PNG (None: none)."""
    from PIL import Image

    with Image.open(path) as img:
        return img.info.get("Description")
