"""``uavsim reproduce --preset P``: every run, table and figure of a preset, end to end."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Annotated

import typer

from uavsim.cli.common import ConfigOpt, SetOpt, complete_preset, user_errors

# Training env steps per CPU second of one worker at the default scenario, measured from
# the wall_time_s of the committed quick runs (results/quick/runs/*/curve.csv).
STEPS_PER_CPU_SECOND = {"ppo": 1500.0, "per-uav": 475.0, "ddpg": 275.0}
DDPG_MEASURED_UTD = 0.25  # the update-to-data ratio of that DDPG measurement


def training_seconds(scheme: str, config: dict) -> float:
    """Rough CPU seconds to train ``scheme`` under ``config`` (a resolved config dict)."""
    from uavsim.schemes import get_scheme

    algo = get_scheme(scheme).algo
    t = config["training"]
    if algo == "ddpg":  # gradient updates dominate: the time scales with the UTD ratio
        rate = STEPS_PER_CPU_SECOND["ddpg"] * DDPG_MEASURED_UTD / max(t["ddpg"]["utd_ratio"], 0.05)
    elif t["ppo"]["policy"] == "per-uav":
        rate = STEPS_PER_CPU_SECOND["per-uav"]
    else:
        rate = STEPS_PER_CPU_SECOND["ppo"]
    return t["total_steps"] / rate + 3.0


def estimate_cpu_seconds(specs) -> float:
    from uavsim.schemes import get_scheme

    total = 0.0
    for s in specs:
        t = s.config["training"]
        slots = t["eval_episodes"] * s.config["scene"]["duration"] / s.config["scene"]["dt"]
        total += slots / 2000.0 + 2.0
        if get_scheme(s.scheme).learns:
            total += training_seconds(s.scheme, s.config)
    return total


def reproduce_command(
    preset: Annotated[
        str,
        typer.Option(
            "--preset", "-p", help="smoke, quick or paper.", autocompletion=complete_preset
        ),
    ] = "smoke",
    workers: Annotated[int, typer.Option(help="Parallel worker processes.")] = 2,
    results: Annotated[Path | None, typer.Option(help="Default results/PRESET.")] = None,
    figures: Annotated[Path | None, typer.Option(help="Default figures/PRESET.")] = None,
    config: ConfigOpt = None,
    sets: SetOpt = None,
    dry_run: Annotated[
        bool, typer.Option(help="Only print the number of runs and CPU time.")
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
) -> None:
    """Reproduce a preset: every run, the table, Figs. 4–11 and claims.md.

    Trains and evaluates every scheme on the default scenario and over every sweep, then
    writes results/PRESET/evaluation.{csv,md}, the sweep CSVs, figures/PRESET/ and
    results/PRESET/claims.md. Finished runs are skipped, so an interrupted call resumes.

    Example: uavsim reproduce --preset smoke   (about a minute on 2 cores);
    uavsim reproduce --preset quick --dry-run   (runs and CPU time, nothing is run)
    """
    with user_errors():
        from uavsim.cli.plot import figure_registry
        from uavsim.plotting.style import save_figure
        from uavsim.runner.claims import claims_markdown, judge_all
        from uavsim.runner.reproduce import default_specs, write_table
        from uavsim.runner.run_folder import atomic_write_text
        from uavsim.runner.sweep import (
            load_sweep,
            sweep_names,
            sweep_specs,
            sweep_table,
            write_sweep_csv,
            write_sweep_meta,
        )
        from uavsim.runner.tasks import is_done, run_all

        if workers < 1:
            from uavsim.errors import UserError

            raise UserError("--workers must be at least 1")
        if part not in ("all", "default", "sweeps"):
            from uavsim.errors import UserError

            raise UserError(f"--part must be all, default or sweeps, not {part!r}")
        from uavsim.config.loader import preset_path

        preset_path(preset)  # unknown presets stop here, with the known ones listed
        root = results or Path("results") / preset
        fig_dir = figures or Path("figures") / preset
        specs = default_specs(preset, root, sets or [], config or []) if part != "sweeps" else []
        n_default = len(specs)
        sweeps: dict[str, list] = {}
        sweep_files = {}
        for name in sweep_names() if part != "default" else []:
            stem, sw = load_sweep(name)
            sweep_files[stem] = sw
            sweeps[stem] = sweep_specs(stem, sw, preset, root, sets or [], config or [])
        # Seed-major order: every point of every sweep gets one seed before any gets two.
        swept = sorted((s for v in sweeps.values() for s in v), key=lambda s: s.config["seed"])
        specs = specs + swept
        todo = [s for s in specs if not is_done(s)]
        cpu = estimate_cpu_seconds(todo)
        typer.echo(
            f"reproduce {preset}: {len(specs)} runs ({len(specs) - len(todo)} already done), "
            f"about {cpu / 60:.1f} CPU-minutes left, {workers} worker(s)"
        )
        if dry_run:
            return
        for stem, sw in sweep_files.items():
            write_sweep_meta(root / "sweeps" / f"{stem}.json", stem, sw)
        t0, done = time.perf_counter(), [0]
        sweep_of = {s.run_dir: stem for stem, v in sweeps.items() for s in v}
        finished: dict[Path, dict] = {}

        def report(spec, summary) -> None:
            done[0] += 1
            finished[spec.run_dir] = summary
            stem = sweep_of.get(spec.run_dir)
            if stem is not None:
                sw_specs = sweeps[stem]
                local = {
                    j: finished[s.run_dir] for j, s in enumerate(sw_specs) if s.run_dir in finished
                }
                write_sweep_csv(root / "sweeps" / f"{stem}.csv", sweep_table(stem, sw_specs, local))
            typer.echo(
                f"[{done[0]}/{len(specs)}] {spec.label}: mean satisfaction "
                f"{summary['mean_satisfaction']:.3f} ({time.perf_counter() - t0:.0f} s)"
            )

        summaries = run_all(specs, workers, report)
        if n_default:
            table = write_table(summaries[:n_default], specs[:n_default], root)
            typer.echo(f"wrote {root}/evaluation.csv and evaluation.md")
        default_figs = {"fig4a", "fig4b", "fig11"}
        for name, (draw, _) in figure_registry().items():
            if (name in default_figs and part == "sweeps") or (
                name not in default_figs and part == "default"
            ):
                continue
            paths = save_figure(draw(root), fig_dir / f"{name}.png")
            typer.echo("wrote " + ", ".join(str(p) for p in paths))
        claims = judge_all(root)
        atomic_write_text(root / "claims.md", claims_markdown(claims, preset))
        typer.echo(f"wrote {root}/claims.md: " + ", ".join(f"{c.cid} {c.verdict}" for c in claims))
        if n_default:
            best = table.iloc[0]
            typer.echo(f"best scheme: {best['scheme']} ({best['mean_satisfaction']:.3f})")


def claims_command(
    preset: Annotated[
        str,
        typer.Option(
            "--preset", "-p", help="Which results to judge.", autocompletion=complete_preset
        ),
    ] = "quick",
    results: Annotated[Path | None, typer.Option(help="Default results/PRESET.")] = None,
) -> None:
    """Judge the paper's claims C1–C10 from existing result files into claims.md.

    Example: uavsim claims --preset quick   (reads results/quick, no simulation)
    """
    with user_errors():
        from uavsim.errors import UserError
        from uavsim.runner.claims import claims_markdown, judge_all
        from uavsim.runner.run_folder import atomic_write_text

        root = results or Path("results") / preset
        if not root.is_dir():
            raise UserError(f"no results at {root}; run `uavsim reproduce --preset {preset}` first")
        claims = judge_all(root)
        atomic_write_text(root / "claims.md", claims_markdown(claims, preset))
        typer.echo(f"wrote {root}/claims.md: " + ", ".join(f"{c.cid} {c.verdict}" for c in claims))
