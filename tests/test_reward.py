"""Reward terms (docs/model.md §8.6) by hand, directly and through the simulator."""

from __future__ import annotations

import math

import numpy as np
import pytest

from uavsim.config import load_config
from uavsim.config.models import RewardConfig
from uavsim.envs import UAVNetworkEnv
from uavsim.sim.phases import Violations
from uavsim.sim.reward import compute_reward


def test_compute_reward_hand_case():
    """Defaults κ0 = 0.5, κ1 = κ2 = κ3 = 0.2, κ4 = 1, κ5 = κ6 = 0.02, unit 10 m:
    satisfaction mean(1, 0)            = 0.5
    flat       0.5·2 violating UAVs    = 1.0  (both: UAV 1 is inside the rectangle)
    boundary   0.2·(10 m/10)²          = 0.2
    cylinder   0.2·(20 m/10)²          = 0.8
    rectangle  0.2·(5 m/10)²           = 0.05
    collision  1·e^(−1.5/3) (one pair) = 0.60653
    bonus      0.02·0.5 + 0.02·0.25    = 0.015
    total = 0.5 − 1.0 − 0.2 − 0.8 − 0.05 − 0.60653 + 0.015 = −2.14153."""
    pair_dist = np.array([[[0.0, 1.5], [1.5, 0.0]]])
    pair_close = np.array([[[False, True], [True, False]]])  # both triangles: counted once
    violations = Violations(
        overshoot=np.array([[10.0, 0.0]]),
        cyl_depth=np.array([[[20.0], [0.0]]]),
        rect_depth=np.array([[[0.0], [5.0]]]),
        pair_dist=pair_dist,
        pair_close=pair_close,
        d_min=3.0,
    )
    terms = compute_reward(
        RewardConfig(),
        sat=np.array([[1.0, 0.0]]),
        violations=violations,
        bonus_cyl=np.array([[[0.5], [0.0]]]),
        bonus_rect=np.array([[[0.0], [0.25]]]),
    )
    assert terms.satisfaction[0] == pytest.approx(0.5)
    assert terms.flat[0] == pytest.approx(1.0)
    assert terms.boundary[0] == pytest.approx(0.2)
    assert terms.cylinder[0] == pytest.approx(0.8)
    assert terms.rectangle[0] == pytest.approx(0.05)
    assert terms.collision[0] == pytest.approx(math.exp(-0.5))
    assert terms.bonus[0] == pytest.approx(0.015)
    assert terms.total[0] == pytest.approx(-2.14153, abs=1e-5)


def _fixed_env(extra: list[str]) -> UAVNetworkEnv:
    cfg = load_config(
        overrides=[
            "action.motion=false",
            "action.association=gain",
            "scene.duration=5",
            "scene.n_uavs=2",
            *extra,
        ]
    )
    env = UAVNetworkEnv(cfg)
    env.reset(seed=0)
    return env


def test_uav_inside_cylinder_is_an_obstacle_violation():
    env = _fixed_env(["obstacles.h_obs=130"])
    cx, cy, r = env.sim.state.cylinders[0, 0]
    # UAV 0 at the centre of cylinder 0 at 110 m < h_obs: depth = R. UAV 1 far above all.
    env.sim.state.q[0] = [[cx, cy, 110.0], [cx, cy, 140.0]]
    _, _, _, _, info = env.step(np.zeros(env.action_space.shape, dtype=np.float32))
    assert info["violations"]["obstacle"] == 1
    assert info["violations"]["collision"] == 0  # 30 m apart
    assert info["violating_uavs"] == 1
    assert info["reward_terms"]["cylinder"] == pytest.approx(0.2 * (r / 10.0) ** 2)
    assert info["reward_terms"]["flat"] == pytest.approx(0.5)


def test_close_uavs_are_a_collision_violation():
    env = _fixed_env([])
    # Two UAVs 1.5 m apart in open air above every obstacle.
    env.sim.state.q[0] = [[250.0, 250.0, 140.0], [251.5, 250.0, 140.0]]
    _, _, _, _, info = env.step(np.zeros(env.action_space.shape, dtype=np.float32))
    assert info["violations"]["collision"] == 2  # both UAVs violate
    assert info["violating_uavs"] == 2
    assert info["reward_terms"]["collision"] == pytest.approx(math.exp(-0.5))  # one pair
    assert info["reward_terms"]["flat"] == pytest.approx(2 * 0.5)


