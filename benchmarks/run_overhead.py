"""How long real uavsim commands take, against what the cost model (`--dry-run`) says.

Each case runs one CLI command in a child process, in a temporary folder, and measures
its wall time and the CPU time of it and of every process it waits for (the pool's
workers): ``getrusage(RUSAGE_CHILDREN)`` of a fresh wrapper process, as peak_rss.py does.
The estimate is :mod:`uavsim.runner.cost`'s for the same runs (what ``--dry-run`` prints
for a sweep or a reproduction, what ``uavsim evaluate SCHEME`` quotes for a training):

    python benchmarks/run_overhead.py [--case NAME ...] \\
        [--json results/benchmarks/run_overhead.json]

The cost model's fixed costs (process start, imports, per run, per training, per
evaluation slot and episode, the reproduction's figures) are fitted to these cases; the
test suite keeps every committed estimate within 2× of its measured CPU time, and runs
the ``tiny`` case for real (tests/test_benchmarks.py). The machine's load and a fixed
pure-Python loop's CPU time are recorded with the numbers: the same commands take longer
on a busy or slower machine.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import NamedTuple

from uavsim.result_files import atomic_write_text

# A fresh intermediate process runs the command and reports the CPU seconds of its
# children (the CLI and anything it waits for), so no earlier child of the caller counts.
_WRAPPER = (
    "import resource, subprocess, sys; r = subprocess.run(sys.argv[1:]).returncode; "
    "u = resource.getrusage(resource.RUSAGE_CHILDREN); print(u.ru_utime + u.ru_stime); "
    "sys.exit(r)"
)
# One point, a controller and a learner on a tiny budget: the test's real run.
TINY_SWEEP = """label: P
key: channel.p_max_dbm
values: [30]
schemes: [fixed, proposed]
seeds: [0]
"""
TINY_SETS = ("training.total_steps=80", "scene.duration=10")


class Case(NamedTuple):
    """A command (``{tmp}`` for the temporary folder) and its estimate there: (CPU
    seconds, wall seconds)."""

    args: tuple[str, ...]
    estimate: Callable[[Path], tuple[float, float]]


def _sets(sets: tuple[str, ...]) -> list[str]:
    return [a for s in sets for a in ("--set", s)]


def single(command: str, scheme: str, preset: str, *sets: str) -> Case:
    """``uavsim train --scheme SCHEME`` or ``uavsim evaluate SCHEME`` into {tmp}/run."""
    head = ["train", "--scheme", scheme] if command == "train" else ["evaluate", scheme]
    args = (*head, "--preset", preset, *_sets(sets), "--out", "{tmp}/run")

    def estimate(tmp: Path) -> tuple[float, float]:
        from uavsim.config.loader import config_to_dict
        from uavsim.runner.cost import command_seconds
        from uavsim.schemes import get_scheme

        cfg = get_scheme(scheme).load_config([], list(sets), preset)
        cpu = command_seconds(scheme, config_to_dict(cfg))
        return cpu, cpu  # one process

    return Case(args, estimate)


def batch(command: str, name: str, preset: str, workers: int, *sets: str) -> Case:
    """``uavsim sweep NAME`` or ``uavsim reproduce`` into {tmp}/res on ``workers``."""
    head = ["sweep", name] if command == "sweep" else ["reproduce"]
    args = (*head, "--preset", preset, "--workers", str(workers), "--results", "{tmp}/res",
            *_sets(sets))  # fmt: skip

    def estimate(tmp: Path) -> tuple[float, float]:
        from uavsim.runner.sweep_run import SweepRun

        res = tmp / "res"
        run = (
            SweepRun.of_sweep(name.format(tmp=tmp), preset, res, sets)
            if command == "sweep"
            else SweepRun.of_reproduce(preset, res, "all", sets)
        )
        cost = run.cost()
        return cost.total(workers), cost.wall(workers)

    return Case(args, estimate)


CASES = {
    "evaluate-fixed": single("evaluate", "fixed", "smoke"),
    "evaluate-heuristic": single("evaluate", "heuristic", "smoke"),
    "evaluate-heuristic-quick": single("evaluate", "heuristic", "quick"),
    "train-proposed": single("train", "proposed", "smoke"),
    "train-proposed-6400": single("train", "proposed", "smoke", "training.total_steps=6400"),
    "sweep-power": batch("sweep", "power", "smoke", 2),
    "sweep-power-serial": batch("sweep", "power", "smoke", 1),
    "reproduce": batch("reproduce", "", "smoke", 2),
    "tiny": batch("sweep", "{tmp}/tiny.yaml", "smoke", 1, *TINY_SETS),
}


def spin_seconds() -> float:
    """CPU seconds of a fixed pure-Python loop here: how fast this machine is now."""
    start = time.process_time()
    total = 0
    for i in range(2_000_000):
        total += i * i
    return time.process_time() - start


def measure(name: str) -> dict:
    """Run case ``name`` in a fresh temporary folder: its times and its estimate."""
    case = CASES[name]
    with tempfile.TemporaryDirectory() as tmp:
        (Path(tmp) / "tiny.yaml").write_text(TINY_SWEEP)
        args = [a.format(tmp=tmp) for a in case.args]
        est_cpu, est_wall = case.estimate(Path(tmp))
        load = os.getloadavg()[0]
        cli = [sys.executable, "-m", "uavsim.cli.main", *args]
        start = time.perf_counter()
        res = subprocess.run(
            [sys.executable, "-c", _WRAPPER, *cli], capture_output=True, text=True, cwd=tmp
        )
        wall = time.perf_counter() - start
    if res.returncode != 0:
        reason = (res.stderr.strip().splitlines() or ["no message"])[-1]
        raise ValueError(f"case {name} failed: {reason}")
    cpu = float(res.stdout.strip().splitlines()[-1])
    return {
        "command": "uavsim " + " ".join(case.args).replace("{tmp}", "TMP"),
        "cpu_s": cpu,
        "wall_s": wall,
        "estimate_cpu_s": est_cpu,
        "estimate_wall_s": est_wall,
        "load_1min": load,
    }


def main(argv: list[str] | None = None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", nargs="+", choices=sorted(CASES), default=sorted(CASES))
    ap.add_argument("--json", type=Path, default=None, help="write the result here")
    args = ap.parse_args(argv)
    machine = {
        "machine": f"{platform.machine()}, {os.cpu_count()} CPUs, "
        f"Python {platform.python_version()}",
        "spin_cpu_s": spin_seconds(),
    }
    cases = {}
    for name in args.case:
        try:
            cases[name] = row = measure(name)
        except ValueError as exc:
            ap.error(str(exc))
        print(
            f"{name:<26} CPU {row['cpu_s']:6.1f} s (estimate {row['estimate_cpu_s']:6.1f}), "
            f"wall {row['wall_s']:6.1f} s (estimate {row['estimate_wall_s']:6.1f}), "
            f"load {row['load_1min']:.1f}",
            flush=True,
        )
    out = {"cases": cases, **machine, "spin_cpu_s_after": spin_seconds()}
    if args.json:
        atomic_write_text(args.json, json.dumps(out, indent=2) + "\n")
    return out


if __name__ == "__main__":
    main()
