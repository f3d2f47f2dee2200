"""The velocity-command motion mode is an acceleration a = (v_cmd − v)/δt within limits."""

from __future__ import annotations

import numpy as np

from uavsim.config import load_config
from uavsim.sim import Simulator, make_streams


def step_once(mode: str, v0: np.ndarray, u: np.ndarray) -> np.ndarray:
    cfg = load_config(
        overrides=[
            f"action.motion_mode={mode}",
            "action.association=gain",
            "scene.n_uavs=1",
            "users.n_users=4",
        ]
    )
    sim = Simulator(cfg, make_streams(0, 1))
    sim.reset()
    sim.state.q[:] = [250.0, 250.0, 125.0]
    sim.state.v[:] = v0
    sim.step(u[None])
    return sim.state.v[0, 0]


def test_reachable_command_is_met_in_one_slot() -> None:
    v0 = np.array([2.0, 0.0, 0.0])
    u = np.array([0.2, 0.1, 0.0])  # v_cmd = (4, 2, 0) m/s: Δv = 2.8 m/s ≤ a_max δt = 5
    np.testing.assert_allclose(step_once("velocity", v0, u), [4.0, 2.0, 0.0], atol=1e-12)


def test_unreachable_command_is_limited_by_a_max() -> None:
    v0 = np.zeros(3)
    u = np.array([1.0, 0.0, 0.0])  # v_cmd = 20 m/s: one slot adds at most a_max δt = 5 m/s
    np.testing.assert_allclose(step_once("velocity", v0, u), [5.0, 0.0, 0.0], atol=1e-12)
    # acceleration mode with the same action also gives 5 m/s: a = a_max · 1
    np.testing.assert_allclose(step_once("acceleration", v0, u), [5.0, 0.0, 0.0], atol=1e-12)


def test_zero_command_brakes() -> None:
    v0 = np.array([3.0, -4.0, 0.0])  # 5 m/s: stopped within one slot
    np.testing.assert_allclose(step_once("velocity", v0, np.zeros(3)), np.zeros(3), atol=1e-12)
    np.testing.assert_allclose(step_once("acceleration", v0, np.zeros(3)), v0, atol=1e-12)
