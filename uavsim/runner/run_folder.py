"""Run folders: everything needed to reproduce a run, written atomically.

A run folder holds ``config.yaml`` (resolved), ``manifest.json`` (scheme, seed, command,
git commit, package versions), ``curve.csv`` (learning curve), ``checkpoints/`` and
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

from uavsim.config.loader import build_config, config_hash, config_to_dict, yaml_load
from uavsim.config.models import Config
from uavsim.errors import UserError
from uavsim.result_files import atomic_write_text, read_result_json

PACKAGES = ("uavsim", "numpy", "scipy", "torch", "stable-baselines3", "gymnasium", "pydantic")
REPO_ROOT = Path(__file__).resolve().parents[2]


def atomic_write_csv(df: pd.DataFrame, path: Path) -> None:
    atomic_write_text(path, df.to_csv(index=False, float_format="%.10g"))


CODE_PATHS = (".", ":(exclude)results", ":(exclude)figures")


def git_commit(root: Path = REPO_ROOT) -> dict[str, Any]:
    """The commit of the code at ``root`` and whether its code or configs differ from it."""

    def git(*args: str) -> str:
        return subprocess.run(
            ["git", *args], cwd=root, capture_output=True, text=True, timeout=10
        ).stdout.strip()

    try:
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
    atomic_write_text(run_dir / "config.yaml", yaml.safe_dump(config_to_dict(cfg), sort_keys=False))
    manifest = {
        "scheme": scheme,
        "seed": cfg.seed,
        "config_hash": config_hash(cfg),
        "command": " ".join(["uavsim", *sys.argv[1:]]) if sys.argv else "",
        "git": git_commit(),
        "packages": package_versions(),
        **extra,
    }
    atomic_write_text(run_dir / "manifest.json", json.dumps(manifest, indent=2, sort_keys=True))


def read_manifest(run_dir: Path) -> dict[str, Any]:
    path = Path(run_dir) / "manifest.json"
    if not path.is_file():
        raise UserError(f"{run_dir} is not a run folder (no manifest.json); train one first")
    return read_result_json(path, "retrain or restore it")


def read_run_config(run_dir: Path) -> Config:
    path = Path(run_dir) / "config.yaml"
    if not path.is_file():
        raise UserError(f"{run_dir} has no config.yaml; it is not a complete run folder")
    try:
        data = yaml_load(path.read_text())
    except (yaml.YAMLError, UnicodeDecodeError):
        raise UserError(f"{path} is corrupted (not YAML); retrain or restore it") from None
    return build_config(data or {})
