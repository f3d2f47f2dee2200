"""Reading result files (CSV, JSON, run folders) with one-line errors that say what to do.

Plotting and the claims report read results only through here: they never simulate, so
figures redraw without retraining.

Every result file uavsim writes is written atomically and ends with a newline, so a file
that does not, or whose rows lack required values, was cut short by something else."""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from uavsim.errors import UserError

# What a plain open() would create under the current umask (mkstemp uses 0600).
_UMASK = os.umask(0)
os.umask(_UMASK)
FILE_MODE = 0o666 & ~_UMASK


def atomic_write(path: Path, write: Callable[[str], None]) -> None:
    """``write(tmp)`` fills a temporary file next to ``path``, which is then renamed onto
    ``path``: a reader, or a process killed midway, never sees a partial file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, FILE_MODE)  # shared storage: the mode a plain open() would give
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write_text(path: Path, text: str) -> None:
    def write(tmp: str) -> None:
        with open(tmp, "w") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())

    atomic_write(path, write)


def read_result_csv(path: Path, required: list[str], fix: str = "") -> pd.DataFrame:
    """The CSV at ``path`` with the ``required`` columns filled in every row, or a
    UserError. ``fix`` says how to regenerate it (default: rerun what wrote it)."""
    fix = fix or "rerun the command that wrote it"
    path = Path(path)
    if not path.is_file():
        raise UserError(f"missing {path}; {fix}")
    raw = path.read_bytes()
    truncated = UserError(f"{path} is truncated or corrupted; {fix}")
    if raw and not raw.endswith(b"\n"):
        raise truncated
    try:
        df = pd.read_csv(path)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError):
        raise truncated from None
    missing = [c for c in required if c not in df.columns]
    if missing:
        raise UserError(f"{path} lacks columns {missing}; it was written by another version")
    if df[required].isna().to_numpy().any():
        raise truncated
    return df


def read_result_json(path: Path, fix: str = "") -> Any:
    """The JSON document at ``path``, or a UserError."""
    fix = fix or "rerun the command that wrote it"
    path = Path(path)
    if not path.is_file():
        raise UserError(f"missing {path}; {fix}")
    try:
        return json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError):
        raise UserError(f"{path} is corrupted; {fix}") from None


def read_eval_summary(eval_dir: Path) -> dict[str, Any] | None:
    """``eval_dir/summary.json`` (an evaluation's episodes and means), or None if it is
    missing or unreadable (a cut file: evaluation is deterministic, redoing it loses
    nothing)."""
    try:
        summary = json.loads((Path(eval_dir) / "summary.json").read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        return None
    return summary if isinstance(summary, dict) else None


def manifest_preset(manifest: dict[str, Any]) -> str | None:
    """The budget preset a run was made with: its manifest's ``preset``, or (folders from
    before that field) the ``--preset`` of the command it records; None if none is named."""
    if "preset" in manifest:
        return manifest["preset"]
    words = str(manifest.get("command", "")).split()
    for word, value in zip(words, [*words[1:], None], strict=False):
        if word in ("--preset", "-p") and value:
            return value
        if word.startswith("--preset="):
            return word.split("=", 1)[1]
    return None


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
        info = read_result_json(manifest, "retrain that run or restore the file")
        if schemes is None or info.get("scheme") in schemes:
            runs.append(RunRecord(manifest.parent, info["scheme"], int(info.get("seed", 0))))
    return sorted(runs, key=lambda r: (r.scheme, r.seed, str(r.path)))


def find_training_runs(root: Path, schemes: tuple[str, ...] | None = None) -> list[RunRecord]:
    """The run folders below ``root`` that were trained here (they hold a ``curve.csv``);
    evaluation-only folders (``evaluate RUN --out DIR``, schemes without training) are
    left out."""
    return [r for r in find_runs(root, schemes) if (r.path / "curve.csv").is_file()]


def read_run_config(run_dir: Path):
    """The resolved :class:`~uavsim.config.Config` of a run folder's ``config.yaml``."""
    import yaml

    from uavsim.config.loader import ConfigError, build_config, yaml_load

    path = Path(run_dir) / "config.yaml"
    if not path.is_file():
        raise UserError(f"{run_dir} has no config.yaml; it is not a complete run folder")
    try:
        return build_config(yaml_load(path.read_text()) or {})
    except (yaml.YAMLError, UnicodeDecodeError):
        raise UserError(f"{path} is corrupted (not YAML); retrain or restore it") from None
    except ConfigError as exc:
        raise UserError(f"{path} is not a config of this version ({exc})") from None


def seed_groups(runs: list[RunRecord]) -> list[list[RunRecord]]:
    """``runs`` of one scheme split into experiments: runs whose configs agree on
    everything but the seed and the step budget are seeds of one experiment (e.g.
    ``runs/proposed-s0…s2``; a run with its own ``--config`` is another). Largest group
    first; among equal ones, the group of a default-named folder (``SCHEME-sN``)."""
    from uavsim.config.loader import config_to_dict

    groups: dict[str, list[RunRecord]] = {}
    for run in runs:
        cfg = config_to_dict(read_run_config(run.path))
        cfg.pop("seed")
        cfg["training"].pop("total_steps")
        groups.setdefault(json.dumps(cfg, sort_keys=True), []).append(run)

    def rank(g: list[RunRecord]) -> tuple:
        default = any(r.path.name.startswith(f"{r.scheme}-s") for r in g)
        return (-len(g), not default, str(g[0].path))

    return sorted(groups.values(), key=rank)


def read_curve(run: RunRecord) -> pd.DataFrame:
    fix = f"rerun `uavsim train --scheme {run.scheme} --resume --out {run.path}`"
    return read_result_csv(run.path / "curve.csv", ["env_steps", "mean_satisfaction"], fix)


def read_layout(run: RunRecord) -> dict:
    return read_result_json(
        run.path / "eval" / "layout.json", f"run `uavsim evaluate {run.path}` first"
    )
