"""``uavsim scenario show``: draw the map of a configured scenario."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from uavsim.cli.common import Command, ConfigOpt, SetOpt, resolve_config, user_errors

app = typer.Typer(
    help="Inspect scenarios.\n\nExample: uavsim scenario show --out map.png",
    no_args_is_help=True,
)


@app.command("show", cls=Command)
def show(
    config: ConfigOpt = None,
    sets: SetOpt = None,
    out: Annotated[
        Path, typer.Option("--out", "-o", help="Image to write (.png, plus a .pdf twin).")
    ] = Path("scenario.png"),
    episode_seed: Annotated[int | None, typer.Option(help="Seed of the UAV starts.")] = None,
) -> None:
    """Draw obstacles (with height), UDs by urgency class, indoor UDs and UAV starts.

    Example: uavsim scenario show --set obstacles.n_rectangles=6 --out map.png
    (the committed figures/scenario.png is `uavsim scenario show --out figures/scenario.png`)
    """
    with user_errors():
        from uavsim.plotting.scenario_map import draw_scenario, scenario_description
        from uavsim.plotting.style import save_figure
        from uavsim.sim.layout import sample_uav_starts, seeded_layout
        from uavsim.sim.simulator import make_streams

        cfg = resolve_config(config, sets)
        layout = seeded_layout(cfg)
        seed = cfg.seed if episode_seed is None else episode_seed
        starts = sample_uav_starts(cfg, layout, make_streams(seed, 1)[0])
        about = scenario_description(cfg, layout, starts)
        paths = save_figure(draw_scenario(cfg, layout, starts), out, about)
        n_in = int(layout.indoor.sum())
        typer.echo(
            f"scenario: {len(layout.cylinders)} cylinders, {len(layout.rects)} rectangles, "
            f"{len(layout.ud_xy)} UDs ({n_in} indoor), {len(starts)} UAVs"
        )
        typer.echo("wrote " + ", ".join(str(p) for p in paths))
