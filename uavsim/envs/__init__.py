"""Gymnasium and SB3 adapters over :mod:`uavsim.sim`."""

from uavsim import ENV_ID, register_envs  # registered by `import uavsim`
from uavsim.envs.gym_env import UAVNetworkEnv
from uavsim.envs.vec_env import UAVNetworkVecEnv

__all__ = ["ENV_ID", "UAVNetworkEnv", "UAVNetworkVecEnv", "register_envs"]
