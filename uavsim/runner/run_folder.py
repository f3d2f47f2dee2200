"""Run folders: everything needed to reproduce a run, written atomically (its layout:
:class:`~uavsim.result_files.RunFolder`).

A run folder holds ``config.yaml`` (resolved), ``manifest.json`` (scheme and its metadata,
seed, command, git commit, package versions, and ``resumes``: each resume's step, command
and commit),
``curve.csv`` (learning curve), ``checkpoints/`` and
``model.zip``; evaluation adds ``eval/metrics.csv`` and ``eval/trajectory.csv``.
"""

from __future__ import annotations

import json
import platform
import subprocess
import sys
from importlib import metadata
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from uavsim.config.loader import config_hash, config_to_dict
from uavsim.config.models import Config
from uavsim.errors import UserError
from uavsim.result_files import (  # read_run_config, trained_steps: re-exported
    RunFolder,
    atomic_write_text,
    read_run_config,  # noqa: F401
    trained_steps,  # noqa: F401
)

PACKAGES = ("uavsim", "numpy", "scipy", "torch", "stable-baselines3", "gymnasium", "pydantic")
REPO_ROOT = Path(__file__).resolve().parents[2]


CURVE_COLUMNS = [
    "env_steps",
    "episode",
    "mean_satisfaction",
    "std_satisfaction",
    "mean_return",
    "violations_per_episode",
    "uav_failures",
    "wall_time_s",  # timing column: differs between identical runs
]


def atomic_write_csv(df: pd.DataFrame, path: Path) -> None:
    atomic_write_text(path, df.to_csv(index=False, float_format="%.10g"))


CODE_PATHS = (".", ":(exclude)results", ":(exclude)figures")


def git_commit(root: Path = REPO_ROOT) -> dict[str, Any]:
    """The commit of the code at ``root`` and whether its code or configs differ from it;
    outside a git checkout (an installed wheel) no commit, and the package's version."""

    def git(*args: str) -> str:
        # --no-optional-locks: status must not rewrite the index (taking .git/index.lock),
        # or a run killed mid-call (Ctrl-C, a killed sweep, the timeout) leaves a stale
        # lock that blocks the user's next commit
        return subprocess.run(
            ["git", "--no-optional-locks", *args],
            cwd=root, capture_output=True, text=True, timeout=10,
        ).stdout.strip()  # fmt: skip

    try:
        # an installed wheel (site-packages) is no checkout, even inside someone's repo:
        # its manifest names the package version (``packages.uavsim``) instead
        if Path(git("rev-parse", "--show-toplevel") or "/nonexistent").resolve() != root.resolve():
            return {"commit": None, "dirty": None, "package": package_versions()["uavsim"]}
        commit = git("rev-parse", "HEAD")
        # the code and configs: the result and figure files the runs themselves write
        # (say a committed sweep CSV rebuilt as its runs land) do not make a tree dirty
        dirty = bool(git("status", "--porcelain", "--untracked-files=no", "--", *CODE_PATHS))
    except (OSError, subprocess.SubprocessError):
        return {"commit": None, "dirty": None}
    return {"commit": commit or None, "dirty": dirty if commit else None}


def package_versions() -> dict[str, str]:
    out = {"python": platform.python_version()}
    for name in PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def write_manifest(run_dir: Path, cfg: Config, scheme: str, extra: dict[str, Any]) -> None:
    text = yaml.safe_dump(config_to_dict(cfg), sort_keys=False)
    atomic_write_text(RunFolder(run_dir).config, text)
    manifest = {
        "scheme": scheme,
        "seed": cfg.seed,
        "config_hash": config_hash(cfg),
        "command": _command(),
        "git": git_commit(),
        "packages": package_versions(),
        "scheme_meta": _scheme_meta(scheme),
        **extra,
    }
    _write_manifest_file(run_dir, manifest)


def _scheme_meta(scheme: str) -> dict[str, Any] | None:
    """The registered scheme's metadata as the manifest records it, for plotting and
    claims (which read result files, not the schemes)."""
    from uavsim.schemes import get_scheme

    try:
        return get_scheme(scheme).meta.record()
    except UserError:  # not a registered scheme: nothing to record
        return None


def _write_manifest_file(run_dir: Path, manifest: dict[str, Any]) -> None:
    text = json.dumps(manifest, indent=2, sort_keys=True)
    atomic_write_text(RunFolder(run_dir).manifest, text)


def record_resume(run_dir: Path, from_step: int) -> None:
    """Append this resume to the manifest's ``resumes`` list (step, command, commit).

    An SB3 run resumed from a checkpoint collects a new rollout where the uninterrupted
    run would have updated on its own, so it goes on statistically like the uninterrupted
    run, not bit for bit: such a folder does not reproduce by its command. (A plan-search
    resume draws what the uninterrupted search would have; it is recorded all the same.)"""
    manifest = read_manifest(run_dir)
    entry = {"from_step": int(from_step), "command": _command(), "git": git_commit()}
    manifest["resumes"] = [*manifest.get("resumes", []), entry]
    _write_manifest_file(run_dir, manifest)


def _command() -> str:
    return " ".join(["uavsim", *sys.argv[1:]]) if sys.argv else ""


def read_manifest(run_dir: Path) -> dict[str, Any]:
    return RunFolder(run_dir).read_manifest()


def check_training_folder(
    run_dir: Path,
    cfg: Config,
    *,
    resume: bool,
    model_file: str,
    interrupted: str | None,
    target_steps: int,
) -> bool:
    """Refuse to train into ``run_dir`` unless it is new or empty, or ``resume`` is given;
    on resume, refuse a folder trained with another config (only the step budget,
    ``training.total_steps``, may change). One set of checks for every learner.

    model_file: the learner's final model (``model.zip``, ``plan.json``); interrupted:
    what an interrupted run left (e.g. "checkpoint at step 2000"), or None; target_steps:
    the env steps this call would train to. Returns True when a resume finds the run
    finished (a final model of at least ``target_steps``): the caller leaves it as it is."""
    folder = RunFolder(run_dir)
    if (folder.path / model_file).exists() and not resume:
        raise UserError(f"{run_dir} already holds a trained model; use --resume or another --out")
    if folder.has_files() and not resume:
        if interrupted:
            raise UserError(
                f"{run_dir} holds an interrupted run ({interrupted}); "
                "add --resume to continue it, or use another --out"
            )
        raise UserError(f"{run_dir} is not empty; use --resume to continue it or another --out")
    if not resume:
        return False
    folder.check_config(cfg, "resume")
    done = folder.trained_steps()
    return done is not None and done >= target_steps


def announce_start(
    run_dir: Path, resume: bool, from_step: int | None, *, bit_exact: bool = False
) -> None:
    """Tell stderr where training starts: "resuming RUN from step N" (and, unless the
    learner resumes ``bit_exact``, that the run now matches its command statistically
    only), or, when a resume finds a non-empty folder without a checkpoint, that it
    starts from step 0."""
    if from_step is not None:
        note = (
            ""
            if bit_exact
            else (
                " (recorded in its manifest: from here it matches an uninterrupted run "
                "statistically, not bit for bit)"
            )
        )
        print(f"resuming {run_dir} from step {from_step}{note}", file=sys.stderr, flush=True)
    elif resume and (folder := RunFolder(run_dir)).has_files():
        print(
            f"no checkpoint in {folder.checkpoints} to resume from; training from step 0",
            file=sys.stderr,
            flush=True,
        )
