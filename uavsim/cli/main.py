"""The ``uavsim`` command line (Typer)."""

from __future__ import annotations

import typer

from uavsim.cli import animate, plot, reproduce, scenario, sweep, train_eval, verify
from uavsim.cli.common import Command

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
app.command("train", cls=Command)(train_eval.train_command)
app.command("evaluate", cls=Command)(train_eval.evaluate_command)
app.command("plot", cls=Command)(plot.plot_command)
app.command("reproduce", cls=Command)(reproduce.reproduce_command)
app.command("claims", cls=Command)(reproduce.claims_command)
app.command("report", cls=Command)(reproduce.report_command)
app.command("sweep", cls=Command)(sweep.sweep_command)
app.command("animate", cls=Command)(animate.animate_command)
app.command("verify", cls=Command)(verify.verify_command)


def main() -> None:
    app()


if __name__ == "__main__":
    main()
