"""Env throughput: scenario-slots per second of the single env and the batched VecEnv.

Measures, in one run and with the default configuration ``uavsim.config.Config()``:

(a) one :class:`~uavsim.envs.UAVNetworkEnv` stepped in a Python loop, and
(b) :class:`~uavsim.envs.UAVNetworkVecEnv` at B = 1, 8, 64 (one call steps B scenarios),

with random actions generated before timing, a warm-up, and episode resets included
(the VecEnv auto-resets; the single env is reset when its episode ends). Each case is
timed ``--repeats`` times, interleaved so a concurrent load hits all cases alike, and the
best repeat is reported. The ratio column is each case's steps/s over the single env's.

    python benchmarks/env_throughput.py [--steps N] [--repeats R] [--json PATH]
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from uavsim.config import Config
from uavsim.envs import UAVNetworkEnv, UAVNetworkVecEnv

BATCH_SIZES = (1, 8, 64)


def single_env_runner(cfg: Config, n_steps: int, warmup: int, seed: int) -> Callable[[], float]:
    """Build one gymnasium env, step it ``warmup`` times, and return a function that steps
    it ``n_steps`` more times (reset when an episode ends) and returns the seconds."""
    env = UAVNetworkEnv(cfg)
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    actions = rng.uniform(-1.0, 1.0, size=(n_steps, *env.action_space.shape)).astype(np.float32)

    def run(batch: np.ndarray = actions) -> float:
        start = time.perf_counter()
        for action in batch:
            _, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                env.reset()
        return time.perf_counter() - start

    run(actions[:warmup])
    return run


def vec_env_runner(
    cfg: Config, n_envs: int, n_calls: int, warmup: int, seed: int
) -> Callable[[], float]:
    """Build a VecEnv of ``n_envs`` scenarios, step it ``warmup`` times, and return a
    function that steps it ``n_calls`` more times (auto-resetting) and returns the seconds."""
    venv = UAVNetworkVecEnv(cfg, n_envs=n_envs, seed=seed)
    venv.reset()
    rng = np.random.default_rng(seed)
    shape = (n_calls, n_envs, *venv.action_space.shape)
    actions = rng.uniform(-1.0, 1.0, size=shape).astype(np.float32)

    def run(batch: np.ndarray = actions) -> float:
        start = time.perf_counter()
        for action in batch:
            venv.step_async(action)
            venv.step_wait()
        return time.perf_counter() - start

    run(actions[:warmup])
    return run


def measure(n_steps: int, repeats: int, warmup: int, seed: int = 0) -> list[dict]:
    """Best-of-``repeats`` steps/s of every case; one row per case.

    The single env takes ``n_steps`` steps per timing; a VecEnv of B scenarios takes
    ⌈n_steps / B⌉ calls, i.e. about the same number of scenario-slots.
    """
    cfg = Config()
    cases: list[tuple[str, int, int, Callable[[], float]]] = [
        ("UAVNetworkEnv loop", 1, n_steps, single_env_runner(cfg, n_steps, warmup, seed))
    ]
    for B in BATCH_SIZES:
        n_calls = max(1, -(-n_steps // B))
        runner = vec_env_runner(cfg, B, n_calls, max(1, warmup // B), seed)
        cases.append((f"UAVNetworkVecEnv B={B}", B, n_calls, runner))
    best = [np.inf] * len(cases)
    for _ in range(repeats):  # interleaved, so a concurrent load hits every case alike
        for i, case in enumerate(cases):
            best[i] = min(best[i], case[3]())
    base_rate = n_steps / best[0]
    rows = []
    for (name, B, calls, _), seconds in zip(cases, best, strict=True):
        rate = calls * B / seconds
        rows.append(
            {
                "case": name,
                "B": B,
                "calls": calls,
                "slots": calls * B,
                "seconds": seconds,
                "ms_per_call": 1e3 * seconds / calls,
                "steps_per_s": rate,
                "ratio_vs_single": rate / base_rate,
            }
        )
    return rows


def print_table(rows: list[dict]) -> None:
    print(f"{'case':<24}{'B':>4}{'ms/call':>10}{'steps/s':>11}{'× single':>10}")
    for r in rows:
        print(
            f"{r['case']:<24}{r['B']:>4}{r['ms_per_call']:>10.3f}"
            f"{r['steps_per_s']:>11.0f}{r['ratio_vs_single']:>10.2f}"
        )


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=2000, help="scenario-slots per timing")
    parser.add_argument("--repeats", type=int, default=3, help="timings per case (best kept)")
    parser.add_argument("--warmup", type=int, default=64, help="warm-up scenario-slots per case")
    parser.add_argument("--json", type=Path, default=None, help="also write the rows as JSON")
    args = parser.parse_args(argv)
    rows = measure(args.steps, args.repeats, args.warmup)
    print_table(rows)
    if args.json is not None:
        meta = {"python": platform.python_version(), "numpy": np.__version__, "steps": args.steps}
        args.json.write_text(json.dumps({"meta": meta, "rows": rows}, indent=2) + "\n")


if __name__ == "__main__":
    main()
