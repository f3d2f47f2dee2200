"""The learners: SB3's PPO and DDPG built from a scheme's config and network, and the
learners outside SB3 (plan-search's CMA-ES); how a model is built, and loaded again.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
from stable_baselines3 import DDPG
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.noise import OrnsteinUhlenbeckActionNoise, VectorizedActionNoise
from stable_baselines3.common.utils import LinearSchedule
from stable_baselines3.common.vec_env import VecEnv, VecNormalize

from uavsim.config.models import Config
from uavsim.envs.vec_env import UAVNetworkVecEnv
from uavsim.errors import UserError
from uavsim.runner.plan_search import load_plan, train_plan_search
from uavsim.runner.ppo_variants import ScheduledPPO
from uavsim.schemes.base import NetworkFactory
from uavsim.schemes.networks import PolicySpec, ppo_network
from uavsim.schemes.plan_search import PlannedController
from uavsim.sim.simulator import Layouts


def ddpg_network(layouts: Layouts, cfg: Config) -> PolicySpec:
    return "MlpPolicy", {"net_arch": list(cfg.training.ddpg.net_arch)}


def learning_rate(initial: float, schedule: str):
    """SB3's learning rate: constant, or linear from ``initial`` to 0 over the run."""
    if schedule == "linear":
        return LinearSchedule(initial, 0.0, 1.0)
    return initial


def make_ppo(cfg: Config, venv, layouts: Layouts, spec: PolicySpec, tb: str | None) -> ScheduledPPO:
    p = cfg.training.ppo
    policy, policy_kwargs = spec
    motion = layouts.action_layout.motion
    model = ScheduledPPO(
        policy,
        venv,
        learning_rate=learning_rate(p.learning_rate, p.lr_schedule),
        n_steps=p.n_steps,
        batch_size=p.batch_size,
        n_epochs=p.n_epochs,
        gamma=p.gamma,
        gae_lambda=p.gae_lambda,
        clip_range=p.clip_range,
        target_kl=p.target_kl,
        ent_coef=p.ent_coef,
        use_sde=p.use_sde,
        policy_kwargs=policy_kwargs,
        seed=cfg.seed,
        device="cpu",
        tensorboard_log=tb,
        verbose=0,
        value_epochs=p.value_epochs,
        motion_std_final=p.motion_std_final,
        motion_slice=(motion.start, motion.stop),
    )
    if p.log_std_init_association is not None:
        if not isinstance(getattr(model.policy, "log_std", None), torch.nn.Parameter):
            raise UserError(
                "training.ppo.log_std_init_association needs a policy with a log_std "
                f"parameter; {type(model.policy).__name__} has none (leave the key unset)"
            )
        with torch.no_grad():
            model.policy.log_std[layouts.action_layout.association] = p.log_std_init_association
    return model


def make_ddpg(cfg: Config, venv, layouts: Layouts, spec: PolicySpec, tb: str | None) -> DDPG:
    d = cfg.training.ddpg
    policy, policy_kwargs = spec
    n_act = venv.action_space.shape[0]
    noise = VectorizedActionNoise(
        OrnsteinUhlenbeckActionNoise(
            mean=np.zeros(n_act), sigma=d.ou_sigma * np.ones(n_act), theta=d.ou_theta
        ),
        venv.num_envs,
    )
    grad_steps = max(1, round(d.utd_ratio * d.train_freq * venv.num_envs))
    return DDPG(
        policy,
        venv,
        learning_rate=d.learning_rate,
        buffer_size=d.buffer_size,
        learning_starts=d.learning_starts,
        batch_size=d.batch_size,
        tau=d.tau,
        gamma=d.gamma,
        train_freq=(d.train_freq, "step"),
        gradient_steps=grad_steps,
        action_noise=noise,
        policy_kwargs=policy_kwargs,
        seed=cfg.seed,
        device="cpu",
        tensorboard_log=tb,
        verbose=0,
    )


@dataclass(frozen=True)
class Learner:
    """A scheme's ``algo``: the SB3 class, its network when the scheme brings none, and
    how the config sets it up: ``make(cfg, venv, layouts, (policy, policy_kwargs), tb)``."""

    cls: type[BaseAlgorithm]
    network: NetworkFactory
    make: Callable[[Config, Any, Layouts, PolicySpec, str | None], BaseAlgorithm]


LEARNERS: dict[str, Learner] = {
    "ppo": Learner(ScheduledPPO, ppo_network, make_ppo),
    "ddpg": Learner(DDPG, ddpg_network, make_ddpg),
}


@dataclass(frozen=True)
class SearchLearner:
    """A scheme's ``algo`` outside SB3: ``train(scheme, cfg, run_dir, *, resume, stop,
    progress, extra_manifest)`` writes the run folder, and ``controller(cfg, run_dir)``
    is what evaluates it."""

    train: Callable[..., Path]
    controller: Callable[[Config, Path], Any]


SEARCH_LEARNERS: dict[str, SearchLearner] = {
    "cma": SearchLearner(train_plan_search, lambda cfg, d: PlannedController(cfg, load_plan(d))),
}


def learner(algo: str) -> Learner:
    try:
        return LEARNERS[algo]
    except KeyError:
        raise UserError(
            f"unknown learning algorithm {algo!r} (a scheme's algo); known: "
            f"{', '.join([*LEARNERS, *SEARCH_LEARNERS])}"
        ) from None


def build_model(
    algo: str,
    cfg: Config,
    venv: VecEnv,
    tensorboard: Path | None = None,
    network: NetworkFactory | None = None,
) -> BaseAlgorithm:
    """An untrained SB3 ``algo`` model on ``venv`` (whose ``layouts`` attribute says
    where each part of the observation and action lives) with the scheme's ``network``,
    or the algorithm's own if None."""
    spec = learner(algo)
    layouts = venv.get_attr("layouts")[0]
    policy = (network or spec.network)(layouts, cfg)
    return multi_tensor_updates(
        spec.make(cfg, venv, layouts, policy, str(tensorboard) if tensorboard else None)
    )


def multi_tensor_updates(model: BaseAlgorithm) -> BaseAlgorithm:
    """Every optimiser of ``model`` steps all its tensors at once (torch's ``foreach``
    path, which it takes only on GPUs by default): the same numbers as the per-tensor
    loop, bit for bit (tests/test_training_runs.py), in less Python time."""
    for module in (model.policy, getattr(model, "actor", None), getattr(model, "critic", None)):
        optimizer = getattr(module, "optimizer", None)
        for group in optimizer.param_groups if optimizer is not None else ():
            group["foreach"] = True
    return model


def reward_normalizer(venv: UAVNetworkVecEnv, cfg: Config, algo: str = "ppo") -> VecNormalize:
    """SB3's running reward scaling (observations are already in [−1, 1]). Without it the
    value loss of returns of O(100) dominates the clipped gradient and the policy barely
    moves; it changes the learning signal's scale only, not the task."""
    gamma = cfg.training.ppo.gamma if algo == "ppo" else cfg.training.ddpg.gamma
    return VecNormalize(
        venv, norm_obs=False, norm_reward=cfg.training.normalize_reward, gamma=gamma
    )


def load_model(algo: str, path: Path, venv: UAVNetworkVecEnv | None = None) -> BaseAlgorithm:
    cls = learner(algo).cls
    try:
        return multi_tensor_updates(cls.load(path, env=venv, device="cpu"))
    except Exception as exc:  # corrupt zips raise many different errors inside SB3/torch
        raise UserError(f"cannot load model {path} ({type(exc).__name__}); retrain it") from None
