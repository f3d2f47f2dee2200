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


# ---------------------------------------------------------------- cruise commands
V_STAR = 9.738  # the energy-optimal speed of the default propulsion parameters, m/s


def test_cruise_zero_action_holds_the_energy_optimal_flight() -> None:
    """u = 0 keeps a level flight at V* on its heading: no acceleration at all."""
    v0 = V_STAR * np.array([0.6, 0.8, 0.0])
    np.testing.assert_allclose(step_once("cruise", v0, np.zeros(3)), v0, atol=2e-3)


def test_cruise_full_turn_rotates_by_a_max_over_v() -> None:
    """u_turn = 1 turns the heading by a_max/V·δt (radius V²/a_max) at constant speed."""
    v0 = np.array([V_STAR, 0.0, 0.0])
    v1 = step_once("cruise", v0, np.array([1.0, 0.0, 0.0]))
    turn = 5.0 / V_STAR  # a_max 5 m/s², δt 1 s
    np.testing.assert_allclose(v1, V_STAR * np.array([np.cos(turn), np.sin(turn), 0.0]), atol=2e-3)
    right = step_once("cruise", v0, np.array([-1.0, 0.0, 0.0]))
    np.testing.assert_allclose(right[1], -v1[1], atol=1e-12)


def test_cruise_speed_and_climb_commands() -> None:
    """u_speed scales V* by 1 ± cruise_speed_range (0.5); u_climb is a vertical speed v_max·u."""
    v0 = np.array([V_STAR, 0.0, 0.0])
    slow = step_once("cruise", v0, np.array([0.0, -1.0, 0.0]))  # Δv = V*/2 < a_max δt
    np.testing.assert_allclose(slow, [0.5 * V_STAR, 0.0, 0.0], atol=2e-3)
    climb = step_once("cruise", v0, np.array([0.0, 0.0, 0.2]))  # v_z = 4 m/s
    np.testing.assert_allclose(climb, [V_STAR, 0.0, 4.0], atol=2e-3)


def test_cruise_from_rest_heads_for_the_box_centre() -> None:
    """Without horizontal speed (at rest, or stopped by a wall) the heading points from
    the UAV to the centre of the box; one slot then adds a_max δt along it."""
    cfg = load_config(overrides=["action.motion_mode=cruise", "scene.n_uavs=1", "users.n_users=4"])
    sim = Simulator(cfg, make_streams(0, 1))
    sim.reset()
    sim.state.q[:] = [150.0, 250.0 - 100.0 * np.sqrt(3.0), 125.0]  # the centre lies at 60°
    sim.state.v[:] = 0.0
    sim.step(np.zeros((1, sim.action_layout.size)))
    np.testing.assert_allclose(sim.state.v[0, 0], 5.0 * np.array([0.5, np.sqrt(0.75), 0.0]))


def test_cruise_zero_action_lasts_the_episode_on_the_default_battery() -> None:
    """At u = 0 every UAV draws P(V*) = 97.7 W once at speed, under the 100 W that 20 kJ
    over 200 slots allow: all of them are alive at the end, where in acceleration mode the
    zero action (hovering, 138 W) empties every battery near slot 145."""
    alive = {}
    for mode in ("cruise", "acceleration"):
        cfg = load_config(overrides=[f"action.motion_mode={mode}"])
        sim = Simulator(cfg, make_streams(0, 1))
        sim.reset()
        zero = np.zeros((1, sim.action_layout.size))
        for _ in range(sim.n_slots):
            *_, info = sim.step(zero)
        alive[mode] = int((~info["failed"][0]).sum())
    assert alive == {"cruise": 3, "acceleration": 0}


def test_cruise_command_inverts_the_cruise_acceleration() -> None:
    """Inside the cruise envelope the command of a velocity v_des asks for exactly
    a = (v_des − v)/δt; outside it the action is clipped to [−1, 1]."""
    from uavsim.physics.kinematics import CruiseEnvelope, cruise_acceleration, cruise_command

    rng = np.random.default_rng(0)
    q = rng.uniform(0.0, 500.0, (200, 3))
    heading = rng.uniform(-np.pi, np.pi, 200)
    speed = rng.uniform(0.5, 15.0, 200)
    v = np.stack([speed * np.cos(heading), speed * np.sin(heading), rng.normal(0, 1, 200)], -1)
    env = CruiseEnvelope(np.array([250.0, 250.0, 125.0]), V_STAR, 0.5, 5.0, 20.0, 1.0)
    new_speed = V_STAR * rng.uniform(0.5, 1.5, 200)
    turn = rng.uniform(-1.0, 1.0, 200) * 5.0 / new_speed  # within a_max/V·δt
    v_des = np.stack(
        [new_speed * np.cos(heading + turn), new_speed * np.sin(heading + turn), v[:, 2] + 1], -1
    )
    u = cruise_command(q, v, v_des, env)
    assert np.all(np.abs(u) <= 1.0 + 1e-12)
    np.testing.assert_allclose(cruise_acceleration(q, v, u, env), v_des - v, atol=1e-9)
    far = cruise_command(q, v, -10.0 * v_des, env)  # too fast, turning too hard
    assert np.all(np.abs(far) <= 1.0) and np.all(far[:, 1] == 1.0)
