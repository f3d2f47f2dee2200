"""``uavsim plot FIGURE``: draw a paper figure from result files only."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from uavsim.cli.common import complete_preset, user_errors

# The figure names, without importing matplotlib (shell completion, help); a test checks
# that they match figure_registry().
FIGURES = ("fig4a", "fig4b", "fig5", "fig6", "fig7", "fig8", "fig9", "fig10", "fig11", "spectrum")


def complete_figure(incomplete: str) -> list[str]:
    return [n for n in (*FIGURES, "all", "diagnostics") if n.startswith(incomplete)]


def figure_registry() -> dict:
    from uavsim.plotting import sweep_figures as sf
    from uavsim.plotting import training_figures as tf

    return {
        "fig4a": (lambda root: tf.fig4a(root / "runs"), "satisfaction vs training steps"),
        "fig4b": (lambda root: tf.fig4b(root / "runs"), "proposed over several seeds"),
        "fig5": (sf.fig5, "satisfaction vs number of UAVs"),
        "fig6": (sf.fig6, "satisfaction vs number of UDs"),
        "fig7": (sf.fig7, "satisfaction vs antennas"),
        "fig8": (sf.fig8, "satisfaction vs P_max"),
        "fig9": (sf.fig9, "satisfaction vs obstacle height"),
        "fig10": (sf.fig10, "satisfaction vs rectangular obstacles"),
        "fig11": (lambda root: tf.fig11(root / "runs"), "3-D trajectories, proposed vs pure-ppo"),
        "spectrum": (sf.spectrum_study, "study: orthogonal vs shared spectrum"),
    }


def plot_command(
    figure: Annotated[
        str,
        typer.Argument(
            help="fig4a, fig4b, fig5 … fig11, spectrum, all, or any sweep's name "
            "(draws RESULTS/sweeps/NAME.csv, e.g. of your own sweep file); "
            "diagnostics RUN… draws the runs' training metrics (RUN/diagnostics.csv).",
            autocompletion=complete_figure,
        ),
    ],
    runs: Annotated[
        list[Path] | None,
        typer.Argument(help="diagnostics only: run folders.", show_default=False),
    ] = None,
    preset: Annotated[
        str,
        typer.Option(
            "--preset", "-p", help="Which results to draw.", autocompletion=complete_preset
        ),
    ] = "quick",
    results: Annotated[
        Path | None, typer.Option(help="Results folder; default results/PRESET.")
    ] = None,
    out: Annotated[
        Path | None,
        typer.Option(
            help="Figure folder; default figures/PRESET. diagnostics: a file or folder, "
            "default RUN/diagnostics.png."
        ),
    ] = None,
) -> None:
    """Draw a figure (PNG + PDF) from result files; no training or simulation runs.

    Example: uavsim plot fig4a --preset quick   (reads results/quick, writes figures/quick);
    uavsim plot diagnostics runs/proposed-s0 runs/proposed-s1 --out diag.png
    """
    with user_errors():
        from uavsim.errors import UserError
        from uavsim.plotting.style import save_figure
        from uavsim.plotting.sweep_figures import any_sweep

        if figure == "diagnostics":  # run folders, not a results folder
            from uavsim.plotting.diagnostics import diagnostics_figure, diagnostics_out

            dest = diagnostics_out(runs or [], out)
            paths = save_figure(diagnostics_figure(runs or []), dest)
            typer.echo("wrote " + ", ".join(str(p) for p in paths))
            return
        if runs:
            raise UserError(f"only `plot diagnostics` takes run folders, not {figure!r}")

        registry = figure_registry()
        root = results or Path("results") / preset
        names = list(registry) if figure == "all" else [figure]
        for name in names:
            if name not in registry and not (root / "sweeps" / f"{name}.csv").is_file():
                raise UserError(
                    f"unknown figure {name!r}; known: {', '.join(registry)}, all, "
                    f"or the name of a sweep CSV in {root / 'sweeps'}"
                )
        dest = out or Path("figures") / preset
        skipped = []
        for name in names:
            draw = registry[name][0] if name in registry else (lambda r, n=name: any_sweep(r, n))
            try:
                paths = save_figure(draw(root), dest / f"{name}.png")
            except UserError as exc:
                if figure != "all":
                    raise
                skipped.append(f"skipped {name}: {exc}")  # `all` draws what results allow
                continue
            typer.echo("wrote " + ", ".join(str(p) for p in paths))
        if skipped and len(skipped) == len(names):
            raise UserError(f"no figure could be drawn from {root}; run a sweep or train first")
        for line in skipped:
            typer.secho(line, err=True, fg=typer.colors.YELLOW)
