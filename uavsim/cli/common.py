"""Options and error handling shared by every subcommand."""

from __future__ import annotations

import contextlib
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Annotated

import typer

from uavsim.config import Config, ConfigError, load_config
from uavsim.errors import UserError
from uavsim.sim.layout import LayoutError

ConfigOpt = Annotated[
    list[Path] | None,
    typer.Option("--config", "-c", help="YAML file(s) merged over experiments/default.yaml."),
]
SetOpt = Annotated[
    list[str] | None,
    typer.Option("--set", "-s", help="Override one key, e.g. --set channel.p_max_dbm=35."),
]

EXIT_USAGE = 2


def fail(message: str) -> typer.Exit:
    """Print ``error: message`` on stderr; the caller raises the returned Exit(2)."""
    typer.secho(f"error: {message}", err=True, fg=typer.colors.RED)
    return typer.Exit(EXIT_USAGE)


@contextlib.contextmanager
def user_errors() -> Iterator[None]:
    """Turn every anticipated failure into one line on stderr and exit code 2."""
    try:
        yield
    except (ConfigError, LayoutError, UserError) as exc:
        raise fail(str(exc)) from None
    except KeyboardInterrupt:
        typer.secho("interrupted; finished results are kept, rerun to continue", err=True)
        sys.exit(130)


PresetOpt = Annotated[
    str | None,
    typer.Option(
        "--preset", "-p", help="Budget preset (experiments/presets): smoke, quick, paper."
    ),
]


def resolve_config(
    config: list[Path] | None, sets: list[str] | None, preset: str | None = None
) -> Config:
    return load_config(config or [], sets or [], preset=preset)
