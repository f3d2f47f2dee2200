"""uavsim: a simulator for UAV-assisted wireless networks with obstacles.

Layers, imports pointing one way: physics → sim → envs → schemes → runner → cli;
plotting reads result files only. ``import uavsim`` registers ``uavsim/UAVNetwork-v0``
with gymnasium (as ``import highway_env`` does); the env module itself, and torch with
it, loads only at ``gymnasium.make``.
"""

__version__ = "0.1.0"

ENV_ID = "uavsim/UAVNetwork-v0"


def register_envs() -> None:
    """Register :data:`ENV_ID` once, by entry-point string (nothing heavy is imported)."""
    import gymnasium as gym

    if ENV_ID not in gym.registry:
        gym.register(id=ENV_ID, entry_point="uavsim.envs.gym_env:UAVNetworkEnv")


register_envs()
