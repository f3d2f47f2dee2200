"""The ``uavsim`` command line (Typer)."""

from __future__ import annotations

import typer

from uavsim.cli import plot, reproduce, scenario, sweep, train_eval

app = typer.Typer(
    name="uavsim",
    help=(
        "Simulate, train and evaluate UAV base stations among obstacles.\n\n"
        "Start with: uavsim reproduce --preset smoke   (every scheme, figure and claim on a "
        "tiny budget); then uavsim COMMAND --help. Shell completion: "
        "uavsim --install-completion."
    ),
    no_args_is_help=True,
    pretty_exceptions_enable=False,
)
app.add_typer(scenario.app, name="scenario")
app.command("train")(train_eval.train_command)
app.command("evaluate")(train_eval.evaluate_command)
app.command("plot")(plot.plot_command)
app.command("reproduce")(reproduce.reproduce_command)
app.command("claims")(reproduce.claims_command)
app.command("sweep")(sweep.sweep_command)


def main() -> None:
    app()


if __name__ == "__main__":
    main()
