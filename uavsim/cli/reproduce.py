"""``uavsim reproduce --preset P``: every run, table and figure of a preset, end to end."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

import typer

from uavsim.cli.common import (
    AllowDirtyOpt,
    ConfigOpt,
    RestartUnfinishedOpt,
    SetOpt,
    check_batch_options,
    complete_preset,
    figures_dir,
    user_errors,
)


def reproduce_command(
    preset: Annotated[
        str,
        typer.Option(
            "--preset", "-p", help="smoke, quick or paper.", autocompletion=complete_preset
        ),
    ] = "smoke",
    workers: Annotated[int, typer.Option(help="Parallel worker processes.")] = 2,
    backend: Annotated[
        Literal["local", "ray"],
        typer.Option(help="local pool or Ray (e.g. --preset paper on a cluster)."),
    ] = "local",
    ray_address: Annotated[str | None, typer.Option(help="Ray cluster, e.g. auto.")] = None,
    results: Annotated[Path | None, typer.Option(help="Default results/PRESET.")] = None,
    figures: Annotated[
        Path | None, typer.Option(help="Default figures/PRESET, or RESULTS/figures with --results.")
    ] = None,
    config: ConfigOpt = None,
    sets: SetOpt = None,
    dry_run: Annotated[
        bool, typer.Option("--dry-run", help="Only print the number of runs and CPU time.")
    ] = False,
    part: Annotated[
        str,
        typer.Option(
            help="all, default (Figs. 4, 11 and the table) or sweeps (Figs. 5–10).",
            autocompletion=lambda incomplete: [
                p for p in ("all", "default", "sweeps") if p.startswith(incomplete)
            ],
        ),
    ] = "all",
    allow_dirty: AllowDirtyOpt = False,
    restart_unfinished: RestartUnfinishedOpt = False,
) -> None:
    """Reproduce a preset: every run, the table, Figs. 4–11 and claims.md.

    Trains and evaluates every scheme on the default scenario and over every sweep, then
    writes results/PRESET/evaluation.{csv,md}, the sweep CSVs, figures/PRESET/ and
    results/PRESET/claims.md. Finished runs are skipped, so an interrupted call resumes;
    with --restart-unfinished its unfinished runs train again from step 0.

    Example: uavsim reproduce --preset smoke   (about 2 minutes on 2 cores);
    uavsim reproduce --preset quick --dry-run   (runs and CPU time, nothing is run);
    uavsim reproduce --preset paper --backend ray --ray-address auto   (on a Ray cluster)
    """
    with user_errors():
        from uavsim.plotting.registry import figures as registered_figures
        from uavsim.plotting.style import save_figure
        from uavsim.runner.sweep_run import SweepRun

        check_batch_options(workers, backend, ray_address, dry_run)
        root = results or Path("results") / preset
        fig_dir = figures or figures_dir(results, preset)
        batch = SweepRun.of_reproduce(preset, root, part, sets or [], config or [])
        specs, (todo, clash) = batch.specs, batch.pending()
        if clash and not dry_run:
            batch.todo()  # raises, naming the first folder and the differing key
        cost = batch.cost(todo)
        unique = batch.shared()[0]
        shared = len(specs) - len(unique)
        typer.echo(
            f"reproduce {preset}: {len(specs)} runs ({len(unique) - len(todo)} already done"
            + (f", {shared} shared with another sweep" if shared else "")
            + f"), about {cost.total(workers) / 60:.1f} CPU-minutes left, {workers} worker(s)"
        )
        if dry_run:
            for line in cost.lines(workers):
                typer.echo(line)
            if clash:
                typer.echo(
                    f"  {len(clash)} run folder(s) hold finished runs of another config, e.g. "
                    f"{clash[0].run_dir}: move them away before running"
                )
            return
        batch.check_provenance(allow_dirty)
        if restart_unfinished:
            batch.restart_unfinished(typer.echo)
        table = batch.run(workers, backend, ray_address, echo=typer.echo)
        for spec in registered_figures():
            if part != "all" and spec.reads_runs != (part == "default"):
                continue  # --part default draws Figs. 4 and 11, --part sweeps the others
            paths = save_figure(spec.draw(root), fig_dir / f"{spec.name}.png")
            typer.echo("wrote " + ", ".join(str(p) for p in paths))
        _write_claims(root)
        if table is not None:
            best = table.iloc[0]
            typer.echo(f"best scheme: {best['scheme']} ({best['mean_satisfaction']:.3f})")


def _write_claims(root: Path) -> None:
    """claims.md, headed by the presets its files came from (their manifests), and
    claims.csv (each verdict); a UserError, and nothing written, for a folder without
    results."""
    from uavsim.analysis.claims import claims_csv, claims_markdown, judge_all, results_presets
    from uavsim.runner.run_folder import atomic_write_text

    claims = judge_all(root)
    atomic_write_text(root / "claims.md", claims_markdown(claims, results_presets(root)))
    atomic_write_text(root / "claims.csv", claims_csv(claims))
    typer.echo(f"wrote {root}/claims.md: " + ", ".join(f"{c.cid} {c.shown}" for c in claims))


def claims_command(
    preset: Annotated[
        str,
        typer.Option(
            "--preset", "-p", help="Which results to judge.", autocompletion=complete_preset
        ),
    ] = "quick",
    results: Annotated[Path | None, typer.Option(help="Default results/PRESET.")] = None,
) -> None:
    """Judge the paper's claims C1–C10 from existing result files into claims.md (and
    claims.csv).

    Example: uavsim claims --preset quick   (reads results/quick, no simulation)
    """
    with user_errors():
        from uavsim.errors import UserError

        root = results or Path("results") / preset
        if not root.is_dir():
            raise UserError(f"no results at {root}; run `uavsim reproduce --preset {preset}` first")
        _write_claims(root)


def report_command(
    preset: Annotated[
        str,
        typer.Option(
            "--preset", "-p", help="Which results to report.", autocompletion=complete_preset
        ),
    ] = "quick",
    results: Annotated[Path | None, typer.Option(help="Default results/PRESET.")] = None,
    out: Annotated[Path, typer.Option(help="The page to write.")] = Path("docs/results.md"),
    figures: Annotated[Path | None, typer.Option(help="Default figures/PRESET.")] = None,
) -> None:
    """Write docs/results.md and docs/studies.md from the result files: the evaluation
    table, the claims, every sweep's means, and each study's question and answer; and
    docs/findings.md from experiments/findings/PRESET.md if there is one. Nothing is
    simulated.

    Example: uavsim report --preset quick   (after uavsim reproduce --preset quick)
    """
    with user_errors():
        from uavsim.analysis.report import write_report
        from uavsim.config.loader import experiments_dir
        from uavsim.errors import UserError

        root = results or Path("results") / preset
        if not root.is_dir():
            raise UserError(f"no results at {root}; run `uavsim reproduce --preset {preset}` first")
        fig_dir = figures or Path("figures") / preset
        paths = write_report(root, preset, out, fig_dir, experiments_dir() / "studies")
        typer.echo("wrote " + " and ".join(str(p) for p in paths))
