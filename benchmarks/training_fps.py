"""Training throughput: the old and the new PPO rollout shape, each against its floor.

Measures, in one run and one process (one torch thread, as every training run, unless
``--torch-threads``), env steps per second of SB3 PPO training `proposed`:

- **old**: the previous default rollout shape (``--old``, n_envs × n_steps × epochs);
- **new**: the current defaults (``experiments/default.yaml``);
- the **floor** of each: the same PPO, spaces and rollout shape on a zero-cost env, so
  ``fps / floor_fps`` is the share of training time the simulator leaves to learning;
- **DDPG** at ``utd_ratio`` 1 (the paper preset) and its zero-cost floor;
- optionally (``--scan-n-envs``) PPO at several n_envs with the rollout size of the new
  setting kept (n_steps = rollout / n_envs), for the scaling figure;
- optionally (``--scan-epochs``) the new rollout shape at other epoch counts, each with
  its floor and its speedup over old: what fewer epochs would buy (docs/model.md §8.7 leaves the
  epochs open; whether they learn as well is the study ``experiments/studies/ppo-epochs.yaml``).

    python benchmarks/training_fps.py --json results/benchmarks/training_fps.json \\
        [--steps N] [--scan-n-envs 8 16 32 64 128] [--scan-epochs 5 3]

The JSON holds {"old": {n_envs, n_steps, n_epochs, fps, floor_fps}, "new": {…},
"speedup": new.fps / old.fps, "ddpg": {…}, "scan": [...], "epochs": [...], "meta": {…}}.
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import numpy as np
import torch
from stable_baselines3.common.vec_env import VecEnv

from uavsim.config import Config, load_config
from uavsim.envs.vec_env import UAVNetworkVecEnv
from uavsim.result_files import atomic_write_text
from uavsim.runner.learners import build_model, reward_normalizer
from uavsim.schemes import get_scheme

OLD_SHAPE = (8, 256, 10)  # n_envs, n_steps, n_epochs: the reference shape ``old`` (``--old``)


class ZeroCostVecEnv(VecEnv):
    """Same spaces and episode length as the real env; every step costs nothing.

    Observations and rewards cycle through a small table drawn once (standard normal), so
    the learner sees data of the real env's kind: with all-zero data every gradient and
    Adam moment is exactly 0, and torch's CPU sqrt of zeros runs ~14× slower than of
    ordinary values (0.62 against 0.044 ms over the policy's 215 K Adam moments), which
    put the floor ~12 % too low (results/benchmarks/training_fps.json: 4,100 steps/s at the
    new default before, 4,624 after)."""

    TABLE = 16  # rows of the table the steps cycle through

    def __init__(self, like: UAVNetworkVecEnv, seed: int = 0):
        self.render_mode = None
        super().__init__(like.num_envs, like.observation_space, like.action_space)
        self.layouts = like.layouts  # build_model builds the networks from them
        self.T = like.sim.n_slots
        self.t = 0
        rng = np.random.default_rng(seed)
        shape = (self.TABLE, self.num_envs)
        self.obs = rng.standard_normal((*shape, *self.observation_space.shape), np.float32)
        self.rewards = rng.standard_normal(shape, np.float32)

    def reset(self):
        self.t = 0
        return self.obs[0]

    def step_async(self, actions):
        pass

    def step_wait(self):
        self.t += 1
        row = self.t % self.TABLE
        done = self.t >= self.T
        infos = [{"reward": 0.0, "violating_uavs": 0} for _ in range(self.num_envs)]
        if done:
            for i in infos:
                i["terminal_observation"] = self.obs[row, 0]
            self.t = 0
        return self.obs[row], self.rewards[row], np.full(self.num_envs, done), infos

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


def epochs(n: int) -> str:
    return f"{n} epoch" if n == 1 else f"{n} epochs"


def shaped(cfg: Config, n_envs: int, n_steps: int, n_epochs: int) -> Config:
    """cfg with another PPO rollout shape."""
    t = cfg.training
    ppo = t.ppo.model_copy(update={"n_steps": n_steps, "n_epochs": n_epochs})
    return cfg.model_copy(update={"training": t.model_copy(update={"n_envs": n_envs, "ppo": ppo})})


def fps(algo: str, cfg: Config, steps: int, zero_cost: bool) -> float:
    """Env steps per second of ``steps`` training steps after a warm-up update."""
    real = UAVNetworkVecEnv(cfg, n_envs=cfg.training.n_envs, seed=0)
    venv = ZeroCostVecEnv(real) if zero_cost else real
    model = build_model(algo, cfg, reward_normalizer(venv, cfg, algo), None)
    t = cfg.training
    warm = t.ppo.n_steps * t.n_envs if algo == "ppo" else t.ddpg.learning_starts + 4 * t.n_envs
    model.learn(warm)
    t0 = time.perf_counter()
    model.learn(steps, reset_num_timesteps=False)
    return steps / (time.perf_counter() - t0)


def describe(algo: str, cfg: Config) -> dict:
    t = cfg.training
    row: dict = {"n_envs": t.n_envs}
    if algo == "ppo":
        return row | {"n_steps": t.ppo.n_steps, "n_epochs": t.ppo.n_epochs}
    return row | {"utd_ratio": t.ddpg.utd_ratio}


def measure_all(cases: dict[str, tuple[str, Config, int, bool]], repeats: int) -> dict[str, dict]:
    """fps (and, where asked, floor fps) of every case (algo, config, steps, with_floor):
    the best of ``repeats`` rounds in which the cases take turns, so a slow spell of the
    machine hits every case alike (the n_envs scan included)."""
    best = {name: {"fps": 0.0} | ({"floor_fps": 0.0} if c[3] else {}) for name, c in cases.items()}
    for i in range(repeats):
        for name, (algo, cfg, steps, _) in cases.items():
            print(f"  round {i + 1}/{repeats}: {name}", flush=True)
            for key in best[name]:
                zero = key == "floor_fps"
                best[name][key] = max(best[name][key], fps(algo, cfg, steps, zero_cost=zero))
    out = {}
    for name, (algo, cfg, _, with_floor) in cases.items():
        row = describe(algo, cfg) | best[name]
        if with_floor:
            row["fps_over_floor"] = row["fps"] / row["floor_fps"]
        out[name] = row
    return out


def main(argv: list[str] | None = None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=40_960, help="timed env steps per case")
    ap.add_argument("--preset", default=None, help="config preset (default: default.yaml)")
    ap.add_argument(
        "--old",
        default=",".join(map(str, OLD_SHAPE)),
        help="old rollout shape n_envs,n_steps,n_epochs",
    )
    ap.add_argument("--ddpg-steps", type=int, default=None, help="timed steps of DDPG")
    ap.add_argument("--scan-n-envs", type=int, nargs="*", default=[])
    ap.add_argument(
        "--scan-epochs", type=int, nargs="*", default=[], help="epoch counts at the new shape"
    )
    ap.add_argument(
        "--repeats", type=int, default=1, help="rounds of every case (scans included), best kept"
    )
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument(
        "--torch-threads",
        type=int,
        default=1,
        help="torch threads (1: as every training run; 2 shows what the idle core would buy)",
    )
    args = ap.parse_args(argv)
    if args.torch_threads < 1:
        ap.error(f"--torch-threads must be at least 1 (got {args.torch_threads})")
    if any(e < 1 for e in args.scan_epochs):
        ap.error(f"--scan-epochs must be at least 1 (got {args.scan_epochs})")
    torch.set_num_threads(args.torch_threads)
    base = load_config(preset=args.preset)
    cfg = get_scheme("proposed").configure(base)
    old_cfg = shaped(cfg, *(int(x) for x in args.old.split(",")))
    ddpg_cfg = get_scheme("ddpg").configure(base)
    d = ddpg_cfg.training.ddpg.model_copy(update={"utd_ratio": 1.0})
    ddpg_cfg = ddpg_cfg.model_copy(
        update={"training": ddpg_cfg.training.model_copy(update={"ddpg": d})}
    )
    cases = {
        "old": ("ppo", old_cfg, args.steps, True),
        "new": ("ppo", cfg, args.steps, True),
        "ddpg": ("ddpg", ddpg_cfg, args.ddpg_steps or max(args.steps // 8, 64), True),
    }
    t = cfg.training
    for e in args.scan_epochs:
        cases[f"epochs {e}"] = ("ppo", shaped(cfg, t.n_envs, t.ppo.n_steps, e), args.steps, True)
    rollout = t.n_envs * t.ppo.n_steps  # the scan keeps the new rollout size
    for n in args.scan_n_envs:
        scan_cfg = shaped(cfg, n, max(rollout // n, 8), t.ppo.n_epochs)
        cases[f"n_envs {n}"] = ("ppo", scan_cfg, args.steps, False)
    out: dict = measure_all(cases, args.repeats)
    out["speedup"] = out["new"]["fps"] / out["old"]["fps"]
    out["epochs"] = [out.pop(f"epochs {e}") for e in args.scan_epochs]
    for r in out["epochs"]:
        r["speedup"] = r["fps"] / out["old"]["fps"]
    out["scan"] = [{"n_envs": n, "fps": out.pop(f"n_envs {n}")["fps"]} for n in args.scan_n_envs]
    out["meta"] = {
        "steps": args.steps,
        "repeats": args.repeats,
        "machine": f"{platform.machine()}, {torch.get_num_threads()} torch thread, "
        f"Python {platform.python_version()}, torch {torch.__version__}",
    }
    for name in ("old", "new"):
        r = out[name]
        print(
            f"PPO {name}: {r['n_envs']} envs × {r['n_steps']} steps × {epochs(r['n_epochs'])}: "
            f"{r['fps']:7.0f} env steps/s, floor {r['floor_fps']:7.0f} "
            f"(ratio {r['fps_over_floor']:.2f}, goal ≥ 0.75)"
        )
    print(f"speedup new/old: {out['speedup']:.2f} (goal ≥ 3)")
    r = out["ddpg"]
    print(
        f"DDPG utd 1, {r['n_envs']} envs: {r['fps']:7.0f} env steps/s, floor "
        f"{r['floor_fps']:7.0f} (ratio {r['fps_over_floor']:.2f})"
    )
    for r in out["epochs"]:
        print(
            f"PPO new shape × {epochs(r['n_epochs'])}: {r['fps']:7.0f} env steps/s, floor "
            f"{r['floor_fps']:7.0f} (ratio {r['fps_over_floor']:.2f}), speedup {r['speedup']:.2f}"
        )
    for r in out["scan"]:
        print(f"  n_envs {r['n_envs']:>4}: {r['fps']:7.0f} env steps/s")
    if args.json is not None:
        atomic_write_text(args.json, json.dumps(out, indent=2) + "\n")
    return out


if __name__ == "__main__":
    main()
