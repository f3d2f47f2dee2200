"""Controllers from run folders: a trained policy (its mean action or samples of it), a
plan, or a scheme's own controller; and the config a run folder is evaluated under.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from stable_baselines3.common.base_class import BaseAlgorithm

from uavsim.config.loader import config_to_dict, load_config
from uavsim.config.models import Config
from uavsim.errors import UserError
from uavsim.result_files import RunFolder
from uavsim.runner.learners import LEARNERS, SEARCH_LEARNERS, load_model
from uavsim.runner.run_folder import read_manifest, read_run_config
from uavsim.schemes import get_scheme
from uavsim.schemes.base import Scheme
from uavsim.schemes.plan_search import PlannedController
from uavsim.schemes.residual import ResidualController
from uavsim.sim.simulator import Simulator, make_streams


def run_folder_config(
    run_dir: Path,
    files: list[Path] | None = None,
    sets: list[str] | None = None,
    preset: str | None = None,
) -> tuple[Scheme, Config]:
    """A run folder's scheme and its own config, with ``files``, ``sets`` (``--set``
    overrides) and ``preset`` layered over that config (the scheme's fixed keys still
    win), e.g. to evaluate a trained policy under another assumption."""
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

    def reset(self, view) -> None:
        if self.sample:
            seqs = view.episode_seeds
            self.noise = [
                np.random.default_rng(
                    np.random.SeedSequence(s.entropy, spawn_key=(*s.spawn_key, self.NOISE_KEY))
                )
                for s in seqs
            ]

    def act(self, obs: np.ndarray, view) -> np.ndarray:
        if not self.sample:
            action, _ = self.model.predict(obs, deterministic=True)
            return action
        if len(self.noise) != len(obs):
            self.reset(view)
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
        return SEARCH_LEARNERS[scheme.algo].controller(cfg, Path(run_dir))
    path = RunFolder(run_dir).model
    if not path.is_file():
        raise UserError(f"{run_dir} has no {path.name}; finish it with `uavsim train --resume`")
    policy = PolicyController(load_model(scheme.algo, path), cfg.training.eval_policy)
    if scheme.base is not None:  # residual learning: the policy corrects its base
        return ResidualController(policy, scheme.base(cfg), cfg)
    return policy
