"""``uavsim animate``: one evaluation episode of a run as a GIF or MP4."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from uavsim.cli.common import user_errors


def animate_command(
    run: Annotated[
        Path, typer.Argument(metavar="RUN", help="A run folder evaluated by `uavsim evaluate`.")
    ],
    episode: Annotated[
        int, typer.Option(metavar="I", help="Evaluation episode (evaluate records 0 and 1).")
    ] = 0,
    out: Annotated[
        Path, typer.Option(metavar="FILE", help="Output: .gif (Pillow) or .mp4 (needs ffmpeg).")
    ] = Path("episode.gif"),
    fps: Annotated[int, typer.Option(metavar="N", help="Frames per second.")] = 8,
    every: Annotated[
        int, typer.Option(metavar="N", help="One frame per N slots (smaller files).")
    ] = 1,
) -> None:
    """Animate one evaluation episode of a run as a GIF or MP4.

    A top view with UAV trails and serving links coloured by each UD's satisfaction,
    batteries and failures, and an altitude strip, drawn from RUN's result files only
    (eval/trajectory.csv, eval/uds.csv, eval/layout.json, config.yaml), never simulated.

    Example: uavsim animate runs/proposed-s0 --episode 0 --out proposed.gif
    """
    with user_errors():
        from uavsim.errors import UserError
        from uavsim.plotting.animation import animate_run

        if not run.is_dir():
            raise UserError(f"no run folder at {run}; train or evaluate one first")
        typer.echo(f"wrote {animate_run(run, out, episode, fps, every)}")
