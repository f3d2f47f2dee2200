"""The one list of figures that ``uavsim plot`` and ``uavsim reproduce`` draw.

Importing this module does not import matplotlib (shell completion, ``--help`` and the
sweep-file check use the names); :meth:`FigureSpec.draw` imports the drawing module.
A new figure is one more entry: a drawing function ``f(root, spec) -> Figure`` that reads
the results folder ``root`` only.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from pathlib import Path
from typing import Any


@dataclass(frozen=True)
class FigureSpec:
    name: str
    title: str  # what the figure shows, in its title (mathtext allowed)
    draw_with: str  # "module:function", called as function(root, spec)
    sweep: str | None = None  # the sweep CSV it reads, RESULTS/sweeps/SWEEP.csv
    xlabel: str = ""  # sweep figures: the x axis
    integer_x: bool = False  # sweep figures: x takes integer values only

    @property
    def reads_runs(self) -> bool:
        """Drawn from RESULTS/runs (the default scenario), not from a sweep."""
        return self.sweep is None

    def draw(self, root: Path) -> Any:
        module, func = self.draw_with.split(":")
        return getattr(importlib.import_module(module), func)(Path(root), self)


_TRAINING = "uavsim.plotting.training_figures"
_SWEEP = "uavsim.plotting.sweep_figures:sweep_figure"


def _sweep(name: str, sweep: str, what: str, integer: bool, unit: str = "") -> FigureSpec:
    title = f"Fig. {name.removeprefix('fig')}: satisfaction vs {what}"
    return FigureSpec(name, title, _SWEEP, sweep, what + unit, integer)


FIGURES: tuple[FigureSpec, ...] = (
    FigureSpec("fig4a", "Fig. 4a: satisfaction vs training steps", f"{_TRAINING}:fig4a"),
    FigureSpec("fig4b", "Fig. 4b: proposed, one curve per training seed", f"{_TRAINING}:fig4b"),
    _sweep("fig5", "uav-count", "number of UAVs $N$", True),
    _sweep("fig6", "ud-count", "number of UDs $K$", True),
    _sweep("fig7", "antennas", "antennas per UAV $N_r$", True),
    _sweep("fig8", "power", "transmit power per UAV $P_{\\max}$", False, " (dBm)"),
    _sweep("fig9", "obstacle-height", "obstacle height $H_{\\mathrm{obs}}$", False, " (m)"),
    _sweep("fig10", "rect-count", "rectangular obstacles $J$", True),
    FigureSpec("fig11", "Fig. 11: trajectories of one evaluation episode", f"{_TRAINING}:fig11"),
    FigureSpec(
        "spectrum",
        "Study: satisfaction with orthogonal vs shared spectrum",
        "uavsim.plotting.sweep_figures:spectrum_study",
        "spectrum",
    ),
)
FIGURE_NAMES: tuple[str, ...] = tuple(f.name for f in FIGURES)
SWEEP_FIGURE_NAMES: tuple[str, ...] = tuple(f.name for f in FIGURES if f.sweep is not None)


def get_figure(name: str) -> FigureSpec | None:
    return next((f for f in FIGURES if f.name == name), None)


def any_sweep_figure(name: str, xlabel: str) -> FigureSpec:
    """A figure of any sweep CSV (say of your own sweep file), titled by its name."""
    return FigureSpec(name, name, _SWEEP, name, xlabel)
