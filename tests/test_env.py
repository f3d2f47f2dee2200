"""Gymnasium / SB3 env adapters and rollout invariants."""

from __future__ import annotations

import math
import warnings

import gymnasium
import numpy as np
import pytest
from _helpers import SMALL_OVERRIDES
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from uavsim.config import Config, load_config
from uavsim.envs import ENV_ID, UAVNetworkEnv, UAVNetworkVecEnv
from uavsim.registry import BEAMFORMERS


def test_gymnasium_env_checker():
    from gymnasium.utils.env_checker import check_env

    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=".*render.*")
        check_env(UAVNetworkEnv(), skip_render_check=True)


def test_sb3_env_checker():
    from stable_baselines3.common.env_checker import check_env

    check_env(UAVNetworkEnv(), warn=True)


def test_sb3_vec_env_checker_small():
    from stable_baselines3.common.vec_env import VecEnv

    venv = UAVNetworkVecEnv(load_config(overrides=SMALL_OVERRIDES), n_envs=2, seed=0)
    assert isinstance(venv, VecEnv)
    obs = venv.reset()
    assert obs.shape == (2, *venv.observation_space.shape)
    assert obs.dtype == np.float32


def test_gymnasium_make():
    import uavsim.envs  # noqa: F401  (registers the id)

    assert ENV_ID == "uavsim/UAVNetwork-v0"
    env = gymnasium.make(ENV_ID)
    obs, _ = env.reset(seed=0)
    assert env.observation_space.contains(obs)
    obs, r, term, trunc, _ = env.step(env.action_space.sample())
    assert not term and not trunc
    assert env.observation_space.contains(obs)
    assert isinstance(r, float) and math.isfinite(r)
    env.close()
    env = gymnasium.make(ENV_ID, config=load_config(overrides=SMALL_OVERRIDES))
    assert env.unwrapped.config.users.n_users == 6


def test_spaces_sizes_default():
    env = UAVNetworkEnv()
    N, K = 3, 30
    # docs/model.md §8.7: fixed length, at least t/T, per UAV q, v, energy and per UD xy, class, S.
    assert len(env.observation_space.shape) == 1
    assert env.observation_space.shape[0] >= 1 + 7 * N + 4 * K
    # 3N accelerations + N·K association adjustments (anchored scores).
    assert env.action_space.shape == (3 * N + N * K,)
    free = UAVNetworkEnv(load_config(overrides=["beamforming.method=free"]))
    assert free.action_space.shape == (3 * N + N * K + N * 16 * 16 * 2,)
    fixed = UAVNetworkEnv(load_config(overrides=["action.motion=false", "action.association=gain"]))
    assert fixed.action_space.shape == (0,)


def test_episode_length_and_termination():
    env = UAVNetworkEnv(load_config(overrides=SMALL_OVERRIDES))
    obs, _ = env.reset(seed=3)
    assert obs[0] == 0.0  # t/T
    for t in range(1, 21):
        obs, _, term, trunc, info = env.step(env.action_space.sample())
        assert not trunc
        assert term == (t == 20)
        assert obs[0] == pytest.approx(t / 20)
    assert 0.0 <= info["episode_satisfaction"] <= 1.0


def test_satisfaction_info_matches_sigmoid_of_rate():
    """Per-UD satisfaction in info is f(rate) of its urgency class when served, else 0."""
    cfg = Config()
    env = UAVNetworkEnv(cfg)
    env.reset(seed=1)
    lam = {i: c.lam for i, c in enumerate(cfg.users.classes)}
    tgt = {i: c.target_mbps for i, c in enumerate(cfg.users.classes)}
    for _ in range(5):
        _, _, _, _, info = env.step(env.action_space.sample())
        for k in range(cfg.users.n_users):
            c = int(info["urgency"][k])
            f = 1 / (1 + math.exp(-lam[c] * (info["rate_mbps"][k] - tgt[c]) - 8.0))
            expected = f if info["serving"][k] >= 0 else 0.0
            assert info["satisfaction"][k] == pytest.approx(expected, rel=1e-12, abs=1e-300)
        # The reward's satisfaction term is the UD mean (docs/model.md §8.6).
        assert info["reward_terms"]["satisfaction"] == pytest.approx(
            np.mean(info["satisfaction"]), rel=1e-12
        )


