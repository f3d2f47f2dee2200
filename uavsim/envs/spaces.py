"""Observation and action spaces of a simulator (shared by the single and batched env)."""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from uavsim.sim.simulator import Simulator


def observation_space(sim: Simulator) -> spaces.Box:
    return spaces.Box(-1.0, 1.0, shape=(sim.obs_size,), dtype=np.float32)


def action_space(sim: Simulator) -> spaces.Box:
    return spaces.Box(-1.0, 1.0, shape=(sim.action_layout.size,), dtype=np.float32)


def split_info(info: dict, index: int) -> dict:
    """The info of scenario ``index`` from the batched info dict (arrays → their row)."""
    out: dict = {}
    for key, val in info.items():
        if isinstance(val, dict):
            out[key] = split_info(val, index)
        else:
            row = val[index]
            out[key] = row.item() if np.ndim(row) == 0 else row
    return out
