"""``uavsim verify RUN…``: re-evaluate run folders against their own evaluation files."""

from __future__ import annotations

import json
import math
from dataclasses import asdict
from pathlib import Path
from typing import Annotated

import typer

from uavsim.cli.common import user_errors


def _finite(row: dict) -> dict:
    """A difference row as standard JSON: an exact column's infinite size is null."""
    return {k: None if isinstance(x, float) and math.isinf(x) else x for k, x in row.items()}


def verify_command(
    runs: Annotated[
        list[Path], typer.Argument(metavar="RUN", help="Finished run folders (with eval/).")
    ],
    json_out: Annotated[
        Path | None,
        typer.Option("--json", metavar="FILE", help="Also write every difference and the CPU."),
    ] = None,
) -> None:
    """Check that run folders reproduce: each is re-evaluated on its own config and
    episodes and compared with its eval/ files. Without a network in the loop they must
    be byte-identical; with a torch policy within the cross-CPU tolerance (float32
    inference differs in its last bits between CPUs). Exit code 1 if any run differs
    beyond that.

    Example: uavsim verify results/quick/runs/*
    """
    with user_errors():
        from uavsim.result_files import atomic_write_text
        from uavsim.runner.verify import machine, verify_run

        verdicts = []
        for run in runs:
            verdicts.append(v := verify_run(run))
            typer.echo(v.line())
        if json_out is not None:
            record = {
                "machine": machine(),
                "runs": {
                    str(v.run): {
                        "scheme": v.scheme,
                        "torch": v.torch,
                        "ok": v.ok,
                        "diffs": [_finite(asdict(d)) for d in v.diffs],
                    }
                    for v in verdicts
                },
            }
            atomic_write_text(json_out, json.dumps(record, indent=1, sort_keys=True) + "\n")
            typer.echo(f"wrote {json_out}")
        bad = [v for v in verdicts if not v.ok]
        if bad:
            typer.secho(f"{len(bad)} of {len(verdicts)} run(s) do not reproduce", err=True)
            raise typer.Exit(1)
