"""Controllers see a read-only view of the simulator (uavsim.sim.view), not the simulator."""

from __future__ import annotations

import numpy as np
import pytest

from uavsim.config import load_config
from uavsim.runner.evaluation import evaluate_controller
from uavsim.schemes import get_scheme
from uavsim.sim.simulator import Simulator, make_streams
from uavsim.sim.view import SimView


def test_the_view_cannot_change_the_simulator() -> None:
    sim = Simulator(load_config(preset="smoke"), make_streams(0, 2))
    sim.reset()
    view = sim.view
    assert not hasattr(view, "step") and not hasattr(view, "reset")
    assert not hasattr(view, "rngs") and not hasattr(view, "battery_j")
    for name in ("q", "v", "energy", "failed", "urgency", "ud", "cylinders"):
        with pytest.raises(ValueError, match="read-only"):
            getattr(view.state, name)[...] = 0
    with pytest.raises(ValueError, match="read-only"):
        view.lo[0] = 1.0
    sim.step(np.zeros((2, sim.action_layout.size)))
    assert view.state.t == sim.state.t == 1  # the view follows the current slot
    assert np.array_equal(view.state.q, sim.state.q)


def test_evaluation_hands_controllers_the_view() -> None:
    """Every controller of an evaluation gets the view, and the heuristic plans from it."""
    cfg = load_config(preset="smoke")
    seen: list[object] = []
    inner = get_scheme("heuristic").controller(cfg)

    class Spy:
        def reset(self, view):
            seen.append(view)
            inner.reset(view)

        def act(self, obs, view):
            seen.append(view)
            return inner.act(obs, view)

    res = evaluate_controller(cfg, Spy(), 1)
    assert seen and all(isinstance(v, SimView) for v in seen)
    assert res.metrics["mean_satisfaction"].iloc[0] > 0.5
