"""Observation and action spaces of a simulator (shared by the single and batched env)."""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from uavsim.sim.simulator import Simulator


def observation_space(sim: Simulator) -> spaces.Box:
    return spaces.Box(-1.0, 1.0, shape=(sim.obs_size,), dtype=np.float32)


def action_space(sim: Simulator) -> spaces.Box:
    return spaces.Box(-1.0, 1.0, shape=(sim.action_layout.size,), dtype=np.float32)


def split_infos(info: dict, n: int) -> list[dict]:
    """Every scenario's info at once: ``[split_info(info, i) for i in range(n)]``.

    Each batched array is converted once rather than once per scenario: a (B,) array
    becomes Python scalars by ``tolist()`` (the same values and types as ``.item()``),
    a (B, ...) array its rows (views, as with indexing).
    """
    columns = [_rows(val, n) for val in info.values()]
    return [dict(zip(info, row, strict=True)) for row in zip(*columns, strict=True)]


def _rows(val: dict | np.ndarray, n: int) -> list:
    """The n per-scenario entries of one batched info value (see :func:`split_infos`)."""
    if isinstance(val, dict):
        return split_infos(val, n)
    if np.ndim(val) == 1:
        return np.asarray(val).tolist()
    return list(val)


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
