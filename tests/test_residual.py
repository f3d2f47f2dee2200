"""Residual learning over a controller (schemes/residual.py)."""

from __future__ import annotations

import numpy as np

from uavsim.config import load_config
from uavsim.envs.vec_env import UAVNetworkVecEnv
from uavsim.runner.controllers import scheme_controller
from uavsim.runner.evaluation import evaluate_controller
from uavsim.runner.training import train
from uavsim.schemes import get_scheme
from uavsim.schemes.residual import ResidualController, ResidualVecEnv, combine, residual_scale
from uavsim.sim.simulator import Simulator, make_streams

SMOKE = [
    "scene.duration=10",
    "users.n_users=8",
    "training.n_envs=2",
    "training.ppo.n_steps=10",
    "training.ppo.batch_size=10",
    "training.ppo.n_epochs=1",
    "training.total_steps=40",
    "training.eval_episodes=2",
    "training.checkpoint_every=20",
]


class Zero:
    """A policy that never corrects."""

    def reset(self, sim):
        pass

    def act(self, obs, sim):
        return np.zeros((sim.B, sim.action_layout.size))


class Full:
    """A policy that always corrects by +1."""

    def reset(self, sim):
        pass

    def act(self, obs, sim):
        return np.ones((sim.B, sim.action_layout.size))


def test_scale_and_clipping_per_action_part():
    cfg = get_scheme("residual-sat").configure(load_config(overrides=SMOKE))
    sim = Simulator(cfg, make_streams(0, 1))
    s = residual_scale(sim.action_layout, cfg)
    lay = sim.action_layout
    assert np.all(s[lay.motion] == 0.5) and np.all(s[lay.association] == 1.0)
    base = np.full((1, lay.size), 0.8)
    out = combine(base, np.ones((1, lay.size)), s)
    assert np.all(out[0, lay.motion] == 1.0)  # 0.8 + 0.5 clipped to the action box
    assert np.all(combine(base, np.zeros((1, lay.size)), s) == base)


def test_a_zero_residual_is_the_base_controller_exactly():
    """residual-sat with r = 0 is heuristic-sat: identical evaluation episodes."""
    scheme = get_scheme("residual-sat")
    cfg = scheme.configure(load_config(overrides=SMOKE))
    base = get_scheme("heuristic-sat")
    cfg_base = base.configure(load_config(overrides=SMOKE))
    ours = evaluate_controller(cfg, ResidualController(Zero(), base.controller(cfg), cfg), 2)
    theirs = evaluate_controller(cfg_base, base.controller(cfg_base), 2)
    np.testing.assert_array_equal(
        ours.metrics["mean_satisfaction"], theirs.metrics["mean_satisfaction"]
    )
    full = evaluate_controller(cfg, ResidualController(Full(), base.controller(cfg), cfg), 2)
    assert not np.array_equal(full.metrics["mean_satisfaction"], ours.metrics["mean_satisfaction"])


def test_residual_env_steps_the_base_plus_the_correction():
    cfg = get_scheme("residual-sat").configure(load_config(overrides=SMOKE))
    inner = UAVNetworkVecEnv(cfg, n_envs=2, seed=0)
    twin = UAVNetworkVecEnv(cfg, n_envs=2, seed=0)
    scheme = get_scheme("residual-sat")
    env = ResidualVecEnv(inner, scheme.base(cfg), cfg)
    ref_base = scheme.base(cfg)
    obs = env.reset()
    ref_obs = twin.reset()
    ref_base.reset(twin.sim)
    rng = np.random.default_rng(0)
    for _ in range(12):  # beyond one 10-slot episode: the base resets with the episode
        r = rng.uniform(-1, 1, (2, env.action_space.shape[0]))
        a = combine(ref_base.act(ref_obs, twin.sim), r, env.scale)
        twin.step_async(a)
        ref_obs, ref_rew, ref_done, _ = twin.step_wait()
        if ref_done.any():
            ref_base.reset(twin.sim)
        env.step_async(r)
        obs, rew, _, _ = env.step_wait()
        np.testing.assert_array_equal(obs, ref_obs)
        np.testing.assert_array_equal(rew, ref_rew)


def test_residual_scheme_trains_and_evaluates_through_its_base(tmp_path):
    scheme = get_scheme("residual-sat")
    cfg = scheme.configure(load_config(overrides=SMOKE))
    run = train(scheme, cfg, tmp_path / "run")
    ctrl = scheme_controller(scheme, cfg, run)
    assert isinstance(ctrl, ResidualController)
    res = evaluate_controller(cfg, ctrl, 2)
    assert np.all(np.isfinite(res.metrics["mean_satisfaction"]))
