"""``uavsim sweep NAME``: run a YAML-defined sweep into a tidy CSV."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

import typer

from uavsim.cli.common import (
    AllowDirtyOpt,
    ConfigOpt,
    RestartUnfinishedOpt,
    SetOpt,
    SplitOpt,
    check_batch_options,
    check_split,
    complete_preset,
    complete_sweep,
    user_errors,
)


def run_sweep(
    name: str,
    preset: str,
    results: Path,
    workers: int,
    backend: str,
    ray_address: str | None,
    sets: list[str],
    echo=typer.echo,
    files: list[Path] = (),
    dry_run: bool = False,
    allow_dirty: bool = False,
    split: str | None = None,
    restart_unfinished: bool = False,
) -> Path:
    from uavsim.runner.sweep import table_stem
    from uavsim.runner.sweep_run import SweepRun

    batch = SweepRun.of_sweep(name, preset, results, sets, files, split)
    ((stem, (sweep, specs)),) = batch.sweeps.items()
    split = specs[0].split if specs else "test"
    todo, clash = batch.pending()
    if clash and not dry_run:
        batch.todo()  # raises, naming the first folder and the differing key
    cost = batch.cost(todo)
    echo(
        f"sweep {stem} ({sweep.figure or 'CSV only'}, {preset}"
        f"{', ' + split + ' episodes' if split != 'test' else ''}): {len(specs)} runs, "
        f"{len(specs) - len(todo)} already done, "
        f"about {cost.total(workers) / 60:.1f} CPU-minutes left"
    )
    csv = results / "sweeps" / f"{table_stem(stem, split)}.csv"
    if dry_run:
        for line in cost.lines(workers)[1:]:
            echo(line)
        if clash:
            echo(
                f"  {len(clash)} run folder(s) hold finished runs of another config, e.g. "
                f"{clash[0].run_dir}: move them away before running"
            )
        return csv
    batch.check_provenance(allow_dirty)
    if restart_unfinished:
        batch.restart_unfinished(lambda line: echo("  " + line))
    batch.run(workers, backend, ray_address, echo=lambda line: echo("  " + line))
    return csv


def sweep_command(
    name: Annotated[
        str,
        typer.Argument(
            help="uav-count, ud-count, antennas, power, "
            "obstacle-height, rect-count, spectrum, or a YAML path.",
            autocompletion=complete_sweep,
        ),
    ],
    preset: Annotated[
        str,
        typer.Option(
            "--preset",
            "-p",
            help="smoke, quick or paper (results/PRESET).",
            autocompletion=complete_preset,
        ),
    ] = "smoke",
    workers: Annotated[int, typer.Option(help="Local worker processes.")] = 2,
    backend: Annotated[Literal["local", "ray"], typer.Option(help="local pool or Ray.")] = "local",
    ray_address: Annotated[str | None, typer.Option(help="Ray cluster, e.g. auto.")] = None,
    results: Annotated[Path | None, typer.Option(help="Default results/PRESET.")] = None,
    config: ConfigOpt = None,
    sets: SetOpt = None,
    dry_run: Annotated[
        bool, typer.Option("--dry-run", help="Only print the number of runs and CPU time.")
    ] = False,
    allow_dirty: AllowDirtyOpt = False,
    split: SplitOpt = None,
    restart_unfinished: RestartUnfinishedOpt = False,
) -> None:
    """Run every point × scheme × seed of a sweep; finished runs are skipped.

    Runs are scored on the test episodes (RESULTS/sweeps/NAME.csv), or on the validation
    episodes with --split validation or a study file's `split: validation`
    (NAME.validation.csv): studies that decide something read validation episodes.

    Example: uavsim sweep uav-count --preset smoke && uavsim plot fig5 --preset smoke
    """
    with user_errors():
        check_batch_options(workers, backend, ray_address, dry_run)
        check_split(split)
        run_sweep(
            name,
            preset,
            results or Path("results") / preset,
            workers,
            backend,
            ray_address,
            sets or [],
            files=config or [],
            dry_run=dry_run,
            allow_dirty=allow_dirty,
            split=split,
            restart_unfinished=restart_unfinished,
        )
