"""Train a learning scheme with stable-baselines3 on the batched env.

Writes a run folder (see :mod:`uavsim.runner.run_folder`): the learning curve (one row
per training episode of all envs), periodic checkpoints and the final ``model.zip``.
"""

from __future__ import annotations

import contextlib
import json
import pickle
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import torch
from stable_baselines3 import DDPG, PPO
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.noise import OrnsteinUhlenbeckActionNoise, VectorizedActionNoise
from stable_baselines3.common.on_policy_algorithm import OnPolicyAlgorithm
from stable_baselines3.common.utils import LinearSchedule
from stable_baselines3.common.vec_env import VecEnv, VecNormalize

from uavsim.config.models import Config
from uavsim.envs.vec_env import UAVNetworkVecEnv
from uavsim.errors import UserError
from uavsim.result_files import read_result_csv
from uavsim.runner.curriculum import curriculum_callbacks
from uavsim.runner.diagnostics import TrainingDiagnostics
from uavsim.runner.imitation import CriticFirst, warm_start
from uavsim.runner.run_folder import (
    announce_start,
    atomic_write_csv,
    atomic_write_text,
    check_training_folder,
    record_resume,
    write_manifest,
)
from uavsim.schemes.base import NetworkFactory, Scheme
from uavsim.schemes.networks import PolicySpec, ppo_network
from uavsim.sim.simulator import Layouts

CURVE_COLUMNS = [
    "env_steps",
    "episode",
    "mean_satisfaction",
    "std_satisfaction",
    "mean_return",
    "violations_per_episode",
    "uav_failures",
    "wall_time_s",  # timing column: differs between identical runs
]


def ddpg_network(layouts: Layouts, cfg: Config) -> PolicySpec:
    return "MlpPolicy", {"net_arch": list(cfg.training.ddpg.net_arch)}


def learning_rate(initial: float, schedule: str):
    """SB3's learning rate: constant, or linear from ``initial`` to 0 over the run."""
    if schedule == "linear":
        return LinearSchedule(initial, 0.0, 1.0)
    return initial


def make_ppo(cfg: Config, venv, layouts: Layouts, spec: PolicySpec, tb: str | None) -> PPO:
    p = cfg.training.ppo
    policy, policy_kwargs = spec
    model = PPO(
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
    "ppo": Learner(PPO, ppo_network, make_ppo),
    "ddpg": Learner(DDPG, ddpg_network, make_ddpg),
}


@dataclass(frozen=True)
class SearchLearner:
    """A scheme's ``algo`` outside SB3: ``train(scheme, cfg, run_dir, *, resume, stop,
    progress, extra_manifest)`` writes the run folder, and ``controller(cfg, run_dir)``
    is what evaluates it."""

    train: Callable[..., Path]
    controller: Callable[[Config, Path], Any]


def _cma() -> SearchLearner:
    from uavsim.runner.plan_search import load_plan, train_plan_search
    from uavsim.schemes.plan_search import PlannedController

    return SearchLearner(train_plan_search, lambda cfg, d: PlannedController(cfg, load_plan(d)))


# built on first use: plan-search's modules import this one
SEARCH_LEARNERS: dict[str, Callable[[], SearchLearner]] = {"cma": _cma}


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


class RunLogger(BaseCallback):
    """Learning-curve rows at every episode end, SB3's training metrics after every update
    (:mod:`uavsim.runner.diagnostics`), checkpoints, and a progress bar."""

    def __init__(self, run_dir: Path, cfg: Config, rows: list[dict], progress):
        super().__init__()
        self.run_dir = run_dir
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
            atomic_write_csv(
                pd.DataFrame(self.rows, columns=CURVE_COLUMNS), self.run_dir / "curve.csv"
            )
            if not self.row_per_update:
                self.diagnostics.write(self.num_timesteps)
            if self.num_timesteps >= self.next_ckpt:
                save_checkpoint(self.model, self.run_dir, self.num_timesteps)
                self.next_ckpt += self.every
            self.progress(self.num_timesteps, row["mean_satisfaction"])
        return True


