"""The controller interface: what chooses the actions of every scenario, slot by slot."""

from __future__ import annotations

from typing import Protocol

import numpy as np

from uavsim.sim.view import SimView


class Controller(Protocol):
    """Chooses the actions of every scenario of a simulator, slot by slot, from the
    observation and a read-only view of the simulator (its layout, static parameters
    and state arrays: :class:`~uavsim.sim.view.SimView`)."""

    def reset(self, view: SimView) -> None: ...

    def act(self, obs: np.ndarray, view: SimView) -> np.ndarray:
        """obs (B, obs_size) → actions (B, action_size) in [−1, 1]."""
        ...
