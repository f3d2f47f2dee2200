"""Warm start of a PPO policy by imitation of an expert controller (beyond the paper).

1. **Behaviour cloning.** The expert (say ``heuristic-sat``'s controller) flies the
   training env for ``imitation.episodes`` episodes; every (observation, expert action)
   pair is kept. The policy is fitted by the negative log-likelihood of the expert's
   actions under SB3's own Gaussian (``policy.evaluate_actions``) with its log std held
   at ``imitation.log_std``: a mean-squared error of the mean action, scaled.
2. **DAgger.** In each further round the cloned policy flies (its mean action) and the
   expert labels the states it visits: the data grows where cloning drifts; the policy
   is fitted again on everything so far.
3. **Critic first.** PPO then starts from the cloned actor, which stays frozen for its
   first ``imitation.critic_steps`` env steps (:class:`CriticFirst`): the value function
   learns the cloned policy's returns before the actor moves, so the first policy
   updates follow a critic that knows the policy.

The ``imitation`` package was not used: its release (1.0.1) needs gymnasium 0.29 and
stable-baselines3 2.2, older than this project's. The loss is written over SB3's policy.
The warm start's env steps count towards ``training.total_steps``; per round it writes a
row of ``warmstart.csv`` (docs/model.md).
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pandas as pd
import torch
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import BaseCallback

from uavsim.config.models import Config
from uavsim.envs.vec_env import UAVNetworkVecEnv
from uavsim.result_files import RunFolder
from uavsim.runner.run_folder import atomic_write_csv
from uavsim.schemes.base import Controller

WARMSTART_COLUMNS = [
    "round",
    "driver",  # who flew the round's episodes: expert, or the cloned policy
    "env_steps",  # warm-start env steps so far
    "samples",  # (observation, expert action) pairs in the data so far
    "mean_satisfaction",  # of the round's episodes, under its driver
    "uav_failures",  # per episode
    "violations_per_episode",  # violating UAV-slots
    "action_mse",  # mean squared error of the policy's mean action on the round's states
    "clone_loss",  # the cloning loss after the round's fit
    "wall_time_s",
]
# the parameters of the critic, by name: SB3's MlpPolicy (value_net, mlp_extractor.value_net)
# and the per-UAV policy (mlp_extractor.critic); the rest is the actor (and its log std)
CRITIC_PREFIXES = ("value_net.", "mlp_extractor.value_net.", "mlp_extractor.critic.")


def actor_parameters(policy: torch.nn.Module) -> list[torch.nn.Parameter]:
    return [p for n, p in policy.named_parameters() if not n.startswith(CRITIC_PREFIXES)]


def mean_action(policy, obs: np.ndarray) -> np.ndarray:
    """The policy's mean action (B, action_size), unclipped."""
    with torch.no_grad():
        obs_t, _ = policy.obs_to_tensor(obs)
        return policy.get_distribution(obs_t).distribution.mean.cpu().numpy()


def rollout(
    venv: UAVNetworkVecEnv, expert: Controller, policy, cloned_drives: bool
) -> tuple[np.ndarray, np.ndarray, dict[str, float]]:
    """One batch of episodes (n_envs scenarios) flown by the expert or by the policy's
    mean action; returns the observations, the expert's actions on them, and the
    episodes' mean satisfaction, failures and violating UAV-slots."""
    view = venv.view
    obs = venv.reset()
    expert.reset(view)
    obs_rows, act_rows, mse, viol = [], [], [], np.zeros(venv.num_envs)
    sat, failed = np.zeros(venv.num_envs), np.zeros(venv.num_envs)
    for _ in range(view.n_slots):
        target = np.clip(expert.act(obs, view), -1.0, 1.0)
        own = mean_action(policy, obs)
        obs_rows.append(obs)
        act_rows.append(target)
        mse.append(float(np.mean((np.clip(own, -1.0, 1.0) - target) ** 2)))
        obs, _, dones, infos = venv.step(np.clip(own, -1.0, 1.0) if cloned_drives else target)
        viol += [i["violating_uavs"] for i in infos]
        if dones[0]:
            sat = np.array([i["episode_satisfaction"] for i in infos])
            failed = np.array([i["failed"].sum() for i in infos], dtype=float)
    stats = {
        "mean_satisfaction": float(sat.mean()),
        "uav_failures": float(failed.mean()),
        "violations_per_episode": float(viol.mean()),
        "action_mse": float(np.mean(mse)),
    }
    return np.concatenate(obs_rows), np.concatenate(act_rows), stats


