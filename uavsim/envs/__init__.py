"""Gymnasium and SB3 adapters over :mod:`uavsim.sim`."""

import gymnasium as gym

from uavsim.envs.gym_env import UAVNetworkEnv
from uavsim.envs.vec_env import UAVNetworkVecEnv

ENV_ID = "uavsim/UAVNetwork-v0"


def register_envs() -> None:
    if ENV_ID not in gym.registry:
        gym.register(id=ENV_ID, entry_point="uavsim.envs.gym_env:UAVNetworkEnv")


register_envs()

__all__ = ["ENV_ID", "UAVNetworkEnv", "UAVNetworkVecEnv", "register_envs"]
