"""Helpers shared by several test modules (imported as ``from _helpers import ...``)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

# A small, fast scenario (20 slots, few UDs) for env and determinism tests.
SMALL_OVERRIDES = [
    "scene.duration=20",
    "scene.n_uavs=2",
    "users.n_users=6",
    "channel.antennas_x=2",
    "channel.antennas_y=2",
]


# A tiny training budget for CLI tests: 10-slot episodes, 2 envs, 20-step rollouts.
TINY_TRAINING = {
    "scene.duration": 10,
    "users.n_users": 8,
    "training.n_envs": 2,
    "training.ppo.n_steps": 20,
    "training.ppo.batch_size": 20,
    "training.ddpg.learning_starts": 10,
    "training.checkpoint_every": 40,
}


# A tiny sweep file: N ∈ {1, 2}, a controller and a learner, one seed (4 runs).
TINY_SWEEP = """
figure: fig5
label: number of UAVs N
key: scene.n_uavs
values: [1, 2]
schemes: [fixed, proposed]
seeds: [0]
"""


def scripts_and_their_tests(
    folder: Path, test_file: Path, loader: str
) -> tuple[set[str], set[str]]:
    """(the scripts of ``folder``, those whose ``main()`` a test of ``test_file`` calls:
    ``loader("name").main(``, or ``script = loader("name")`` … ``script.main(``), so
    that none can rot unnoticed. Every file but a README counts as a script."""
    scripts = {p.stem for p in folder.iterdir() if p.is_file() and p.suffix != ".md"}
    called: set[str] = set()
    for test in test_file.read_text().split("\ndef test_")[1:]:
        called |= set(re.findall(loader + r'\("(\w+)"\)\.main\(', test))
        if "script.main(" in test:
            called |= set(re.findall(r"script = " + loader + r'\("(\w+)"\)', test))
    return scripts, called


def set_args(overrides: dict) -> list[str]:
    """``{"a.b": 1}`` → ``["--set", "a.b=1"]`` for the CLI."""
    return [arg for key, val in overrides.items() for arg in ("--set", f"{key}={val}")]


def complex_normal(rng: np.random.Generator, shape: tuple[int, ...]) -> np.ndarray:
    return rng.standard_normal(shape) + 1j * rng.standard_normal(shape)


def curve_run(
    path: Path,
    scheme: str,
    seed: int,
    sat: np.ndarray,
    p_max: float = 30,
    *,
    budget: int | None = None,
    model: bool = True,
    model_steps: int | None = None,
    evaluated: bool = True,
) -> None:
    """A run folder as `train` leaves it: manifest, config (seed, budget: default the
    curve's end), one curve row per 100 steps, the final model (model.zip, model.json
    of ``model_steps``, default the budget) and eval/summary.json; a budget beyond the
    curve's end, a model short of it, ``model=False`` or ``evaluated=False`` make it
    an unfinished run."""
    steps = 100 * np.arange(1, len(sat) + 1)
    budget = int(steps[-1]) if budget is None else budget
    path.mkdir(parents=True)
    (path / "manifest.json").write_text(json.dumps({"scheme": scheme, "seed": seed}))
    cfg = {"seed": seed, "channel": {"p_max_dbm": p_max}, "training": {"total_steps": budget}}
    (path / "config.yaml").write_text(yaml.safe_dump(cfg))
    pd.DataFrame({"env_steps": steps, "mean_satisfaction": sat}).to_csv(path / "curve.csv")
    if model:
        (path / "model.zip").write_bytes(b"")
        done = budget if model_steps is None else model_steps
        (path / "model.json").write_text(json.dumps({"steps": done}))
    if evaluated:
        (path / "eval").mkdir()
        (path / "eval" / "summary.json").write_text("{}\n")
