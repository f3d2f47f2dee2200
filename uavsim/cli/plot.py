"""``uavsim plot FIGURE``: draw a paper figure from result files only."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from uavsim.cli.common import complete_preset, figures_dir, user_errors


def complete_figure(incomplete: str) -> list[str]:
    from uavsim.plotting.registry import figure_names  # names only: no matplotlib

    return [n for n in (*figure_names(), "all", "diagnostics") if n.startswith(incomplete)]


def sweep_csv_names(root: Path) -> list[str]:
    """The sweeps with a CSV in ``root/sweeps`` (``NAME.csv``, not its summary tables)."""
    return sorted(
        p.stem
        for p in (root / "sweeps").glob("*.csv")
        if not p.stem.endswith((".summary", ".paired"))
    )


def cpu_time(seconds: float) -> str:
    """E.g. "3.3 CPU-hours", "50 CPU-minutes", "22 CPU-seconds"."""
    if seconds >= 3600:
        return f"{seconds / 3600:.1f} CPU-hours"
    if seconds >= 120:
        return f"{seconds / 60:.0f} CPU-minutes"
    n = max(round(seconds), 1)
    return f"{n} CPU-second" if n == 1 else f"{n} CPU-seconds"


def missing_sweep_hint(figure: str, sweep: str, root: Path, preset: str) -> str:
    """What to run for a sweep figure whose CSV is missing, with its CPU time from the
    same estimate as ``--dry-run``, and the smoke preset for a first look."""
    from uavsim.errors import UserError
    from uavsim.runner.sweep_run import SweepRun

    def cost(p: str, r: Path) -> str:
        try:
            return cpu_time(SweepRun.of_sweep(sweep, p, r).cost().total(workers=2))
        except UserError:  # e.g. an unknown preset: the hint still names the command
            return "unknown CPU time"

    default = root == Path("results") / preset
    where = f"--preset {preset}" + ("" if default else f" --results {root}")
    hint = (
        f"missing {root / 'sweeps' / (sweep + '.csv')}; run `uavsim sweep {sweep} {where}` "
        f"(about {cost(preset, root)} by --dry-run)"
    )
    if preset != "smoke":
        hint += (
            f", or for a first look `uavsim sweep {sweep} --preset smoke && uavsim plot "
            f"{figure} --preset smoke` (about {cost('smoke', Path('results/smoke'))}; its "
            "numbers mean nothing)"
        )
    return hint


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
        typer.Argument(metavar="RUN", help="diagnostics only: run folders.", show_default=False),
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
            help="Figure folder; default figures/PRESET, or RESULTS/figures with --results. "
            "diagnostics: a file or folder, "
            "default RUN/diagnostics.png."
        ),
    ] = None,
) -> None:
    """Draw a figure (PNG + PDF) from result files; no training or simulation runs.

    Example: uavsim plot fig4a --preset quick   (reads results/quick, writes figures/quick);
    uavsim plot diagnostics runs/proposed-s0 runs/proposed-s1 --out diag.png
    """
    with user_errors():
        from uavsim.errors import UserError, suggestion
        from uavsim.plotting.registry import figure_names, get_figure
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

        root = results or Path("results") / preset
        names = figure_names() if figure == "all" else [figure]
        for name in names:
            if get_figure(name) is None and not (root / "sweeps" / f"{name}.csv").is_file():
                known = [*figure_names(), "all", "diagnostics", *sweep_csv_names(root)]
                raise UserError(
                    f"unknown figure {name!r}{suggestion(name, known)}; known: "
                    f"{', '.join(figure_names())}, all, or the name of a sweep CSV in "
                    f"{root / 'sweeps'}"
                )
        spec = get_figure(figure)
        if spec and spec.sweep and not (root / "sweeps" / f"{spec.sweep}.csv").is_file():
            raise UserError(missing_sweep_hint(figure, spec.sweep, root, preset))
        dest = out or figures_dir(results, preset)
        skipped = []
        for name in names:
            spec = get_figure(name)
            draw = spec.draw if spec else (lambda r, n=name: any_sweep(r, n))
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
