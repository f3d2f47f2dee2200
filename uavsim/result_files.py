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


SPLITS = ("test", "validation")  # evaluation episodes: reported / for decisions


def eval_dir(run_dir: Path, split: str = "test") -> Path:
    """Where a run's evaluation on ``split`` lives: ``RUN/eval`` for the test episodes
    (every table, figure and claim), ``RUN/eval-validation`` for the validation ones."""
    return Path(run_dir) / ("eval" if split == "test" else f"eval-{split}")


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


MODEL_FILES = ("model.zip", "plan.json")  # an SB3 model; plan-search's offsets


def trained_steps(run_dir: Path) -> int | None:
    """Env steps behind ``run_dir/model.zip`` (``plan.json`` for plan-search; None: no
    final model yet)."""
    run_dir = Path(run_dir)
    if not any((run_dir / name).is_file() for name in MODEL_FILES):
        return None
    meta = run_dir / "model.json"
    if meta.is_file():
        info = read_result_json(meta, "retrain the run or restore the file")
        if not isinstance(info, dict) or not isinstance(info.get("steps"), int):
            raise UserError(f"{meta} is corrupted; retrain the run or restore the file")
        return info["steps"]
    return read_run_config(run_dir).training.total_steps  # folders from before model.json


def unfinished(run: RunRecord, budget: int) -> str | None:
    """Why ``run`` is not a finished training run of ``budget`` env steps (None: it is).
    Finished: its learning curve reaches the budget (to within the steps of its first
    row: rows are written at episode ends, every row as many steps apart), its final
    model holds the budget's steps (``model.json``) and its evaluation is written
    (``eval/summary.json``, the last file evaluation writes)."""
    curve = read_curve(run)["env_steps"]  # first: a cut curve is an error, not a reason
    steps = trained_steps(run.path)
    if steps is None:
        return "no final model"
    if steps < budget:
        return f"model at {steps:,} of {budget:,} steps"
    if curve.empty or budget - curve.iloc[-1] >= curve.iloc[0]:
        return f"curve ends at {int(curve.iloc[-1]) if len(curve) else 0:,} of {budget:,} steps"
    if not (run.path / "eval" / "summary.json").is_file():
        return "not evaluated (no eval/summary.json)"
    return None


@dataclass(frozen=True)
class SeedGroup:
    """The finished training runs of one experiment at one step budget: one scheme, one
    config but for the seed and ``training.total_steps``, one run per seed (by seed)."""

    scheme: str
    budget: int
    runs: tuple[RunRecord, ...]
    other_budgets: tuple[int, ...] = ()  # the experiment's budgets not in this group

    @property
    def n_seeds(self) -> int:
        return len(self.runs)


def seed_groups(
    runs: list[RunRecord], relative_to: Path | None = None
) -> tuple[list[SeedGroup], list[str]]:
    """Training ``runs`` of one scheme grouped into experiments, and why each run that is
    in no group was left out (``relative_to``: the folder its path is named from).

    Runs whose configs agree on everything but the seed and the step budget
    (``training.total_steps``) are one experiment (e.g. ``runs/proposed-s0…s2``; a run
    with its own ``--config`` is another). Of each experiment's finished runs
    (:func:`unfinished`), the budget with the most seeds is its group (ties: the
    largest budget); a second run of a seed at that budget (the same run again) and the
    runs at other budgets are left out. Largest group first; among equal ones, the group
    of a default-named folder (``SCHEME-sN``)."""
    from uavsim.config.loader import config_to_dict

    def name(run: RunRecord) -> str:
        return str(run.path.relative_to(relative_to)) if relative_to else str(run.path)

    left: list[str] = []
    experiments: dict[str, dict[int, dict[int, RunRecord]]] = {}
    for run in runs:
        cfg = config_to_dict(read_run_config(run.path))
        budget = int(cfg["training"].pop("total_steps"))
        cfg.pop("seed")
        if why := unfinished(run, budget):
            left.append(f"{name(run)} (unfinished: {why})")
            continue
        seeds = experiments.setdefault(json.dumps(cfg, sort_keys=True), {}).setdefault(budget, {})
        if run.seed in seeds:
            left.append(f"{name(run)} (seed {run.seed} at {budget:,} steps again, "
                        f"as {name(seeds[run.seed])})")  # fmt: skip
            continue
        seeds[run.seed] = run
    groups = []
    for budgets in experiments.values():
        best = max(budgets, key=lambda b: (len(budgets[b]), b))
        runs_ = tuple(budgets[best][s] for s in sorted(budgets[best]))
        others = tuple(sorted(b for b in budgets if b != best))
        groups.append(SeedGroup(runs_[0].scheme, best, runs_, others))
        for b in others:
            n = len(budgets[best])
            left += [f"{name(r)} (a {b:,}-step run; drawn: the {best:,}-step runs, "
                     f"{n} seed{'s' * (n > 1)})" for r in budgets[b].values()]  # fmt: skip

    def rank(g: SeedGroup) -> tuple:
        default = any(r.path.name.startswith(f"{r.scheme}-s") for r in g.runs)
        return (-g.n_seeds, not default, str(g.runs[0].path))

    return sorted(groups, key=rank), sorted(left)


def read_curve(run: RunRecord) -> pd.DataFrame:
    fix = f"rerun `uavsim train --scheme {run.scheme} --resume --out {run.path}`"
    return read_result_csv(run.path / "curve.csv", ["env_steps", "mean_satisfaction"], fix)


def read_layout(run: RunRecord) -> dict:
    return read_result_json(
        run.path / "eval" / "layout.json", f"run `uavsim evaluate {run.path}` first"
    )