def fit_clone(
    policy, obs: np.ndarray, actions: np.ndarray, cfg: Config, rng: np.random.Generator,
    optimizer: torch.optim.Optimizer,
) -> float:  # fmt: skip
    """``imitation.epochs`` passes of minibatch Adam on −log π(a_expert | s); returns the
    last pass's mean loss."""
    im = cfg.training.imitation
    obs_t = torch.as_tensor(obs, dtype=torch.float32)
    act_t = torch.as_tensor(actions, dtype=torch.float32)
    policy.set_training_mode(True)
    last = float("nan")
    for _ in range(im.epochs):
        order = rng.permutation(len(obs))
        losses = []
        for start in range(0, len(order), im.batch_size):
            idx = torch.as_tensor(order[start : start + im.batch_size])
            _, log_prob, _ = policy.evaluate_actions(obs_t[idx], act_t[idx])
            loss = -log_prob.mean()
            optimizer.zero_grad()
            loss.backward()
            optimizer.step()
            losses.append(loss.item())
        last = float(np.mean(losses))
    policy.set_training_mode(False)
    return last


def warm_start(
    model: BaseAlgorithm, venv: UAVNetworkVecEnv, expert: Controller, cfg: Config, run_dir: Path
) -> int:
    """Clone ``expert`` into ``model``'s policy (behaviour cloning, then DAgger rounds) on
    the training env ``venv``; write ``warmstart.csv``; return the env steps it took.
    The policy's log std is left at ``imitation.log_std`` for PPO."""
    im, policy = cfg.training.imitation, model.policy
    log_std = getattr(policy, "log_std", None)
    if isinstance(log_std, torch.nn.Parameter):
        with torch.no_grad():
            log_std.fill_(im.log_std)
        log_std.requires_grad_(False)  # cloning fits the mean; PPO moves the std later
    params = [p for p in actor_parameters(policy) if p.requires_grad]
    optimizer = torch.optim.Adam(params, lr=im.learning_rate)
    rng = np.random.default_rng(cfg.seed)
    batches = -(-im.episodes // venv.num_envs)  # whole batches of n_envs episodes
    obs_all, act_all, rows, steps, t0 = [], [], [], 0, time.perf_counter()
    for r in range(im.rounds):
        stats = []
        for _ in range(batches):
            obs, act, st = rollout(venv, expert, policy, cloned_drives=r > 0)
            obs_all.append(obs)
            act_all.append(act)
            stats.append(st)
            steps += len(obs)
        loss = fit_clone(
            policy, np.concatenate(obs_all), np.concatenate(act_all), cfg, rng, optimizer
        )
        rows.append({
            "round": r, "driver": "cloned" if r else "expert", "env_steps": steps,
            "samples": sum(map(len, obs_all)),
            **{k: float(np.mean([s[k] for s in stats])) for k in stats[0]},
            "clone_loss": loss, "wall_time_s": round(time.perf_counter() - t0, 3),
        })  # fmt: skip
        atomic_write_csv(
            pd.DataFrame(rows, columns=WARMSTART_COLUMNS), RunFolder(run_dir).warmstart
        )
    if isinstance(log_std, torch.nn.Parameter):
        log_std.requires_grad_(True)
    return steps


class CriticFirst(BaseCallback):
    """Keeps the actor frozen (no gradient) for the PPO updates of rollouts that end at
    or before ``until`` env steps, so that only the value function learns there."""

    def __init__(self, until: int):
        super().__init__()
        self.until = until

    def _set(self) -> None:
        frozen = self.num_timesteps <= self.until
        for p in actor_parameters(self.model.policy):
            p.requires_grad_(not frozen)

    def _on_training_start(self) -> None:
        self._set()

    def _on_rollout_end(self) -> None:
        self._set()

    def _on_step(self) -> bool:
        return True

    def _on_training_end(self) -> None:
        for p in actor_parameters(self.model.policy):
            p.requires_grad_(True)
