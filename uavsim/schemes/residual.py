"""Residual learning over a controller (beyond the paper).

The learner's action r ∈ [−1, 1] is a correction added to a base controller's action:
a = clip(a_base + s ⊙ r, −1, 1), with s = ``training.residual.motion`` on the motion
part and ``training.residual.association`` on the association adjustments (the base's
own association adjustments are 0, i.e. gain-anchored scores). With r = 0 the scheme is
the base controller, so training starts from it; the policy only has to learn what to
change. Training steps the env through :class:`ResidualVecEnv`; evaluation uses
:class:`ResidualController` with the same base and scales.
"""

from __future__ import annotations

import numpy as np
from stable_baselines3.common.vec_env import VecEnvWrapper

from uavsim.config.models import Config
from uavsim.schemes.controller import Controller
from uavsim.sim.simulator import ActionLayout
from uavsim.sim.view import SimView


def residual_scale(lay: ActionLayout, cfg: Config) -> np.ndarray:
    """The scale s (action_size,) of each action entry: motion, association, 0 elsewhere."""
    res = cfg.training.residual
    s = np.zeros(lay.size)
    s[lay.motion] = res.motion
    s[lay.association] = res.association
    return s


def combine(base: np.ndarray, residual: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """clip(base + scale ⊙ residual, −1, 1); base, residual (B, action_size)."""
    return np.clip(base + scale * np.clip(residual, -1.0, 1.0), -1.0, 1.0)


class ResidualVecEnv(VecEnvWrapper):
    """The batched env seen through a base controller: the learner's actions are
    residuals. Spaces, rewards, infos and episode resets are the inner env's; the base
    is reset with every episode (its plan is made on its first act of the episode)."""

    def __init__(self, venv, base: Controller, cfg: Config):
        super().__init__(venv)
        self.view: SimView = venv.get_attr("view")[0]  # what the base controller sees
        self.base = base
        self.scale = residual_scale(self.view.action_layout, cfg)
        self._obs: np.ndarray | None = None

    def reset(self) -> np.ndarray:
        self.base.reset(self.view)
        self._obs = self.venv.reset()
        return self._obs

    def step_async(self, actions: np.ndarray) -> None:
        if self._obs is None:
            self.reset()
        base = self.base.act(self._obs, self.view)
        self.venv.step_async(combine(base, np.asarray(actions), self.scale))

    def step_wait(self):
        obs, reward, done, infos = self.venv.step_wait()
        if np.any(done):  # all scenarios end together and were reset by the inner env
            self.base.reset(self.view)
        self._obs = obs
        return obs, reward, done, infos


class ResidualController:
    """A trained residual policy on top of its base controller (for evaluation)."""

    def __init__(self, policy: Controller, base: Controller, cfg: Config):
        self.policy = policy
        self.base = base
        self.cfg = cfg
        self.scale: np.ndarray | None = None

    def reset(self, view: SimView) -> None:
        self.scale = residual_scale(view.action_layout, self.cfg)
        self.base.reset(view)
        self.policy.reset(view)

    def act(self, obs: np.ndarray, view: SimView) -> np.ndarray:
        if self.scale is None:
            self.scale = residual_scale(view.action_layout, self.cfg)
        base = self.base.act(obs, view)
        return combine(base, self.policy.act(obs, view), self.scale)