def _one_uav_one_cylinder(extra: list[str] = ()) -> UAVNetworkEnv:
    """One fixed UAV that serves all 10 UDs (capacity 16), one cylinder holding the
    indoor UDs, no rectangles."""
    return _fixed_env(
        [
            "scene.n_uavs=1",
            "users.n_users=10",
            "obstacles.n_cylinders=1",
            "obstacles.n_rectangles=0",
            *extra,
        ]
    )


@pytest.mark.parametrize(
    "where, expected",
    [
        ("5 m outside, below H_obs", 0.02 * math.exp(-0.5)),  # κ5·e^(−gap/d_safe)
        ("15 m outside, below H_obs", 0.0),  # beyond d_safe = 10 m
        ("above the footprint", 0.02),  # gap ≤ 0 above H_obs: e^0
    ],
)
def test_approach_bonus_by_hand(where, expected):
    env = _one_uav_one_cylinder(["reward.shaping=0"])
    st = env.sim.state
    cx, cy, r = st.cylinders[0, 0]
    assert (st.ud_obstacle[0] == 0).sum() == 2  # round(0.2·10) indoor UDs, in cylinder 0
    side = -1.0 if cx > env.sim.hi[0] / 2 else 1.0  # towards the middle of the box
    gap = {"5 m": 5.0, "15 ": 15.0}.get(where[:3], -r)
    z = 130.0 if gap < 0 else 110.0  # H_obs = 120 m
    st.q[0] = [[cx + side * (r + gap), cy, z]]
    _, _, _, _, info = env.step(np.zeros(env.action_space.shape, dtype=np.float32))
    assert (info["serving"] == 0).all()  # the UAV serves the indoor UDs too
    assert info["reward_terms"]["bonus"] == pytest.approx(expected)


def test_boundary_shaping_is_the_potential_difference_kept_in_the_state():
    """A UAV 10 m inside the x = 0 face, margin 20 m: Φ = −((20 − 10)/20)² = −0.25. With
    Φ(s) set to 0 the first slot's shaping is 0.5·(0.99·Φ′ − 0); the simulator keeps Φ′,
    so the next slot (the UAV does not move) gets 0.5·(0.99 − 1)·Φ′."""
    env = _one_uav_one_cylinder()
    st = env.sim.state
    st.q[0] = [[10.0, env.sim.hi[1] / 2, 125.0]]  # 25 m from the z faces (margin 12.5 m)
    st.phi[:] = 0.0
    zero = np.zeros(env.action_space.shape, dtype=np.float32)
    steps = [env.step(zero) for _ in range(2)]
    terms = [info["reward_terms"] for *_, info in steps]
    assert terms[0]["shaping"] == pytest.approx(0.5 * 0.99 * -0.25)
    assert terms[1]["shaping"] == pytest.approx(0.5 * (0.99 - 1.0) * -0.25)
    for (_, reward, *_), t in zip(steps, terms, strict=True):  # the sum of its signed terms
        signed = t["satisfaction"] + t["bonus"] + t["shaping"]
        signed -= t["flat"] + t["boundary"] + t["cylinder"] + t["rectangle"] + t["collision"]
        assert reward == pytest.approx(signed) and t["satisfaction"] > 0


def test_energy_potential_by_hand():
    """Need at P_min = 100 W for 150 slots of 1 s: 15 kJ of a 20 kJ battery. Shortfalls:
    none at 16 kJ, 3/20 at 12 kJ, and 1 for a failed UAV."""
    from uavsim.sim.reward import energy_potential

    energy = np.array([[16e3, 12e3, 0.0]])
    failed = np.array([[False, False, True]])
    phi = energy_potential(energy, failed, 150, 100.0, 1.0, 20e3)
    assert phi == pytest.approx([-1.15])
    assert energy_potential(energy, failed, 0, 100.0, 1.0, 20e3) == pytest.approx([-1.0])


