"""The two PPO options beyond the paper (uavsim.runner.ppo_variants): off, they change no
number of SB3's PPO; extra value epochs leave the actor where the joint epochs put it;
a scheduled motion std follows its line and is never learned."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch
from _helpers import TINY_TRAINING, set_args
from stable_baselines3 import PPO

from uavsim.config.loader import ConfigError
from uavsim.envs.vec_env import UAVNetworkVecEnv
from uavsim.runner.learners import build_model, reward_normalizer
from uavsim.schemes import get_scheme

STEPS = 4 * 2 * 20  # four updates of 2 envs × 20 steps


def _model(**ppo: object):
    overrides = [*set_args(TINY_TRAINING)[1::2], f"training.total_steps={STEPS}"]
    overrides += [f"training.ppo.{k}={v}" for k, v in ppo.items()]
    scheme = get_scheme("proposed")
    cfg = scheme.load_config(preset="smoke", overrides=overrides)
    torch.set_num_threads(1)
    venv = UAVNetworkVecEnv(cfg, n_envs=cfg.training.n_envs, seed=cfg.seed)
    model = build_model("ppo", cfg, reward_normalizer(venv, cfg), None, scheme.network)
    return model, venv.get_attr("layouts")[0].action_layout


def _params(module: torch.nn.Module) -> dict[str, np.ndarray]:
    return {k: v.detach().numpy().copy() for k, v in module.state_dict().items()}


def test_options_off_train_the_bits_of_sb3s_ppo() -> None:
    ours, _ = _model()
    ours.learn(STEPS)
    theirs, _ = _model()
    theirs.__class__ = PPO  # the same build, trained by SB3's own collect and train
    theirs.learn(STEPS)
    a, b = _params(ours.policy), _params(theirs.policy)
    assert a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)


def test_extra_value_epochs_move_the_critic_only() -> None:
    # one rollout, one update, at a constant lr (the linear one ends at 0); each model
    # learns right after it is built, as SB3 seeds numpy's global generator there
    base, _ = _model(n_epochs=2, lr_schedule="constant")
    base.learn(2 * 20)
    more, _ = _model(n_epochs=2, value_epochs=5, lr_schedule="constant")
    more.learn(2 * 20)
    a, b = _params(base.policy), _params(more.policy)
    actor = [k for k in a if k.startswith(("mlp_extractor.policy_net", "action_net", "log_std"))]
    critic = [k for k in a if k.startswith(("mlp_extractor.value_net", "value_net"))]
    assert actor and critic
    assert all(np.array_equal(a[k], b[k]) for k in actor)
    assert any(not np.array_equal(a[k], _params(_model()[0].policy)[k]) for k in actor)
    assert any(not np.array_equal(a[k], b[k]) for k in critic)


def test_the_motion_std_follows_its_schedule_and_is_not_learned() -> None:
    model, layout = _model(motion_std_final=0.05, log_std_init=-1.0)
    model.learn(STEPS)
    motion = model.policy.log_std[layout.motion].detach().numpy()
    association = model.policy.log_std[layout.association].detach().numpy()
    # set at the last rollout's start, step STEPS − 40 of STEPS, then never moved
    start = math.exp(-1.0)
    expected = start + (0.05 - start) * (STEPS - 40) / STEPS
    assert np.allclose(motion, math.log(expected), rtol=0, atol=1e-6)
    assert not np.allclose(association, -1.0)  # the rest of the std is still learned


@pytest.mark.parametrize(
    ("key", "value", "why"),
    [
        ("training.ppo.value_epochs", "3", "must be at least n_epochs"),
        ("training.ppo.motion_std_final", "0", "greater than 0"),
    ],
)
def test_impossible_values_are_rejected(key, value, why) -> None:
    with pytest.raises(ConfigError, match=why):
        get_scheme("proposed").load_config(overrides=["training.ppo.n_epochs=10", f"{key}={value}"])