def reward_normalizer(venv: UAVNetworkVecEnv, cfg: Config, algo: str = "ppo") -> VecNormalize:
    """SB3's running reward scaling (observations are already in [−1, 1]). Without it the
    value loss of returns of O(100) dominates the clipped gradient and the policy barely
    moves; it changes the learning signal's scale only, not the task."""
    gamma = cfg.training.ppo.gamma if algo == "ppo" else cfg.training.ddpg.gamma
    return VecNormalize(
        venv, norm_obs=False, norm_reward=cfg.training.normalize_reward, gamma=gamma
    )


class TrainingInterrupted(KeyboardInterrupt):
    """Training stopped on SIGINT or SIGTERM after saving a checkpoint at ``steps``."""

    def __init__(self, run_dir: Path, steps: int, signum: int):
        super().__init__(run_dir, steps, signum)  # args: picklable across worker processes
        self.run_dir, self.steps, self.signum = Path(run_dir), steps, signum


class StopOnSignal(BaseCallback):
    """Ends ``learn`` at the next env step after SIGINT or SIGTERM, so that the caller can
    save a checkpoint there; a second signal stops at once (KeyboardInterrupt)."""

    def __init__(self) -> None:
        super().__init__()
        self.signum: int | None = None

    def _on_step(self) -> bool:
        return self.signum is None

    def _handle(self, signum: int, frame) -> None:
        if self.signum is not None:
            raise KeyboardInterrupt
        self.signum = signum
        print(
            f"\n{signal.Signals(signum).name}: saving a checkpoint after this step "
            "(Ctrl-C again stops at once)",
            file=sys.stderr,
            flush=True,
        )

    @contextlib.contextmanager
    def installed(self) -> Iterator[None]:
        """Catch SIGINT and SIGTERM inside the block (main thread only: signal handlers
        cannot be set elsewhere, e.g. in a Ray worker thread)."""
        if threading.current_thread() is not threading.main_thread():
            yield
            return
        old = {s: signal.signal(s, self._handle) for s in (signal.SIGINT, signal.SIGTERM)}
        try:
            yield
        finally:
            for s, handler in old.items():
                signal.signal(s, handler)


# checkpoints kept per run: the newest, and two to fall back on should it be unreadable
# (a 1 M-step run would otherwise keep 50 of about 2.5 MB)
KEEP_CHECKPOINTS = 3


def save_checkpoint(model: BaseAlgorithm, run_dir: Path, steps: int) -> None:
    """Save ``model`` (and its VecNormalize statistics) as ``checkpoints/step_N.zip`` and
    delete all but the newest :data:`KEEP_CHECKPOINTS`."""
    ckpt = run_dir / "checkpoints"
    ckpt.mkdir(parents=True, exist_ok=True)
    path = ckpt / f"step_{steps:09d}.zip"
    tmp = ckpt / f".tmp_{steps:09d}.zip"
    model.save(tmp)
    norm = model.get_vec_normalize_env()
    if norm is not None:
        norm.save(str(path.with_suffix(".vecnormalize.pkl")))
    tmp.replace(path)
    atomic_write_text(ckpt / "latest.json", json.dumps({"steps": steps, "file": path.name}))
    for old, _ in saved_checkpoints(run_dir)[KEEP_CHECKPOINTS:]:  # the newest few suffice
        old.with_suffix(".vecnormalize.pkl").unlink(missing_ok=True)
        old.unlink(missing_ok=True)


def saved_checkpoints(run_dir: Path) -> list[tuple[Path, int]]:
    """Every ``checkpoints/step_*.zip`` of ``run_dir`` as (path, steps), newest first.

    Read from the file names (``latest.json`` is only a pointer for people), so a lost or
    corrupted pointer never hides the checkpoints themselves."""
    out = []
    for path in (run_dir / "checkpoints").glob("step_*.zip"):
        try:
            out.append((path, int(path.stem.removeprefix("step_"))))
        except ValueError:
            continue
    return sorted(out, key=lambda item: item[1], reverse=True)


