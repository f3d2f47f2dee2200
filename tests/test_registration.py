"""``import uavsim`` alone registers the gymnasium id, and stays light."""

from __future__ import annotations

import subprocess
import sys

SCRIPT = """
import sys
import gymnasium as gym
import uavsim
heavy = sorted(m for m in ("uavsim.envs", "torch", "stable_baselines3") if m in sys.modules)
env = gym.make("uavsim/UAVNetwork-v0")
obs, _ = env.reset(seed=0)
assert env.observation_space.contains(obs)
print("heavy:", ",".join(heavy))
"""


def test_import_uavsim_registers_the_env_without_loading_it() -> None:
    res = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    assert res.stdout.strip() == "heavy:"  # the env module (and torch) load at make only
