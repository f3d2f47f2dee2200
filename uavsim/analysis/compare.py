"""Compare a run's evaluation files with a re-evaluation of the same run.

On one machine a re-evaluation is byte-identical. Across x86-64 CPUs, a policy network's
float32 inference takes another code path (say AVX-512 on one CPU, AVX2 on another), so
its actions, and every number downstream of them, differ in their last bits. Schemes
with no network in the loop stay byte-identical on every machine; schemes whose actions
come from torch are compared within :data:`CROSS_CPU_TOLERANCE` (docs/model.md,
"Determinism").
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from uavsim.result_files import EvalFolder

EVAL_FILES = EvalFolder.TABLES

# Per file: the largest |committed − now| / max(|committed|, 1) a float column may show.
# Measured between an Intel CPU with AVX-512 (where the committed runs were made) and an
# AMD EPYC with AVX2, over all 20 committed torch runs of results/quick/runs (`uavsim
# verify results/quick/runs/* --json results/benchmarks/cross_cpu.json`): at most 1.2e-5
# per episode (metrics.csv: the return) and 1e-4 per slot (uds.csv's 4-decimal
# satisfaction, one rounding step; trajectory.csv 8.4e-5). Each bound is about ten times
# the largest difference measured. Integer, boolean and text columns (serving UAV,
# violation and failure counts, urgency) must be equal: none differed.
CROSS_CPU_TOLERANCE = {EvalFolder.METRICS: 1e-4, EvalFolder.TRAJECTORY: 1e-3, EvalFolder.UDS: 1e-3}


@dataclass(frozen=True)
class ColumnDiff:
    """How one column of one file differs: ``scaled`` is the largest
    |a − b| / max(|a|, 1) over its rows (inf for a differing exact column)."""

    file: str
    column: str
    rows: int  # rows that differ at all
    max_abs: float
    scaled: float


def column_diffs(file: str, committed: pd.DataFrame, now: pd.DataFrame) -> list[ColumnDiff]:
    """The columns of two tables of one file that differ (shape and column names must
    agree: else one ColumnDiff with column ``"<shape>"``). Float columns are compared
    as numbers (NaN equals NaN), all others exactly."""
    if list(committed.columns) != list(now.columns) or len(committed) != len(now):
        return [ColumnDiff(file, "<shape>", max(len(committed), len(now)), np.inf, np.inf)]
    out = []
    for col in committed.columns:
        a, b = committed[col], now[col]
        if a.dtype.kind == "f" or b.dtype.kind == "f":
            x, y = a.to_numpy(float), b.to_numpy(float)
            same_nan = np.isnan(x) & np.isnan(y)
            d = np.where(same_nan, 0.0, np.abs(x - y))
            d = np.where(np.isnan(d), np.inf, d)  # NaN on one side only
            if (d > 0).any():
                scaled = float(np.max(d / np.maximum(np.nan_to_num(np.abs(x)), 1.0)))
                out.append(ColumnDiff(file, col, int((d > 0).sum()), float(d.max()), scaled))
        elif not (a.astype(str).to_numpy() == b.astype(str).to_numpy()).all():
            rows = int((a.astype(str).to_numpy() != b.astype(str).to_numpy()).sum())
            out.append(ColumnDiff(file, col, rows, np.inf, np.inf))
    return out


def eval_diffs(committed: Path, now: Path) -> list[ColumnDiff]:
    """Every differing column of the evaluation files of two eval folders."""
    out = []
    for name in EVAL_FILES:
        a, b = pd.read_csv(Path(committed) / name), pd.read_csv(Path(now) / name)
        out += column_diffs(name, a, b)
    return out


def beyond_tolerance(diffs: list[ColumnDiff], tolerance: dict[str, float]) -> list[ColumnDiff]:
    """The differences that ``tolerance`` (per file, as :data:`CROSS_CPU_TOLERANCE`;
    a file it does not name must be byte-identical) does not allow."""
    return [d for d in diffs if d.scaled > tolerance.get(d.file, 0.0)]
