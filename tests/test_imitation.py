"""The imitation warm start (uavsim.runner.imitation): the clone learns the expert's
actions, DAgger labels the clone's own states, and PPO's first updates move only the
critic."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch

from uavsim.envs import UAVNetworkVecEnv
from uavsim.runner.imitation import actor_parameters, fit_clone, mean_action, rollout
from uavsim.runner.learners import build_model, reward_normalizer
from uavsim.runner.training import train
from uavsim.schemes import get_scheme
from uavsim.schemes.heuristic import HeuristicController

SMALL = ["training.imitation.rounds=2", "training.imitation.episodes=2", "training.n_envs=2"]


def _setup(extra: list[str] = ()):
    scheme = get_scheme("imitation-sat")
    cfg = scheme.load_config([], [*SMALL, *extra], "smoke")
    venv = UAVNetworkVecEnv(cfg, n_envs=2, seed=0)
    model = build_model("ppo", cfg, reward_normalizer(venv, cfg, "ppo"), None)
    return cfg, venv, model


def test_cloning_fits_the_experts_actions() -> None:
    cfg, venv, model = _setup(["training.imitation.epochs=60"])
    expert = HeuristicController(cfg)
    obs, act, stats = rollout(venv, expert, model.policy, cloned_drives=False)
    before = np.mean((np.clip(mean_action(model.policy, obs), -1, 1) - act) ** 2)
    params = [p for p in actor_parameters(model.policy) if p is not model.policy.log_std]
    optimizer = torch.optim.Adam(params, lr=cfg.training.imitation.learning_rate)
    fit_clone(model.policy, obs, act, cfg, np.random.default_rng(0), optimizer)
    after = np.mean((np.clip(mean_action(model.policy, obs), -1, 1) - act) ** 2)
    assert stats["action_mse"] == pytest.approx(before)  # it measured the untrained policy
    assert after < 0.1 * before


def test_a_warm_started_run_writes_its_rounds_and_freezes_the_actor_first(tmp_path: Path) -> None:
    scheme = get_scheme("imitation-sat")
    cfg = scheme.load_config(
        [], [*SMALL, "training.imitation.critic_steps=160", "training.total_steps=560"], "smoke"
    )
    train(scheme, cfg, tmp_path / "run")
    warm = pd.read_csv(tmp_path / "run" / "warmstart.csv")
    assert list(warm["driver"]) == ["expert", "cloned"]
    slots = cfg.scene.n_slots
    assert (
        list(warm["env_steps"]) == [2 * slots, 4 * slots] and warm["samples"].iloc[-1] == 4 * slots
    )
    diag = pd.read_csv(tmp_path / "run" / "diagnostics.csv")
    per_update = cfg.training.ppo.n_steps * cfg.training.n_envs
    n_frozen = 160 // per_update  # the updates of the critic_steps after the warm start
    frozen, free = diag.iloc[:n_frozen], diag.iloc[n_frozen:-1]  # the last at lr 0 (linear)
    assert n_frozen == 2 and len(free) == 3
    assert (frozen["approx_kl"] < 1e-7).all()  # the actor did not move…
    # (the CSV's 10 digits of the float32 std)
    assert np.allclose(frozen["std"], np.exp(cfg.training.imitation.log_std), rtol=1e-6)
    assert (free["approx_kl"] > 1e-5).all()  # …until the critic had learnt