def test_reward_is_mean_satisfaction_without_penalties():
    zero = [f"reward.kappa{i}=0" for i in range(7)] + ["reward.shaping=0"]
    env = UAVNetworkEnv(load_config(overrides=SMALL_OVERRIDES + zero))
    env.reset(seed=2)
    for _ in range(20):
        _, r, _, _, info = env.step(env.action_space.sample())
        assert r == pytest.approx(float(np.mean(info["satisfaction"])), rel=1e-12, abs=1e-15)


@pytest.mark.parametrize("method", ["zf-wf", "equal", "equal-ones"])
@pytest.mark.parametrize("spectrum", ["orthogonal", "shared"])
def test_rate_of_overhead_los_link_hand_computed(method, spectrum):
    """One UAV 100 m straight above one UD, no obstacles, ς → ∞ (LoS only): the steering
    vector is all ones, so ZF (matched filter) and equal beams coincide and
    SNR = P ρ d^−β N_r / σ² = 1 · 1e−3 · 100^−2.2 · 16 / 10^−9.5 = 2014.2,
    R = log2(2015.2) = 10.9768 Mbit/s."""
    cfg = load_config(
        overrides=[
            "scene.n_uavs=1",
            "users.n_users=1",
            "users.indoor_fraction=0",
            "obstacles.n_cylinders=0",
            "obstacles.n_rectangles=0",
            "channel.rician_k=1e14",
            f"channel.spectrum={spectrum}",
            f"beamforming.method={method}",
            "action.motion=false",
            "action.association=gain",
            "scene.duration=5",
        ]
    )
    env = UAVNetworkEnv(cfg)
    env.reset(seed=0)
    env.sim.state.q[:] = [[[250.0, 250.0, 100.0]]]
    env.sim.state.ud[:] = [[[250.0, 250.0]]]
    _, _, _, _, info = env.step(np.zeros(env.action_space.shape, dtype=np.float32))
    snr = 1.0 * 1e-3 * 100.0**-2.2 * 16 / 10**-9.5
    assert snr == pytest.approx(2014.2, abs=0.1)
    assert info["serving"][0] == 0
    assert info["rate_mbps"][0] == pytest.approx(math.log2(1 + snr), rel=1e-6)
    assert info["rate_mbps"][0] == pytest.approx(10.9768, abs=2e-4)


def test_blocked_link_loses_10_db_on_average():
    """A UD inside a rectangle: ς → 0, −10 dB. With ZF and one UD, SNR = P‖h‖²/σ² where
    ‖h‖² = ρ d^−β 0.1 ‖g‖², E‖g‖² = N_r: the mean of SNR over many slots is 201.4."""
    cfg = load_config(
        overrides=[
            "scene.n_uavs=1",
            "users.n_users=1",
            "users.indoor_fraction=1",
            "obstacles.n_cylinders=0",
            "obstacles.n_rectangles=1",
            "action.motion=false",
            "action.association=gain",
            "scene.duration=1000",
            "energy.battery_j=1e9",
        ]
    )
    env = UAVNetworkEnv(cfg)
    env.reset(seed=0)
    ud = env.sim.state.ud[0, 0]
    env.sim.state.q[:] = [[[ud[0], ud[1], 100.0]]]
    snrs = []
    for _ in range(1000):
        _, _, _, _, info = env.step(np.zeros(env.action_space.shape, dtype=np.float32))
        assert info["blocked_served"] == 1
        snrs.append(2.0 ** info["rate_mbps"][0] - 1.0)
    # ‖g‖² ~ Gamma(16, 1): the mean of 1000 slots is within ±4 % (5 σ) of 16.
    assert np.mean(snrs) == pytest.approx(0.1 * 1e-3 * 100.0**-2.2 * 16 / 10**-9.5, rel=0.04)


# Every beamforming method the config accepts (the invariants hold for all of them).
BF_METHODS = sorted(BEAMFORMERS.builtins)


