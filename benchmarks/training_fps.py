"""Training throughput of `proposed` against the same SB3 PPO on a zero-cost env.

Both runs use identical observation/action spaces, batch layout and PPO settings, in one
process, one after the other; the ratio is the share of training time the simulator
leaves to learning (goal ≥ 0.75).
Usage: python benchmarks/training_fps.py [--steps N] [--preset P] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np
import torch
from stable_baselines3.common.vec_env import VecEnv

from uavsim.config import load_config
from uavsim.envs.vec_env import UAVNetworkVecEnv
from uavsim.runner.training import build_model, reward_normalizer
from uavsim.schemes import get_scheme


class ZeroCostVecEnv(VecEnv):
    """Same spaces and episode length as the real env; every step costs nothing."""

    def __init__(self, like: UAVNetworkVecEnv):
        self.render_mode = None
        super().__init__(like.num_envs, like.observation_space, like.action_space)
        self.sim = like.sim  # build_model reads the action and observation layouts from it
        self.T = like.sim.n_slots
        self.t = 0
        self.obs = np.zeros((self.num_envs, *self.observation_space.shape), np.float32)

    def reset(self):
        self.t = 0
        return self.obs

    def step_async(self, actions):
        pass

    def step_wait(self):
        self.t += 1
        done = self.t >= self.T
        infos = [{"reward": 0.0, "violating_uavs": 0} for _ in range(self.num_envs)]
        if done:
            for i in infos:
                i["terminal_observation"] = self.obs[0]
            self.t = 0
        return self.obs, np.zeros(self.num_envs, np.float32), np.full(self.num_envs, done), infos

    def close(self):
        pass

    def get_attr(self, name, indices=None):
        return [getattr(self, name)] * self.num_envs

    def set_attr(self, name, value, indices=None):
        setattr(self, name, value)

    def env_method(self, name, *args, indices=None, **kwargs):
        return [getattr(self, name)(*args, **kwargs)] * self.num_envs

    def env_is_wrapped(self, wrapper_class, indices=None):
        return [False] * self.num_envs


def fps(venv, cfg, steps: int) -> float:
    model = build_model("ppo", cfg, reward_normalizer(venv, cfg), None)
    model.learn(cfg.training.ppo.n_steps * venv.num_envs)  # warm-up: one rollout + update
    t0 = time.perf_counter()
    model.learn(steps, reset_num_timesteps=False)
    return steps / (time.perf_counter() - t0)


def main(argv: list[str] | None = None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--steps", type=int, default=20_480)
    ap.add_argument("--preset", default=None, help="config preset (default: default.yaml)")
    ap.add_argument("--json", default=None)
    args = ap.parse_args(argv)
    torch.set_num_threads(1)
    cfg = get_scheme("proposed").configure(load_config(preset=args.preset))
    real = UAVNetworkVecEnv(cfg, n_envs=cfg.training.n_envs, seed=0)
    real_fps = fps(real, cfg, args.steps)
    zero_fps = fps(ZeroCostVecEnv(real), cfg, args.steps)
    out = {
        "proposed_fps": real_fps,
        "zero_cost_fps": zero_fps,
        "ratio": real_fps / zero_fps,
        "n_envs": cfg.training.n_envs,
        "steps": args.steps,
    }
    print(f"PPO training, n_envs={cfg.training.n_envs}, {args.steps} steps each, one run:")
    print(f"  proposed (real env) : {real_fps:8.0f} env steps/s")
    print(f"  zero-cost env       : {zero_fps:8.0f} env steps/s")
    print(f"  ratio               : {out['ratio']:.2f}  (goal >= 0.75)")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(out, fh, indent=2)
    return out


if __name__ == "__main__":
    main()
