"""Shared matplotlib set-up: headless backend, a paper-column style, PNG + PDF output."""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from uavsim.registry import SCHEME_META, Marker, SchemeMeta
from uavsim.result_files import RunFolder, atomic_write

COLUMN_WIDTH_IN = 3.5  # IEEE single column

URGENCY_COLORS = ("#4c9be8", "#f2a541", "#d64545", "#7d5ba6", "#3aa17e")


# Each scheme wears one colour and marker in every figure, and figures list the schemes
# in one order: its SchemeMeta (``Scheme.meta``), as its run folders' manifests record it,
# else the registered scheme's (files from before the record), else drawn from its name.
def read_manifest(run_dir: Path | None) -> dict | None:
    """The manifest of the run folder ``run_dir``; None without a folder, or if it is
    missing or unreadable (a figure then draws without what it records)."""
    if run_dir is None:
        return None
    try:
        manifest = json.loads(RunFolder(run_dir).manifest.read_text())
    except (OSError, ValueError):
        return None
    return manifest if isinstance(manifest, dict) else None


def run_meta(scheme: str, run_dir: Path | None = None) -> SchemeMeta:
    """``scheme``'s metadata as the manifest of its run folder ``run_dir`` records it
    (:meth:`~uavsim.registry.SchemeMetas.get`)."""
    return SCHEME_META.get(scheme, read_manifest(run_dir))


def scheme_style(scheme: str, run_dir: Path | None = None) -> tuple[str, Marker]:
    """(colour, marker) of ``scheme`` (:func:`run_meta`)."""
    meta = run_meta(scheme, run_dir)
    return meta.colour or "", meta.marker or "o"  # complete: both are set


def scheme_order(scheme: str, meta: SchemeMeta | None = None) -> tuple[int, int, str]:
    """Sort key: the schemes with a legend order by it, then the others by name."""
    meta = meta or run_meta(scheme)
    return (0, meta.order, "") if meta.order is not None else (1, 0, scheme)


def line_style(meta: SchemeMeta) -> str:
    """Solid for the paper's schemes, dotted for a reference, dashed beyond the paper."""
    return {"proposed": "-", "baseline": "-", "reference": ":"}.get(meta.role, "--")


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
