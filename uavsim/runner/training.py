"""Train a learning scheme with stable-baselines3 on the batched env.

Writes a run folder (see :mod:`uavsim.runner.run_folder`): the learning curve (one row
per training episode of all envs), periodic checkpoints and the final ``model.zip``.
"""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import torch
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.on_policy_algorithm import OnPolicyAlgorithm

from uavsim.config.models import Config
from uavsim.envs.vec_env import UAVNetworkVecEnv
from uavsim.errors import UserError
from uavsim.result_files import RunFolder, read_result_csv
from uavsim.runner.checkpoints import (
    StopOnSignal,
    TrainingInterrupted,
    load_checkpoint,
    save_checkpoint,
    saved_checkpoints,
)
from uavsim.runner.curriculum import curriculum_callbacks
from uavsim.runner.diagnostics import TrainingDiagnostics
from uavsim.runner.imitation import CriticFirst, warm_start
from uavsim.runner.learners import SEARCH_LEARNERS, build_model, reward_normalizer
from uavsim.runner.run_folder import (
    CURVE_COLUMNS,
    announce_start,
    atomic_write_csv,
    atomic_write_text,
    check_training_folder,
    record_resume,
    write_manifest,
)
from uavsim.schemes.base import Scheme
from uavsim.schemes.residual import ResidualVecEnv


