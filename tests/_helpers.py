"""Helpers shared by several test modules (imported as ``from _helpers import ...``)."""

from __future__ import annotations

import numpy as np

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


def set_args(overrides: dict) -> list[str]:
    """``{"a.b": 1}`` → ``["--set", "a.b=1"]`` for the CLI."""
    return [arg for key, val in overrides.items() for arg in ("--set", f"{key}={val}")]


def complex_normal(rng: np.random.Generator, shape: tuple[int, ...]) -> np.ndarray:
    return rng.standard_normal(shape) + 1j * rng.standard_normal(shape)
