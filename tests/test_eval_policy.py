"""A trained Gaussian policy evaluates by its mean action or by samples of it
(``training.eval_policy``): sampled evaluations repeat exactly, do not depend on the
batch, and leave the scenarios' own draws alone."""

from __future__ import annotations

import numpy as np
import pytest

from uavsim.config import load_config
from uavsim.envs import UAVNetworkVecEnv
from uavsim.errors import UserError
from uavsim.runner.controllers import PolicyController
from uavsim.runner.evaluation import evaluate_controller
from uavsim.runner.learners import build_model, reward_normalizer


def _model(algo: str = "ppo"):
    cfg = load_config([], ["beamforming.method=zf-wf"], preset="smoke")
    venv = UAVNetworkVecEnv(cfg, n_envs=2, seed=0)
    return cfg, build_model(algo, cfg, reward_normalizer(venv, cfg, algo), None)


def test_sampled_evaluation_repeats_and_does_not_depend_on_the_batch() -> None:
    cfg, model = _model()
    mean = evaluate_controller(cfg, PolicyController(model, "mean"), 3).metrics
    runs = [evaluate_controller(cfg, PolicyController(model, "sample"), 3).metrics for _ in "ab"]
    alone = evaluate_controller(cfg, PolicyController(model, "sample"), 1, first_episode=2)
    sat = [r["mean_satisfaction"].to_numpy() for r in runs]
    assert np.array_equal(sat[0], sat[1])  # the same command twice
    assert not np.array_equal(sat[0], mean["mean_satisfaction"].to_numpy())  # it samples
    # episode 2 alone: the same noise (float32 inference differs in its last bits with
    # the batch size, as the mean action does)
    assert alone.metrics["mean_satisfaction"].iloc[0] == pytest.approx(sat[0][2], rel=1e-6)
    assert len(set(sat[0].round(12))) == 3  # each episode its own noise


def test_the_noise_is_the_policys_std_about_its_mean() -> None:
    """One slot from the same observation: the sampled actions scatter about the mean
    action with the policy's standard deviation (clipped at ±1)."""
    cfg, model = _model()
    from uavsim.sim.simulator import Simulator, make_streams

    sim = Simulator(cfg, make_streams(1, 400))
    obs = sim.reset()
    policy = PolicyController(model, "sample")
    policy.reset(sim.view)
    a = policy.act(obs, sim.view)
    mean, _ = model.predict(obs, deterministic=True)
    std = float(np.exp(model.policy.log_std.detach().numpy()).mean())
    inside = np.abs(mean) < 0.2  # far from the clip
    dev = (a - mean)[inside]
    assert abs(dev.mean()) < 0.02 and abs(dev.std() / std - 1.0) < 0.05


def test_a_deterministic_actor_cannot_be_sampled() -> None:
    _, model = _model("ddpg")
    with pytest.raises(UserError, match="deterministic"):
        PolicyController(model, "sample")
