"""Reading result files for figures: run folders, learning curves, evaluations.

Plotting never runs a simulation: everything comes from files written by ``train``,
``evaluate`` and ``sweep``, so figures redraw without retraining.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from uavsim.errors import UserError


@dataclass(frozen=True)
class RunRecord:
    path: Path
    scheme: str
    seed: int


def find_runs(root: Path, schemes: tuple[str, ...] | None = None) -> list[RunRecord]:
    """Run folders (a manifest.json) below ``root``, sorted by scheme then seed."""
    root = Path(root)
    if not root.is_dir():
        raise UserError(f"no results at {root}; train or evaluate first (see README)")
    runs = []
    for manifest in sorted(root.rglob("manifest.json")):
        try:
            info = json.loads(manifest.read_text())
        except json.JSONDecodeError:
            raise UserError(f"{manifest} is corrupted (not JSON); rerun that run") from None
        if schemes is None or info.get("scheme") in schemes:
            runs.append(RunRecord(manifest.parent, info["scheme"], int(info.get("seed", 0))))
    return sorted(runs, key=lambda r: (r.scheme, r.seed, str(r.path)))


def read_csv(path: Path, required: list[str]) -> pd.DataFrame:
    """A result CSV with the given columns, or a one-line UserError saying what to do."""
    if not path.is_file():
        raise UserError(f"missing {path}; rerun the command that writes it")
    try:
        df = pd.read_csv(path)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError):
        raise UserError(
            f"{path} is truncated or corrupted; rerun the command that wrote it"
        ) from None
    missing = [c for c in required if c not in df.columns]
    if missing:
        raise UserError(f"{path} lacks columns {missing}; it was written by another version")
    return df


def read_curve(run: RunRecord) -> pd.DataFrame:
    return read_csv(run.path / "curve.csv", ["env_steps", "mean_satisfaction"])


def read_layout(run: RunRecord) -> dict:
    path = run.path / "eval" / "layout.json"
    if not path.is_file():
        raise UserError(f"missing {path}; run `uavsim evaluate {run.path}` first")
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError:
        raise UserError(f"{path} is corrupted; rerun `uavsim evaluate {run.path}`") from None