def load_checkpoint(algo: str, run_dir: Path, base: UAVNetworkVecEnv):
    """The newest checkpoint of ``run_dir`` that loads, as (model, steps), or None if the
    folder has none. A corrupted newest checkpoint falls back to the one before it (with a
    warning); nothing is deleted."""
    found = saved_checkpoints(run_dir)
    for path, steps in found:
        try:
            venv = VecNormalize.load(str(path.with_suffix(".vecnormalize.pkl")), base)
            return load_model(algo, path, venv), steps
        except (UserError, OSError, EOFError, pickle.UnpicklingError, ValueError) as exc:
            reason = exc if isinstance(exc, UserError) else type(exc).__name__
            print(f"warning: skipping unreadable checkpoint {path.name}: {reason}", file=sys.stderr)
    if found:
        raise UserError(
            f"no checkpoint in {run_dir / 'checkpoints'} can be read; "
            "train into another --out (this folder is left as it is)"
        )
    return None


def load_model(algo: str, path: Path, venv: UAVNetworkVecEnv | None = None) -> BaseAlgorithm:
    cls = learner(algo).cls
    try:
        return multi_tensor_updates(cls.load(path, env=venv, device="cpu"))
    except Exception as exc:  # corrupt zips raise many different errors inside SB3/torch
        raise UserError(f"cannot load model {path} ({type(exc).__name__}); retrain it") from None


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
    if scheme.algo in SEARCH_LEARNERS:  # not SB3: its own loop and run files
        return SEARCH_LEARNERS[scheme.algo]().train(
            scheme, cfg, run_dir, resume=resume, stop=StopOnSignal(),
            progress=progress or (lambda steps, sat: None), extra_manifest=extra_manifest,
        )  # fmt: skip
    total = cfg.training.total_steps
    ckpts = saved_checkpoints(run_dir)
    interrupted = f"checkpoint at step {ckpts[0][1]}" if ckpts else None
    if check_training_folder(
        run_dir, cfg, resume=resume, model_file="model.zip", interrupted=interrupted,
        target_steps=total,
    ):  # fmt: skip
        return run_dir  # finished: the model, curve and checkpoints stay as they are
    if tensorboard:
        _require_tensorboard()
    torch.set_num_threads(1)
    base = scheme.training_env(
        UAVNetworkVecEnv(cfg, n_envs=cfg.training.n_envs, seed=cfg.seed), cfg
    )
    found = load_checkpoint(scheme.algo, run_dir, base) if resume else None
    announce_start(run_dir, resume, found[1] if found else None)
    if found:
        model, steps = found
        model.num_timesteps = steps
        record_resume(run_dir, steps)
        rows = _curve_rows_until(run_dir / "curve.csv", steps)
    else:
        run_dir.mkdir(parents=True, exist_ok=True)
        write_manifest(run_dir, cfg, scheme.name, {"algo": scheme.algo, **(extra_manifest or {})})
        tb = run_dir / "tb" if tensorboard else None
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
    tmp.replace(run_dir / "model.zip")
    atomic_write_text(run_dir / "model.json", json.dumps({"steps": int(model.num_timesteps)}))
    return run_dir


def _warm_callbacks(scheme: Scheme, cfg: Config, run_dir: Path) -> list[BaseCallback]:
    """A warm-started scheme's PPO keeps its actor frozen until the critic has learnt the
    cloned policy's returns: ``imitation.critic_steps`` after the warm start's last env
    step (``warmstart.csv``, so a resumed run freezes it as long as the first run did)."""
    if scheme.expert is None:
        return []
    warm = read_result_csv(run_dir / "warmstart.csv", ["env_steps"], "retrain the run")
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


def run_folder_config(
    run_dir: Path,
    files: list[Path] | None = None,
    sets: list[str] | None = None,
    preset: str | None = None,
) -> tuple[Scheme, Config]:
    """A run folder's scheme and its own config, with ``files``, ``sets`` (``--set``
    overrides) and ``preset`` layered over that config (the scheme's fixed keys still
    win), e.g. to evaluate a trained policy under another assumption."""
    from uavsim.config.loader import config_to_dict, load_config
    from uavsim.runner.run_folder import read_manifest, read_run_config
    from uavsim.schemes import get_scheme

    scheme = get_scheme(read_manifest(run_dir)["scheme"])
    cfg = read_run_config(run_dir)
    if files or sets or preset:
        cfg = load_config(
            files or [],
            sets or [],
            preset=preset,
            base=config_to_dict(cfg),
            scheme=(scheme.name, {}, scheme.patch),
        )
    return scheme, cfg


