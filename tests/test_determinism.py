"""Seeded reproducibility, and batched env == single env scenario by scenario."""

from __future__ import annotations

import numpy as np
import pytest
from _helpers import SMALL_OVERRIDES

from uavsim.config import Config, load_config
from uavsim.envs import UAVNetworkEnv, UAVNetworkVecEnv


def _flatten(info: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in info.items():
        if isinstance(v, dict):
            out.update(_flatten(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


def _assert_info_equal(a: dict, b: dict, skip: tuple[str, ...] = ()) -> None:
    fa, fb = _flatten(a), _flatten(b)
    keys = (set(fa) | set(fb)) - set(skip)
    for key in sorted(keys):
        assert key in fa and key in fb, key
        np.testing.assert_array_equal(np.asarray(fa[key]), np.asarray(fb[key]), err_msg=key)


def test_same_seed_same_trajectory_200_slots():
    cfg = Config()
    e1, e2 = UAVNetworkEnv(cfg), UAVNetworkEnv(cfg)
    o1, _ = e1.reset(seed=7)
    o2, _ = e2.reset(seed=7)
    np.testing.assert_array_equal(o1, o2)
    rng = np.random.default_rng(0)
    for t in range(200):
        a = rng.uniform(-1, 1, e1.action_space.shape).astype(np.float32)
        o1, r1, d1, tr1, i1 = e1.step(a)
        o2, r2, d2, tr2, i2 = e2.step(a.copy())
        np.testing.assert_array_equal(o1, o2, err_msg=f"slot {t}")
        assert r1 == r2 and d1 == d2 and tr1 == tr2
        _assert_info_equal(i1, i2)
    assert d1


def test_different_seed_different_trajectory():
    cfg = load_config(overrides=SMALL_OVERRIDES)
    e1, e2 = UAVNetworkEnv(cfg), UAVNetworkEnv(cfg)
    o1, _ = e1.reset(seed=1)
    o2, _ = e2.reset(seed=2)
    assert not np.array_equal(o1, o2)  # different UAV starts


def test_reset_with_same_seed_replays_episode():
    cfg = load_config(overrides=SMALL_OVERRIDES)
    env = UAVNetworkEnv(cfg)
    actions = np.random.default_rng(1).uniform(-1, 1, (20, *env.action_space.shape))
    runs = []
    for _ in range(2):
        obs = [env.reset(seed=11)[0]]
        obs += [env.step(a.astype(np.float32))[0] for a in actions]
        runs.append(np.stack(obs))
    np.testing.assert_array_equal(runs[0], runs[1])


def test_fading_does_not_depend_on_actions():
    """Common random numbers (docs/model.md §8.1, the simulator's docstring): the draws
    never depend on the actions, so urgency classes follow the same path under any policy."""
    cfg = load_config(overrides=[*SMALL_OVERRIDES, "users.switch_prob=0.5"])
    e1, e2 = UAVNetworkEnv(cfg), UAVNetworkEnv(cfg)
    e1.reset(seed=5)
    e2.reset(seed=5)
    rng = np.random.default_rng(2)
    for _ in range(20):
        _, _, _, _, i1 = e1.step(rng.uniform(-1, 1, e1.action_space.shape).astype(np.float32))
        _, _, _, _, i2 = e2.step(np.zeros(e2.action_space.shape, dtype=np.float32))
        np.testing.assert_array_equal(i1["urgency"], i2["urgency"])


@pytest.mark.parametrize(
    "overrides",
    [
        [],  # the default scenario
        ["channel.spectrum=shared", "users.layout=per-episode"],
    ],
    ids=["default", "shared-per-episode"],
)
def test_vec_env_scenario_i_equals_single_env_stream_i(overrides):
    """UAVNetworkVecEnv(cfg, n_envs=3, seed=s) scenario i == UAVNetworkEnv(cfg, stream=i)
    reset with seed=s, slot by slot over a full episode, across the auto-reset and a few
    slots into the next episode."""
    cfg = load_config(overrides=overrides)
    s, B = 13, 3
    venv = UAVNetworkVecEnv(cfg, n_envs=B, seed=s)
    envs = [UAVNetworkEnv(cfg, stream=i) for i in range(B)]
    vobs = venv.reset()
    for i, env in enumerate(envs):
        obs, _ = env.reset(seed=s)
        np.testing.assert_array_equal(vobs[i], obs, err_msg=f"reset, scenario {i}")
    n_slots = cfg.scene.n_slots
    assert n_slots == 200
    rng = np.random.default_rng(3)
    for t in range(n_slots + 5):
        actions = rng.uniform(-1, 1, (B, *venv.action_space.shape)).astype(np.float32)
        vobs, vrew, vdone, vinfos = venv.step(actions)
        for i, env in enumerate(envs):
            obs, rew, term, trunc, info = env.step(actions[i])
            assert not trunc
            assert bool(vdone[i]) == term, (t, i)
            assert vrew[i] == np.float32(rew), (t, i)
            _assert_info_equal(
                vinfos[i],
                info,
                skip=("terminal_observation", "TimeLimit.truncated", "reward"),
            )
            if term:
                assert t == n_slots - 1
                np.testing.assert_array_equal(vinfos[i]["terminal_observation"], obs)
                obs, _ = env.reset()  # auto-reset of the vec env continues the stream
            np.testing.assert_array_equal(vobs[i], obs, err_msg=f"slot {t}, scenario {i}")


def test_vec_env_scenarios_differ():
    venv = UAVNetworkVecEnv(load_config(overrides=SMALL_OVERRIDES), n_envs=3, seed=0)
    obs = venv.reset()
    assert not np.array_equal(obs[0], obs[1]) and not np.array_equal(obs[1], obs[2])


def test_vec_env_equals_single_env_with_bisection_solver():
    """The simulator promises that 'scenario b of a batch and a single scenario with the
    same stream produce identical numbers' for every configuration, including
    beamforming.solver=bisection (Algorithm 1)."""
    cfg = load_config(overrides=["beamforming.solver=bisection", "scene.duration=20"])
    s, B = 13, 3
    venv = UAVNetworkVecEnv(cfg, n_envs=B, seed=s)
    venv.reset()
    envs = [UAVNetworkEnv(cfg, stream=i) for i in range(B)]
    for env in envs:
        env.reset(seed=s)
    rng = np.random.default_rng(3)
    for t in range(20):
        actions = rng.uniform(-1, 1, (B, *venv.action_space.shape)).astype(np.float32)
        _, _, _, vinfos = venv.step(actions)
        for i, env in enumerate(envs):
            info = env.step(actions[i])[-1]
            np.testing.assert_array_equal(
                vinfos[i]["rate_mbps"], info["rate_mbps"], err_msg=f"slot {t}, scenario {i}"
            )
