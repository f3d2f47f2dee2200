"""``UAVNetworkEnv``: one scenario as a gymnasium env, a thin adapter over the simulator."""

from __future__ import annotations

from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

from uavsim.config.models import Config
from uavsim.envs.spaces import action_space, observation_space, split_info
from uavsim.sim.simulator import Simulator, make_streams


class UAVNetworkEnv(gym.Env):
    """N UAVs serving K UDs among obstacles for T/δt slots (docs/model.md §8.1–8.7).

    ``reset(seed=s)`` draws the episode from stream ``stream`` of seed ``s``; scenario i of
    :class:`~uavsim.envs.vec_env.UAVNetworkVecEnv` with the same seed is this env with
    ``stream=i``. Episodes always last ``config.scene.n_slots`` slots and end with
    ``terminated=True`` (the time t/T is part of the observation).
    """

    metadata: ClassVar[dict] = {"render_modes": []}

    def __init__(self, config: Config | None = None, stream: int = 0):
        self.config = config or Config()
        self.stream = stream
        self.sim = Simulator(self.config, make_streams(self.config.seed, 1, stream))
        self.observation_space = observation_space(self.sim)
        self.action_space = action_space(self.sim)
        self._episode_sat = 0.0

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict]:
        super().reset(seed=seed)
        if seed is not None:
            self.sim.rngs = make_streams(seed, 1, self.stream)
        self._episode_sat = 0.0
        return self.sim.reset()[0], {}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict]:
        obs, reward, done, info = self.sim.step(np.asarray(action)[None])
        out = split_info(info, 0)
        self._episode_sat += float(np.mean(info["satisfaction"][0]))
        if done:
            out["episode_satisfaction"] = self._episode_sat / self.sim.n_slots
        return obs[0], float(reward[0]), bool(done), False, out
