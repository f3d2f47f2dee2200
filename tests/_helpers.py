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


def complex_normal(rng: np.random.Generator, shape: tuple[int, ...]) -> np.ndarray:
    return rng.standard_normal(shape) + 1j * rng.standard_normal(shape)