def test_energy_shaping_telescopes_and_prices_a_failure_when_it_happens():
    """Two hovering UAVs (138 W, above the 97.7 W of the max-endurance speed) with 1.5 kJ
    for 20 slots: each starts short of the 1.95 kJ that 20 slots at P_min need, falls
    further short every slot, and fails in slot 11. With γ = 1 the energy terms of the
    episode sum to −Φ_E(s₀); the failure slot's term is negative, the term after it 0,
    and the episode's other reward terms are those of the run without the shaping."""
    base = ["scene.duration=20", "energy.battery_j=1500", "reward.shaping_gamma=1"]
    env = _fixed_env([*base, "reward.energy_shaping=1"])
    off = _fixed_env(base)
    assert env.sim.p_min_w == pytest.approx(97.7, abs=0.05)
    phi0 = env.sim.state.phi_energy[0]
    assert phi0 == pytest.approx(-2 * (20 * env.sim.p_min_w - 1500) / 1500)
    zero = np.zeros(env.action_space.shape, dtype=np.float32)
    on_steps = [env.step(zero) for _ in range(20)]
    off_steps = [off.step(zero) for _ in range(20)]
    terms = [info["reward_terms"]["energy"] for *_, info in on_steps]
    assert sum(terms) == pytest.approx(-phi0)
    fail = next(t for t, (*_, info) in enumerate(on_steps) if info["failed"].all())
    assert fail == 10 and terms[fail] < 0 and terms[fail + 1] == 0.0
    assert all(t < 0 for t in terms[:fail])  # each hovering slot falls further short
    for (_, r_on, *_, i_on), (_, r_off, *_, i_off) in zip(on_steps, off_steps, strict=True):
        assert i_off["reward_terms"]["energy"] == 0.0
        assert r_on == pytest.approx(r_off + i_on["reward_terms"]["energy"])


def test_failure_cost_is_charged_once_per_uav_in_the_slot_it_fails():
    """The two hovering UAVs of 1.5 kJ fail together in slot 11 (index 10): with
    failure_cost 2 that slot costs 2·2 = 4 more than without it, and no other slot
    changes."""
    base = ["scene.duration=20", "energy.battery_j=1500"]
    on, off = _fixed_env([*base, "reward.failure_cost=2"]), _fixed_env(base)
    zero = np.zeros(on.action_space.shape, dtype=np.float32)
    for t in range(20):
        _, r_on, *_, info = on.step(zero)
        _, r_off, *_ = off.step(zero)
        cost = 4.0 if t == 10 else 0.0
        assert info["reward_terms"]["failure"] == cost
        assert r_on == pytest.approx(r_off - cost)


@pytest.mark.parametrize(("dead", "pays"), [("drop", True), ("keep", False)])
def test_a_uav_that_fails_near_a_face_gains_shaping_only_when_its_term_is_dropped(
    dead: str, pays: bool
) -> None:
    """One UAV 10 m inside the x = 0 face (Φ = −0.25) fails in slot 11. Dropping its term
    makes the failure slot's shaping 0.5·(0.99·0 − (−0.25)) = +0.125: dying pays. Keeping
    it (it hovers where it failed) leaves 0.5·(0.99 − 1)·(−0.25) every slot, as alive."""
    env = _one_uav_one_cylinder(
        ["scene.duration=20", "energy.battery_j=1500", f"reward.shaping_dead={dead}"]
    )
    st = env.sim.state
    st.q[0] = [[10.0, env.sim.hi[1] / 2, 125.0]]
    st.phi[:] = -0.25
    zero = np.zeros(env.action_space.shape, dtype=np.float32)
    steps = [env.step(zero) for _ in range(12)]
    fail = next(t for t, (*_, info) in enumerate(steps) if info["failed"].all())
    assert fail == 10
    shaping = steps[fail][-1]["reward_terms"]["shaping"]
    after = steps[fail + 1][-1]["reward_terms"]["shaping"]
    still = 0.5 * (0.99 - 1.0) * -0.25
    assert shaping == pytest.approx(0.125 if pays else still)
    assert after == pytest.approx(0.0 if pays else still)
