"""``uavsim sweep NAME``: run a YAML-defined sweep into a tidy CSV."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Annotated, Literal

import typer

from uavsim.cli.common import ConfigOpt, SetOpt, complete_preset, complete_sweep, user_errors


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
) -> Path:
    from uavsim.cli.reproduce import estimate_cpu_seconds
    from uavsim.config.loader import preset_path
    from uavsim.runner.sweep import (
        load_sweep,
        sweep_specs,
        sweep_table,
        write_sweep_csv,
        write_sweep_meta,
    )
    from uavsim.runner.tasks import is_done, run_all, run_all_ray

    preset_path(preset)
    stem, sweep = load_sweep(name)
    specs = sweep_specs(stem, sweep, preset, results, sets, files)
    csv = results / "sweeps" / f"{stem}.csv"
    index = {s.run_dir: i for i, s in enumerate(specs)}
    summaries: dict[int, dict] = {}
    todo = [s for s in specs if not is_done(s)]
    what = sweep.figure or "CSV only"
    echo(
        f"sweep {stem} ({what}, {preset}): {len(specs)} runs, "
        f"{len(specs) - len(todo)} already done, "
        f"about {estimate_cpu_seconds(todo) / 60:.1f} CPU-minutes left"
    )
    if dry_run:
        return csv
    write_sweep_meta(csv.with_suffix(".json"), stem, sweep)
    t0 = time.perf_counter()

    def done(spec, summary) -> None:
        summaries[index[spec.run_dir]] = summary
        write_sweep_csv(csv, sweep_table(stem, specs, summaries))
        echo(
            f"  [{len(summaries)}/{len(specs)}] {spec.label}: "
            f"{summary['mean_satisfaction']:.3f} ({time.perf_counter() - t0:.0f} s)"
        )

    if backend == "ray":
        run_all_ray(specs, ray_address, done)
    else:
        run_all(specs, workers, done)
    echo(f"wrote {csv}")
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
        bool, typer.Option(help="Only print the number of runs and CPU time.")
    ] = False,
) -> None:
    """Run every point × scheme × seed of a sweep; finished runs are skipped.

    Example: uavsim sweep uav-count --preset smoke && uavsim plot fig5 --preset smoke
    """
    with user_errors():
        from uavsim.errors import UserError

        if workers < 1:
            raise UserError("--workers must be at least 1")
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
        )
