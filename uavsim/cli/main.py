"""The ``uavsim`` command line (Typer)."""

from __future__ import annotations

import typer

from uavsim.cli import scenario

app = typer.Typer(
    name="uavsim",
    help="Simulate, train and evaluate UAV base stations among obstacles.",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
)
app.add_typer(scenario.app, name="scenario")


def main() -> None:
    app()


if __name__ == "__main__":
    main()