def check_policy_fits(controller, cfg: Config) -> None:
    """A trained policy evaluated under ``cfg`` must see the observation and produce the
    action it was trained with (N, K, the association and beam parts fix both)."""
    from uavsim.schemes.plan_search import PlannedController
    from uavsim.sim.simulator import Simulator, make_streams

    if isinstance(controller, PlannedController) and controller.offsets is not None:
        if len(controller.offsets) != cfg.scene.n_uavs:
            raise UserError(
                f"the trained plan moves {len(controller.offsets)} UAVs, this config has "
                f"{cfg.scene.n_uavs}: evaluate under a config with the same N"
            )
        return
    if not isinstance(controller, PolicyController):
        return
    sim = Simulator(cfg, make_streams(0, 1))
    want_obs = controller.model.observation_space.shape
    want_act = controller.model.action_space.shape
    if want_obs != (sim.obs_size,) or want_act != (sim.action_layout.size,):
        raise UserError(
            f"the trained policy takes observations of shape {want_obs} and actions of "
            f"shape {want_act}, this config needs ({sim.obs_size},) and "
            f"({sim.action_layout.size},): N, K, the antennas of pure-ppo or the action "
            "parts changed; evaluate under a config of the same shape"
        )


class PolicyController:
    """A trained SB3 policy as a :class:`~uavsim.schemes.base.Controller`: its mean
    action (``policy="mean"``), or a sample of its Gaussian (``"sample"``), clipped to
    [−1, 1] as SB3 does. The sampling noise of scenario b comes from a child of b's
    stream's seed sequence, so it is the same for any batch, never touches the
    scenario's own draws (common random numbers), and differs between episodes."""

    NOISE_KEY = 0x5A  # the spawn-key entry that makes the noise stream a child

    def __init__(self, model: BaseAlgorithm, policy: str = "mean"):
        self.model = model
        self.sample = policy == "sample"
        if self.sample and not hasattr(model.policy, "get_distribution"):
            raise UserError(
                f"{type(model).__name__}'s policy is deterministic: it has no action "
                "distribution to sample (set training.eval_policy=mean)"
            )
        self.noise: list[np.random.Generator] = []

    def reset(self, sim) -> None:
        if self.sample:
            seqs = [g.bit_generator.seed_seq for g in sim.rngs]
            self.noise = [
                np.random.default_rng(
                    np.random.SeedSequence(s.entropy, spawn_key=(*s.spawn_key, self.NOISE_KEY))
                )
                for s in seqs
            ]

    def act(self, obs: np.ndarray, sim) -> np.ndarray:
        if not self.sample:
            action, _ = self.model.predict(obs, deterministic=True)
            return action
        if len(self.noise) != len(obs):
            self.reset(sim)
        with torch.no_grad():
            obs_t, _ = self.model.policy.obs_to_tensor(obs)
            dist = self.model.policy.get_distribution(obs_t).distribution
            mean, std = dist.mean.cpu().numpy(), dist.stddev.cpu().numpy()
        z = np.stack([g.standard_normal(mean.shape[1]) for g in self.noise])
        return np.clip(mean + std * z, -1.0, 1.0)


def torch_in_the_loop(scheme: Scheme) -> bool:
    """Whether ``scheme``'s actions come from a torch network (an SB3 learner): its
    evaluations then agree across CPUs within a tolerance, not bit for bit
    (:mod:`uavsim.analysis.compare`)."""
    return scheme.algo in LEARNERS


def scheme_controller(scheme: Scheme, cfg: Config, run_dir: Path):
    """The controller that evaluates ``scheme``: its trained policy from
    ``run_dir/model.zip`` if it learns, else its own controller."""
    if not scheme.learns:
        return scheme.controller(cfg)
    if scheme.algo in SEARCH_LEARNERS:
        return SEARCH_LEARNERS[scheme.algo]().controller(cfg, Path(run_dir))
    path = Path(run_dir) / "model.zip"
    if not path.is_file():
        raise UserError(f"{run_dir} has no model.zip; finish it with `uavsim train --resume`")
    policy = PolicyController(load_model(scheme.algo, path), cfg.training.eval_policy)
    return scheme.trained_controller(policy, cfg)