@st.composite
def small_configs(draw):
    n_uavs = draw(st.integers(1, 3))
    k = draw(st.integers(1, 8))
    ax = draw(st.integers(1, 3))
    ay = draw(st.integers(1, 3))
    nr = ax * ay
    method = draw(st.sampled_from(BF_METHODS))
    cap_max = nr if method.startswith("zf") else nr + 2
    overrides = [
        "scene.duration=20",
        f"scene.n_uavs={n_uavs}",
        f"users.n_users={k}",
        f"channel.antennas_x={ax}",
        f"channel.antennas_y={ay}",
        f"channel.p_max_dbm={draw(st.floats(-30.0, 60.0))}",
        f"channel.spectrum={draw(st.sampled_from(['orthogonal', 'shared']))}",
        f"beamforming.method={method}",
        f"beamforming.solver={draw(st.sampled_from(['exact', 'bisection']))}",
        f"beamforming.capacity={draw(st.integers(1, cap_max))}",
        f"action.association={draw(st.sampled_from(['anchored', 'raw', 'gain']))}",
        # Small batteries so that UAVs fail within 20 slots in many examples.
        f"energy.battery_j={draw(st.sampled_from([300.0, 1000.0, 2000.0, 20000.0]))}",
        f"users.layout={draw(st.sampled_from(['fixed', 'per-episode']))}",
        f"users.layout_seed={draw(st.integers(0, 10_000))}",
        f"obstacles.n_rectangles={draw(st.integers(1, 5))}",
        f"obstacles.h_obs={draw(st.floats(101.0, 149.0))}",
    ]
    return load_config(overrides=overrides)


@settings(max_examples=40, suppress_health_check=[HealthCheck.too_slow])
@given(
    cfg=small_configs(), seed=st.integers(0, 2**31), action_kind=st.sampled_from(["rand", "max"])
)
def test_rollout_invariants(cfg, seed, action_kind):
    env = UAVNetworkEnv(cfg)
    obs, _ = env.reset(seed=seed)
    assert env.observation_space.contains(obs)
    rng = np.random.default_rng(seed)
    N, cap = cfg.scene.n_uavs, cfg.capacity
    prev_energy = np.full(N, cfg.energy.battery_j)
    prev_failed = np.zeros(N, dtype=bool)
    for t in range(cfg.scene.n_slots):
        if action_kind == "rand":
            a = rng.uniform(-1, 1, env.action_space.shape).astype(np.float32)
        else:  # saturated actions (bang-bang), drives UAVs into walls
            a = rng.choice([-1.0, 1.0], env.action_space.shape).astype(np.float32)
        obs, r, term, trunc, info = env.step(a)
        assert not trunc
        assert obs.dtype == np.float32 and env.observation_space.contains(obs)
        assert np.all(np.isfinite(obs))
        assert math.isfinite(r)
        rate, sat = info["rate_mbps"], info["satisfaction"]
        assert np.all(np.isfinite(rate)) and np.all(rate >= 0)
        assert np.all((sat >= 0) & (sat <= 1))
        for name, val in info["reward_terms"].items():
            assert np.isfinite(val), name
        # Energy never increases; failure is permanent and means zero energy.
        energy, failed = info["energy_j"], info["failed"]
        assert np.all(energy <= prev_energy) and np.all(energy >= 0)
        assert np.all(failed >= prev_failed)
        np.testing.assert_array_equal(failed, energy <= 0)
        assert info["new_failures"] == int(np.sum(failed & ~prev_failed))
        # Failed UAVs serve nobody; unserved UDs have S = 0 and rate 0.
        serving = info["serving"]
        served = serving >= 0
        assert not np.any(failed[serving[served]])
        assert np.all(sat[~served] == 0) and np.all(rate[~served] == 0)
        # Association within capacity; if a live UAV has room, nobody is left unserved
        # (gain-anchored and raw scores are finite for every pair).
        load = np.bincount(serving[served], minlength=N)
        assert np.all(load <= cap)
        if np.any(~failed & (load < cap)):
            assert np.all(served)
        # Violations counted per UAV.
        assert 0 <= info["violating_uavs"] <= N
        assert np.all(info["speed"] <= cfg.kinematics.v_max * (1 + 1e-9))
        prev_energy, prev_failed = energy, failed
        assert term == (t == cfg.scene.n_slots - 1)


def test_failed_uavs_stay_put_and_stop_spending():
    cfg = load_config(overrides=[*SMALL_OVERRIDES, "energy.battery_j=500"])
    env = UAVNetworkEnv(cfg)
    env.reset(seed=4)
    sim = env.sim
    pos_at_fail = None
    for _ in range(20):
        _, _, _, _, info = env.step(np.ones(env.action_space.shape, dtype=np.float32))
        if np.all(info["failed"]):
            if pos_at_fail is None:
                pos_at_fail = sim.state.q.copy()
            else:
                np.testing.assert_array_equal(sim.state.q, pos_at_fail)
                assert np.all(info["energy_j"] == 0)
                assert np.all(info["speed"] == 0)
    # 500 J at ≥ 97.7 W lasts at most 6 slots: every UAV failed long before slot 20.
    assert pos_at_fail is not None
