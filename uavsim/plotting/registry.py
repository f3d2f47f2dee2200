"""The one list of figures that ``uavsim plot`` and ``uavsim reproduce`` draw.

Importing this module does not import matplotlib (shell completion, ``--help`` and the
sweep-file check use the names); :meth:`FigureSpec.draw` imports the drawing module.
A new figure is a drawing function ``f(root, spec) -> Figure`` that reads the results
folder ``root`` only, and a :class:`FigureSpec` of it: a built-in one is an entry of
:data:`FIGURES`; a plugin's is registered by :func:`register_figure` from its own module,
or declared as an entry point of the group ``uavsim.figures`` (a FigureSpec, or a module
that registers its figures on import), loaded when the figures are first listed.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from importlib.metadata import EntryPoint, entry_points
from pathlib import Path
from typing import Any


@dataclass(frozen=True)
class FigureSpec:
    name: str
    title: str  # what the figure shows, in its title (mathtext allowed)
    # "module:function" (imported when drawn) or the function, called as function(root, spec)
    draw_with: str | Callable[[Path, FigureSpec], Any]
    sweep: str | None = None  # the sweep CSV it reads, RESULTS/sweeps/SWEEP.csv
    xlabel: str = ""  # sweep figures: the x axis
    integer_x: bool = False  # sweep figures: x takes integer values only

    @property
    def reads_runs(self) -> bool:
        """Drawn from RESULTS/runs (the default scenario), not from a sweep."""
        return self.sweep is None

    def draw(self, root: Path) -> Any:
        if callable(self.draw_with):
            return self.draw_with(Path(root), self)
        module, func = self.draw_with.split(":")
        return getattr(importlib.import_module(module), func)(Path(root), self)


_TRAINING = "uavsim.plotting.training_figures"
_SWEEP = "uavsim.plotting.sweep_figures:sweep_figure"


def _sweep(name: str, sweep: str, what: str, integer: bool, unit: str = "") -> FigureSpec:
    title = f"Fig. {name.removeprefix('fig')}: satisfaction vs {what}"
    return FigureSpec(name, title, _SWEEP, sweep, what + unit, integer)


# the built-in figures, in the order `plot all` and `reproduce` draw them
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
PLUGIN_GROUP = "uavsim.figures"
_REGISTERED: dict[str, FigureSpec] = {}
_plugins_loaded = False


def register_figure(spec: FigureSpec) -> FigureSpec:
    """Add a plugin's figure (``uavsim plot NAME``, ``plot all``, ``reproduce``); a
    sweep figure's name may then be a sweep file's ``figure:``. Registering a name again
    replaces it (a reloaded plugin module); a built-in name is refused."""
    if any(f.name == spec.name for f in FIGURES):
        raise ValueError(f"figure {spec.name!r} is built in")
    _REGISTERED[spec.name] = spec
    return spec


def unregister_figure(name: str) -> None:
    """Forget a registered figure (a test's plugin, cleaning up)."""
    _REGISTERED.pop(name, None)


def load_plugins(found: Iterable[EntryPoint] | None = None) -> list[str]:
    """Load the entry points of :data:`PLUGIN_GROUP` (installed ones by default): each
    names a FigureSpec, registered here, or a module that registers its own."""
    global _plugins_loaded
    _plugins_loaded = True
    found = list(entry_points(group=PLUGIN_GROUP) if found is None else found)
    for ep in found:
        loaded = ep.load()
        if isinstance(loaded, FigureSpec):
            register_figure(loaded)
    return [ep.name for ep in found]


def figures() -> tuple[FigureSpec, ...]:
    """Every figure: the built-in ones, then the registered ones (plugins loaded first)."""
    if not _plugins_loaded:
        load_plugins()
    return (*FIGURES, *_REGISTERED.values())


def figure_names() -> list[str]:
    return [f.name for f in figures()]


def sweep_figure_names() -> list[str]:
    """The figures a sweep file's ``figure:`` may name: those drawn from a sweep."""
    return [f.name for f in figures() if f.sweep is not None]


def get_figure(name: str) -> FigureSpec | None:
    return next((f for f in figures() if f.name == name), None)


def any_sweep_figure(name: str, xlabel: str) -> FigureSpec:
    """A figure of any sweep CSV (say of your own sweep file), titled by its name."""
    return FigureSpec(name, name, _SWEEP, name, xlabel)
