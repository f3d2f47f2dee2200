"""``UAVNetworkVecEnv``: B scenarios stepped by one :class:`Simulator` call (SB3 VecEnv).

Not B Python envs in a loop: every slot of every scenario is computed by the same numpy
calls. All scenarios have the same episode length, so they end and auto-reset together;
each info then carries ``terminal_observation`` and ``episode_satisfaction``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from stable_baselines3.common.vec_env.base_vec_env import VecEnv, VecEnvIndices

from uavsim.config.models import Config
from uavsim.envs.spaces import action_space, observation_space, split_infos
from uavsim.sim.simulator import Simulator, make_streams


class UAVNetworkVecEnv(VecEnv):
    """SB3 VecEnv of ``n_envs`` scenarios of ``config``, stepped by one batched
    :class:`Simulator` on the training streams of ``seed`` (default: the config's)."""

    def __init__(self, config: Config | None = None, n_envs: int = 8, seed: int | None = None):
        self.config = config or Config()
        self.base_seed = self.config.seed if seed is None else seed
        self.sim = Simulator(self.config, make_streams(self.base_seed, n_envs))
        self.render_mode = None
        super().__init__(n_envs, observation_space(self.sim), action_space(self.sim))
        self._actions: np.ndarray | None = None
        self._episode_sat = np.zeros(n_envs)
        self._needs_reset = True

    @property
    def layouts(self):
        """Where each part of the observation and the action lives (policy networks)."""
        return self.sim.layouts

    @property
    def view(self):
        """The simulator as controllers see it, read-only (a residual learner's base)."""
        return self.sim.view

    def set_battery(self, joules: float) -> None:
        """The battery of the episodes reset from now on (a training curriculum)."""
        self.sim.battery_j = joules

    # -- VecEnv API -------------------------------------------------------------
    def seed(self, seed: int | None = None) -> Sequence[int | None]:
        """Restart every scenario's stream from ``seed`` (SB3 calls it with the model's)."""
        if seed is not None:
            self.base_seed = seed
            self.sim.rngs = make_streams(seed, self.num_envs)
        return [self.base_seed] * self.num_envs

    def reset(self) -> np.ndarray:
        """A new episode in every scenario; the observations (n_envs, obs_size)."""
        self._episode_sat[:] = 0.0
        self._needs_reset = False
        return self.sim.reset()

    def step_async(self, actions: np.ndarray) -> None:
        """Keep the actions (n_envs, action_size) for :meth:`step_wait`."""
        self._actions = np.asarray(actions)

    def step_wait(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[dict]]:
        """One slot of every scenario: observations, rewards, dones and per-scenario infos
        (the unscaled reward, and at an episode's end its terminal observation and mean
        satisfaction); every scenario ends, and is reset, together."""
        assert self._actions is not None, "step_async must come first"
        if self._needs_reset:
            self.reset()
        obs, reward, done, info = self.sim.step(self._actions)
        self._episode_sat += np.mean(info["satisfaction"], axis=-1)
        infos = split_infos(info, self.num_envs)
        for inf, r in zip(infos, reward.tolist(), strict=True):
            inf["reward"] = r  # unscaled, even under VecNormalize
        dones = np.full(self.num_envs, done)
        if done:
            for i, inf in enumerate(infos):
                inf["terminal_observation"] = obs[i]
                inf["episode_satisfaction"] = self._episode_sat[i] / self.sim.n_slots
                inf["TimeLimit.truncated"] = False
            obs = self.reset()
        return obs, reward.astype(np.float32), dones, infos

    def close(self) -> None:
        """Nothing to release: the simulator lives in this process."""
        pass

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        """This env's attribute, once per index (the scenarios share one simulator)."""
        return [getattr(self, attr_name) for _ in self._get_indices(indices)]

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        """Set this env's attribute (for every index at once)."""
        setattr(self, attr_name, value)

    def env_method(
        self, method_name: str, *method_args, indices: VecEnvIndices = None, **method_kwargs
    ) -> list[Any]:
        """Call this env's method once per index (say ``set_battery`` with one index)."""
        fn = getattr(self, method_name)
        return [fn(*method_args, **method_kwargs) for _ in self._get_indices(indices)]

    def env_is_wrapped(self, wrapper_class: type, indices: VecEnvIndices = None) -> list[bool]:
        """No gymnasium wrappers inside: False for every index."""
        return [False for _ in self._get_indices(indices)]