class RunLogger(BaseCallback):
    """Learning-curve rows at every episode end, SB3's training metrics after every update
    (:mod:`uavsim.runner.diagnostics`), checkpoints, and a progress bar."""

    def __init__(self, run_dir: Path, cfg: Config, rows: list[dict], progress):
        super().__init__()
        self.run_dir = run_dir
        self.folder = RunFolder(run_dir)
        self.rows = rows
        self.progress = progress
        self.every = cfg.training.checkpoint_every
        self.next_ckpt = 0
        self.returns: np.ndarray | None = None
        self.violations: np.ndarray | None = None
        self.t0 = time.perf_counter()
        self.wall_offset = rows[-1]["wall_time_s"] if rows else 0.0
        self.diagnostics = TrainingDiagnostics(run_dir)
        self.row_per_update = True  # on-policy; off-policy: one diagnostics row per episode

    def _on_training_start(self) -> None:
        n = self.training_env.num_envs
        self.returns = np.zeros(n)
        self.violations = np.zeros(n)
        self.next_ckpt = (self.num_timesteps // self.every + 1) * self.every
        self.diagnostics.start(self.model._n_updates)
        self.row_per_update = isinstance(self.model, OnPolicyAlgorithm)

    def _on_rollout_start(self) -> None:
        # after the previous train() call, before SB3's next log dump clears its values
        self.diagnostics.collect(self.model.logger.name_to_value)
        if self.row_per_update:
            self.diagnostics.write(self.num_timesteps)

    def _on_training_end(self) -> None:
        self.diagnostics.collect(self.model.logger.name_to_value)
        self.diagnostics.write(self.num_timesteps)

    def _on_step(self) -> bool:
        infos = self.locals["infos"]
        self.returns += [i["reward"] for i in infos]
        self.violations += [i["violating_uavs"] for i in infos]
        if self.locals["dones"][0]:
            sat = np.array([i["episode_satisfaction"] for i in infos])
            row = {
                "env_steps": self.num_timesteps,
                "episode": (self.rows[-1]["episode"] + 1) if self.rows else 1,
                "mean_satisfaction": float(sat.mean()),
                "std_satisfaction": float(sat.std()),
                "mean_return": float(self.returns.mean()),
                "violations_per_episode": float(self.violations.mean()),
                "uav_failures": float(np.mean([i["failed"].sum() for i in infos])),
                "wall_time_s": round(self.wall_offset + time.perf_counter() - self.t0, 3),
            }
            self.rows.append(row)
            self.returns[:] = 0.0
            self.violations[:] = 0.0
            atomic_write_csv(pd.DataFrame(self.rows, columns=CURVE_COLUMNS), self.folder.curve)
            if not self.row_per_update:
                self.diagnostics.write(self.num_timesteps)
            if self.num_timesteps >= self.next_ckpt:
                save_checkpoint(self.model, self.run_dir, self.num_timesteps)
                self.next_ckpt += self.every
            self.progress(self.num_timesteps, row["mean_satisfaction"])
        return True


def train(
    scheme: Scheme,
    cfg: Config,
    run_dir: Path,
    *,
    resume: bool = False,
    tensorboard: bool = False,
    progress=None,
    extra_manifest: dict[str, Any] | None = None,
) -> Path:
    """Train ``scheme`` on ``cfg`` (already patched by the scheme) into ``run_dir``.

    SIGINT or SIGTERM during training saves a checkpoint at the current step and raises
    :class:`TrainingInterrupted`; ``resume=True`` continues from the newest checkpoint."""
    if not scheme.learns:
        raise UserError(
            f"scheme {scheme.name!r} does not learn; run `uavsim evaluate {scheme.name}`"
        )
    run_dir = Path(run_dir)
    folder = RunFolder(run_dir)
    if scheme.algo in SEARCH_LEARNERS:  # not SB3: its own loop and run files
        return SEARCH_LEARNERS[scheme.algo].train(
            scheme, cfg, run_dir, resume=resume, stop=StopOnSignal(),
            progress=progress or (lambda steps, sat: None), extra_manifest=extra_manifest,
        )  # fmt: skip
    total = cfg.training.total_steps
    ckpts = saved_checkpoints(run_dir)
    interrupted = f"checkpoint at step {ckpts[0][1]}" if ckpts else None
    if check_training_folder(
        run_dir, cfg, resume=resume, model_file=RunFolder.MODEL, interrupted=interrupted,
        target_steps=total,
    ):  # fmt: skip
        return run_dir  # finished: the model, curve and checkpoints stay as they are
    if tensorboard:
        _require_tensorboard()
    torch.set_num_threads(1)
    base = UAVNetworkVecEnv(cfg, n_envs=cfg.training.n_envs, seed=cfg.seed)
    if scheme.base is not None:  # residual learning: the learner corrects the base's actions
        base = ResidualVecEnv(base, scheme.base(cfg), cfg)
    found = load_checkpoint(scheme.algo, run_dir, base) if resume else None
    announce_start(run_dir, resume, found[1] if found else None)
    if found:
        model, steps = found
        model.num_timesteps = steps
        record_resume(run_dir, steps)
        rows = _curve_rows_until(folder.curve, steps)
    else:
        run_dir.mkdir(parents=True, exist_ok=True)
        write_manifest(run_dir, cfg, scheme.name, {"algo": scheme.algo, **(extra_manifest or {})})
        tb = folder.tensorboard if tensorboard else None
        venv = reward_normalizer(base, cfg, scheme.algo)
        model = build_model(scheme.algo, cfg, venv, tb, scheme.network)
        rows = []
        if scheme.expert is not None:  # imitation first; its env steps count
            model.num_timesteps = warm_start(model, base, scheme.expert(cfg), cfg, run_dir)
    logger = RunLogger(run_dir, cfg, rows, progress or (lambda steps, sat: None))
    remaining = max(0, total - model.num_timesteps)
    if remaining:
        stop = StopOnSignal()
        extra = [
            *curriculum_callbacks(cfg, base, model.num_timesteps),
            *_warm_callbacks(scheme, cfg, run_dir),
        ]
        with stop.installed():
            model.learn(
                remaining,
                callback=[logger, stop, *extra],
                reset_num_timesteps=model.num_timesteps == 0,
                tb_log_name="tb",
            )
        # the final state as a checkpoint too: a later, larger --steps continues from it
        save_checkpoint(model, run_dir, model.num_timesteps)
        if stop.signum is not None:
            raise TrainingInterrupted(run_dir, int(model.num_timesteps), stop.signum)
    tmp = run_dir / ".model.tmp.zip"
    model.save(tmp)
    tmp.replace(folder.model)
    atomic_write_text(folder.model_info, json.dumps({"steps": int(model.num_timesteps)}))
    return run_dir


def _warm_callbacks(scheme: Scheme, cfg: Config, run_dir: Path) -> list[BaseCallback]:
    """A warm-started scheme's PPO keeps its actor frozen until the critic has learnt the
    cloned policy's returns: ``imitation.critic_steps`` after the warm start's last env
    step (``warmstart.csv``, so a resumed run freezes it as long as the first run did)."""
    if scheme.expert is None:
        return []
    warm = read_result_csv(RunFolder(run_dir).warmstart, ["env_steps"], "retrain the run")
    return [CriticFirst(int(warm["env_steps"].iloc[-1]) + cfg.training.imitation.critic_steps)]


def _require_tensorboard() -> None:
    try:
        import tensorboard as _tb  # noqa: F401
    except ImportError:
        raise UserError(
            "--tensorboard needs the tensorboard package: pip install tensorboard"
        ) from None


def _curve_rows_until(curve: Path, steps: int) -> list[dict]:
    """The rows of a resumed run's curve.csv up to its checkpoint's step (later rows are
    trained again)."""
    if not curve.is_file():
        return []
    return [r for r in pd.read_csv(curve).to_dict("records") if r["env_steps"] <= steps]
