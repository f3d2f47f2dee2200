"""Run folders and reading result files (CSV, JSON) with one-line errors that say what to do.

:class:`RunFolder` (and :class:`EvalFolder`, one evaluation's files) owns the layout of a
run folder: every other module names its files through it, never by a string of its own.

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
from typing import TYPE_CHECKING, Any, Literal

import pandas as pd

from uavsim.errors import UserError

if TYPE_CHECKING:
    from uavsim.config.models import Config

# What a plain open() would create under the current umask (mkstemp uses 0600).
_UMASK = os.umask(0)
os.umask(_UMASK)
FILE_MODE = 0o666 & ~_UMASK


SPLITS = ("test", "validation")  # evaluation episodes: reported / for decisions


class EvalFolder:
    """The files of one evaluation: ``RUN/eval``, ``RUN/eval-validation`` or any folder an
    evaluation is written into. ``summary.json`` is written last."""

    METRICS = "metrics.csv"  # one row per episode
    TRAJECTORY = "trajectory.csv"  # UAVs per slot, the first episodes
    UDS = "uds.csv"  # UDs per slot, the first episodes
    LAYOUT = "layout.json"  # a fixed layout's obstacles and UDs ({} otherwise)
    SUMMARY = "summary.json"  # the episodes and their means
    TABLES = (METRICS, TRAJECTORY, UDS)  # what a re-evaluation is compared on

    def __init__(self, path: Path | str) -> None:
        self.path = Path(path)

    def __repr__(self) -> str:
        return f"EvalFolder({str(self.path)!r})"

    @property
    def metrics(self) -> Path:
        return self.path / self.METRICS

    @property
    def trajectory(self) -> Path:
        return self.path / self.TRAJECTORY

    @property
    def uds(self) -> Path:
        return self.path / self.UDS

    @property
    def layout(self) -> Path:
        return self.path / self.LAYOUT

    @property
    def summary(self) -> Path:
        return self.path / self.SUMMARY

    def has_tables(self) -> bool:
        """Whether every table of :data:`TABLES` is there."""
        return all((self.path / name).is_file() for name in self.TABLES)

    def holds_evaluation(self) -> bool:
        """Whether an earlier evaluation (complete or not) was written here."""
        return self.metrics.is_file() or self.summary.is_file()

    def read_summary(self) -> dict[str, Any] | None:
        """``summary.json``, or None if it is missing or unreadable (a cut file:
        evaluation is deterministic, redoing it loses nothing)."""
        try:
            summary = json.loads(self.summary.read_text())
        except (OSError, UnicodeDecodeError, json.JSONDecodeError):
            return None
        return summary if isinstance(summary, dict) else None


@dataclass(frozen=True)
class ConfigClash:
    """What :meth:`RunFolder.check_config` says of a folder that holds another config:
    ``"{folder} {holds} another config (differs at …); {fix}"``."""

    holds: str
    fix: str
    budget_may_change: bool = False  # a resume may train on to another training.total_steps
    required: bool = False  # the folder must have a config.yaml (else: nothing to clash)


# The callers of the one config-clash check: a training resumed into a folder, a sweep's
# (or reproduce's) finished run folder, an evaluation written into a folder.
CLASHES: dict[str, ConfigClash] = {
    "resume": ConfigClash(
        "was trained with", "resume it with that config or train into another --out",
        budget_may_change=True,
    ),
    "sweep": ConfigClash(
        "holds a finished run of", "pass another --results folder or move that one away",
        required=True,
    ),
    "evaluate": ConfigClash(
        "holds an evaluation of", "pass another --out (the folder is left as it is)"
    ),
}  # fmt: skip
Clash = Literal["resume", "sweep", "evaluate"]


class RunFolder:
    """Every path and file of a run folder (README, "train"): the one place that names
    them. ``RunFolder(path)``; the properties are paths, nothing is read or made."""

    CONFIG = "config.yaml"  # the resolved config
    MANIFEST = "manifest.json"  # scheme, seed, command, git commit, packages, resumes
    CURVE = "curve.csv"  # the learning curve
    DIAGNOSTICS = "diagnostics.csv"  # SB3's training metrics
    SEARCH = "search.csv"  # plan-search: CMA-ES's own diagnostics
    WARMSTART = "warmstart.csv"  # a warm-started scheme's imitation rounds
    MODEL = "model.zip"  # an SB3 model
    PLAN = "plan.json"  # plan-search's offsets, in place of model.zip
    MODEL_FILES = (MODEL, PLAN)
    MODEL_INFO = "model.json"  # the env steps behind the final model
    CHECKPOINTS = "checkpoints"
    CHECKPOINT_POINTER = "latest.json"  # in checkpoints/: the newest, for people only
    SEARCH_STATE = "search.pkl"  # in checkpoints/: plan-search's pickled search state
    TENSORBOARD = "tb"
    DIAGNOSTICS_FIGURE = "diagnostics.png"  # `plot diagnostics RUN`
    EVAL = "eval"  # the test episodes' evaluation; eval-SPLIT for another split

    def __init__(self, path: Path | str) -> None:
        self.path = Path(path)

    def __repr__(self) -> str:
        return f"RunFolder({str(self.path)!r})"

    @property
    def config(self) -> Path:
        return self.path / self.CONFIG

    @property
    def manifest(self) -> Path:
        return self.path / self.MANIFEST

    @property
    def curve(self) -> Path:
        return self.path / self.CURVE

    @property
    def diagnostics(self) -> Path:
        return self.path / self.DIAGNOSTICS

    @property
    def search(self) -> Path:
        return self.path / self.SEARCH

    @property
    def warmstart(self) -> Path:
        return self.path / self.WARMSTART

    @property
    def model(self) -> Path:
        return self.path / self.MODEL

    @property
    def plan(self) -> Path:
        return self.path / self.PLAN

    @property
    def model_info(self) -> Path:
        return self.path / self.MODEL_INFO

    @property
    def checkpoints(self) -> Path:
        return self.path / self.CHECKPOINTS

    @property
    def checkpoint_pointer(self) -> Path:
        return self.checkpoints / self.CHECKPOINT_POINTER

    @property
    def search_state(self) -> Path:
        return self.checkpoints / self.SEARCH_STATE

    @property
    def tensorboard(self) -> Path:
        return self.path / self.TENSORBOARD

    @property
    def diagnostics_figure(self) -> Path:
        return self.path / self.DIAGNOSTICS_FIGURE

    def checkpoint(self, steps: int) -> Path:
        """The SB3 checkpoint at ``steps`` env steps: ``checkpoints/step_N.zip``."""
        return self.checkpoints / f"step_{steps:09d}.zip"

    @staticmethod
    def normalizer(checkpoint: Path) -> Path:
        """The VecNormalize statistics saved with ``checkpoint``."""
        return checkpoint.with_suffix(".vecnormalize.pkl")

    def saved_checkpoints(self) -> list[tuple[Path, int]]:
        """Every ``checkpoints/step_*.zip`` as (path, steps), newest first; read from the
        file names (the pointer is for people), so a lost pointer hides none."""
        out = []
        for path in self.checkpoints.glob("step_*.zip"):
            try:
                out.append((path, int(path.stem.removeprefix("step_"))))
            except ValueError:
                continue
        return sorted(out, key=lambda item: item[1], reverse=True)

    def eval_dir(self, split: str = "test") -> Path:
        """Where the evaluation on ``split`` lives: ``eval/`` for the test episodes (every
        table, figure and claim), ``eval-validation/`` for the validation ones."""
        return self.path / (self.EVAL if split == "test" else f"{self.EVAL}-{split}")

    def eval(self, split: str = "test") -> EvalFolder:
        return EvalFolder(self.eval_dir(split))

    def metrics(self, split: str = "test") -> Path:
        return self.eval(split).metrics

    def has_files(self) -> bool:
        """Whether the folder exists and is not empty."""
        return self.path.is_dir() and any(self.path.iterdir())

    def has_model(self) -> bool:
        """Whether a final model (``model.zip`` or ``plan.json``) is there."""
        return any((self.path / name).is_file() for name in self.MODEL_FILES)

    def read_config(self) -> Config:
        """The resolved :class:`~uavsim.config.Config` of ``config.yaml``."""
        import yaml

        from uavsim.config.loader import ConfigError, build_config, yaml_load

        if not self.config.is_file():
            raise UserError(f"{self.path} has no {self.CONFIG}; it is not a complete run folder")
        try:
            return build_config(yaml_load(self.config.read_text()) or {})
        except (yaml.YAMLError, UnicodeDecodeError):
            raise UserError(
                f"{self.config} is corrupted (not YAML); retrain or restore it"
            ) from None
        except ConfigError as exc:
            raise UserError(f"{self.config} is not a config of this version ({exc})") from None

    def read_manifest(self) -> dict[str, Any]:
        """``manifest.json``; a UserError if the folder has none (not a run folder)."""
        if not self.manifest.is_file():
            raise UserError(
                f"{self.path} is not a run folder (no {self.MANIFEST}); train one first"
            )
        return read_result_json(self.manifest, "retrain or restore it")

    def trained_steps(self) -> int | None:
        """Env steps behind the final model (None: no final model yet)."""
        if not self.has_model():
            return None
        if self.model_info.is_file():
            info = read_result_json(self.model_info, "retrain the run or restore the file")
            if not isinstance(info, dict) or not isinstance(info.get("steps"), int):
                raise UserError(
                    f"{self.model_info} is corrupted; retrain the run or restore the file"
                )
            return info["steps"]
        return self.read_config().training.total_steps  # folders from before model.json

    def check_config(self, cfg: Config, clash: Clash) -> None:
        """Refuse (a UserError) to go on in this folder if it holds another config than
        ``cfg``: the one check of training (``"resume"``: only the step budget,
        ``training.total_steps``, may change), sweeps (``"sweep"``: a finished run, which
        must have its config) and evaluations (``"evaluate"``). See :data:`CLASHES`."""
        from uavsim.config.loader import first_difference

        how = CLASHES[clash]
        if not how.required and not self.config.is_file():
            return
        old = self.read_config()
        if how.budget_may_change:
            total = cfg.training.total_steps
            old = old.model_copy(
                update={"training": old.training.model_copy(update={"total_steps": total})}
            )
        if (diff := first_difference(old, cfg)) is not None:
            raise UserError(
                f"{self.path} {how.holds} another config (differs at {diff}); {how.fix}"
            )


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
    for manifest in sorted(root.rglob(RunFolder.MANIFEST)):
        info = read_result_json(manifest, "retrain that run or restore the file")
        if schemes is None or info.get("scheme") in schemes:
            runs.append(RunRecord(manifest.parent, info["scheme"], int(info.get("seed", 0))))
    return sorted(runs, key=lambda r: (r.scheme, r.seed, str(r.path)))


def find_training_runs(root: Path, schemes: tuple[str, ...] | None = None) -> list[RunRecord]:
    """The run folders below ``root`` that were trained here (they hold a ``curve.csv``);
    evaluation-only folders (``evaluate RUN --out DIR``, schemes without training) are
    left out."""
    return [r for r in find_runs(root, schemes) if RunFolder(r.path).curve.is_file()]


def read_run_config(run_dir: Path) -> Config:
    """The resolved :class:`~uavsim.config.Config` of a run folder's ``config.yaml``."""
    return RunFolder(run_dir).read_config()


def trained_steps(run_dir: Path) -> int | None:
    """Env steps behind ``run_dir/model.zip`` (``plan.json`` for plan-search; None: no
    final model yet)."""
    return RunFolder(run_dir).trained_steps()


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
    if not RunFolder(run.path).eval().summary.is_file():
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
    return read_result_csv(RunFolder(run.path).curve, ["env_steps", "mean_satisfaction"], fix)


def read_layout(run: RunRecord) -> dict:
    return read_result_json(
        RunFolder(run.path).eval().layout, f"run `uavsim evaluate {run.path}` first"
    )
