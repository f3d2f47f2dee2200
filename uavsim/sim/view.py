"""What a controller sees of the simulator: a read-only view.

Controllers (``act(obs, view)``) plan from the layout, the static parameters and the
state arrays, but cannot step, reset or change the simulator: every array of
:attr:`SimView.state` is a read-only view (writing to it raises), and the view has no
``step``, ``reset``, battery or stream to touch.
"""

from __future__ import annotations

from dataclasses import fields
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # the simulator module builds views of itself
    from uavsim.sim.simulator import SimState, Simulator


def _read_only(x: object) -> object:
    if isinstance(x, np.ndarray):
        v = x.view()
        v.flags.writeable = False
        return v
    return x


class SimView:
    """A read-only view of a :class:`~uavsim.sim.simulator.Simulator`."""

    # the static parameters and components a controller may use, as the simulator has them
    STATIC = (
        "cfg", "B", "N", "K", "Nr", "cap", "n_slots", "lo", "hi", "lam", "target",
        "class_probs", "action_layout", "obs_layout", "channel", "motion",
    )  # fmt: skip

    def __init__(self, sim: Simulator):
        self._sim = sim
        for name in self.STATIC:
            setattr(self, name, _read_only(getattr(sim, name)))

    @property
    def state(self) -> SimState:
        """The current slot's state, every array read-only."""
        st = self._sim.state
        return type(st)(**{f.name: _read_only(getattr(st, f.name)) for f in fields(st)})

    @property
    def episode_seeds(self) -> list[np.random.SeedSequence]:
        """Each scenario's seed sequence (a controller's own noise derives from it, so it
        never draws from the scenario's streams)."""
        return [g.bit_generator.seed_seq for g in self._sim.rngs]
