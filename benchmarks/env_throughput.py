"""Env throughput: scenario-slots per second of the single env and the batched VecEnv.

Measures, in one run and with the default configuration ``uavsim.config.Config()``:

(a) one :class:`~uavsim.envs.UAVNetworkEnv` stepped in a Python loop, and
(b) :class:`~uavsim.envs.UAVNetworkVecEnv` at B = 1, 8, 64 (``--batch-sizes``; one call
    steps B scenarios),

with random actions generated before timing, a warm-up, and episode resets included
(the VecEnv auto-resets; the single env is reset when its episode ends). Each case is
timed ``--repeats`` times, interleaved so that a concurrent load hits every case alike,
and the best repeat is kept. "× single" is a case's steps/s over the single env's, by
wall-clock time and by process CPU time (the CPU ratio is steadier on a busy machine).

    python benchmarks/env_throughput.py [--steps N] [--repeats R] [--batch-sizes B…] [--json PATH]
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
from uavsim.result_files import atomic_write_text

BATCH_SIZES = (1, 8, 64)

Timer = Callable[[], tuple[float, float]]  # runs one timing: (wall s, CPU s)


def _timed(body: Callable[[], None]) -> tuple[float, float]:
    """Wall-clock and process CPU seconds of one call of ``body``."""
    wall, cpu = time.perf_counter(), time.process_time()
    body()
    return time.perf_counter() - wall, time.process_time() - cpu


def single_env_timer(cfg: Config, n_steps: int, warmup: int, seed: int) -> Timer:
    """Build one gymnasium env, step it ``warmup`` times, and return a timer that steps it
    ``n_steps`` more times (resetting when an episode ends)."""
    env = UAVNetworkEnv(cfg)
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    actions = rng.uniform(-1.0, 1.0, size=(n_steps, *env.action_space.shape)).astype(np.float32)

    def run(batch: np.ndarray) -> None:
        for action in batch:
            _, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                env.reset()

    run(actions[:warmup])
    return lambda: _timed(lambda: run(actions))


def vec_env_timer(cfg: Config, n_envs: int, n_calls: int, warmup: int, seed: int) -> Timer:
    """Build a VecEnv of ``n_envs`` scenarios, step it ``warmup`` times, and return a timer
    that steps it ``n_calls`` more times (auto-resetting)."""
    venv = UAVNetworkVecEnv(cfg, n_envs=n_envs, seed=seed)
    venv.reset()
    rng = np.random.default_rng(seed)
    shape = (n_calls, n_envs, *venv.action_space.shape)
    actions = rng.uniform(-1.0, 1.0, size=shape).astype(np.float32)

    def run(batch: np.ndarray) -> None:
        for action in batch:
            venv.step_async(action)
            venv.step_wait()

    run(actions[:warmup])
    return lambda: _timed(lambda: run(actions))


def measure(
    n_steps: int,
    repeats: int,
    warmup: int,
    seed: int = 0,
    batch_sizes: tuple[int, ...] = BATCH_SIZES,
) -> list[dict]:
    """Best-of-``repeats`` throughput of every case; one row per case.

    The single env takes ``n_steps`` steps per timing; a VecEnv of B scenarios takes
    ⌈n_steps / B⌉ calls, i.e. about the same number of scenario-slots.
    """
    cfg = Config()
    cases: list[tuple[str, int, int, Timer]] = [
        ("UAVNetworkEnv loop", 1, n_steps, single_env_timer(cfg, n_steps, warmup, seed))
    ]
    for B in batch_sizes:
        n_calls = max(1, -(-n_steps // B))
        timer = vec_env_timer(cfg, B, n_calls, max(1, warmup // B), seed)
        cases.append((f"UAVNetworkVecEnv B={B}", B, n_calls, timer))
    wall = [np.inf] * len(cases)
    cpu = [np.inf] * len(cases)
    for _ in range(repeats):  # interleaved, so a concurrent load hits every case alike
        for i, case in enumerate(cases):
            w, c = case[3]()
            wall[i], cpu[i] = min(wall[i], w), min(cpu[i], c)
    base_wall, base_cpu = n_steps / wall[0], n_steps / cpu[0]
    rows = []
    for (name, B, calls, _), w, c in zip(cases, wall, cpu, strict=True):
        slots = calls * B
        rows.append(
            {
                "case": name,
                "B": B,
                "calls": calls,
                "slots": slots,
                "seconds": w,
                "cpu_seconds": c,
                "ms_per_call": 1e3 * w / calls,
                "steps_per_s": slots / w,
                "ratio_vs_single": slots / w / base_wall,
                "cpu_ratio_vs_single": slots / c / base_cpu,
            }
        )
    return rows


def print_table(rows: list[dict]) -> None:
    print(f"{'case':<24}{'B':>4}{'ms/call':>10}{'steps/s':>10}{'× single':>10}{'× (CPU)':>9}")
    for r in rows:
        print(
            f"{r['case']:<24}{r['B']:>4}{r['ms_per_call']:>10.3f}{r['steps_per_s']:>10.0f}"
            f"{r['ratio_vs_single']:>10.2f}{r['cpu_ratio_vs_single']:>9.2f}"
        )


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=2000, help="scenario-slots per timing")
    parser.add_argument("--repeats", type=int, default=3, help="timings per case (best kept)")
    parser.add_argument("--warmup", type=int, default=64, help="warm-up scenario-slots per case")
    parser.add_argument("--json", type=Path, default=None, help="also write the rows as JSON")
    parser.add_argument(
        "--batch-sizes", type=int, nargs="+", default=list(BATCH_SIZES), help="B of each case"
    )
    args = parser.parse_args(argv)
    rows = measure(args.steps, args.repeats, args.warmup, batch_sizes=tuple(args.batch_sizes))
    print_table(rows)
    if args.json is not None:
        meta = {
            "python": platform.python_version(),
            "numpy": np.__version__,
            "steps": args.steps,
            "repeats": args.repeats,
        }
        atomic_write_text(args.json, json.dumps({"meta": meta, "rows": rows}, indent=2) + "\n")


if __name__ == "__main__":
    main()
