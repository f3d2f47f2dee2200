"""Peak resident memory of one `uavsim train` run (it must stay under 1 GB).

Runs the CLI in a child process (training on the defaults, 64 envs, then the evaluation
that `train` does) in a temporary folder and reads the child's peak RSS from
``getrusage(RUSAGE_CHILDREN)`` of a fresh wrapper process:

    python benchmarks/peak_rss.py [--steps 40960] [--preset NAME] \\
        [--json results/benchmarks/peak_rss.json]
"""

from __future__ import annotations

import argparse
import json
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from uavsim.result_files import atomic_write_text

BUDGET_MB = 1024.0


# A fresh intermediate process runs the CLI and reports the peak RSS of its children (the
# CLI and anything it waits for), so no earlier child of the caller can mask the number.
_WRAPPER = (
    "import resource, subprocess, sys; r = subprocess.run(sys.argv[1:]).returncode; "
    "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss); sys.exit(r)"
)


def measure(steps: int, preset: str | None) -> dict:
    """Train `proposed` for `steps` env steps in a child process; its peak RSS and wall time."""
    with tempfile.TemporaryDirectory() as tmp:
        args = ["train", "--scheme", "proposed", "--steps", str(steps), "--out", f"{tmp}/run"]
        args += ["--preset", preset] if preset else []
        cli = [sys.executable, "-m", "uavsim.cli.main", *args]
        start = time.perf_counter()
        res = subprocess.run([sys.executable, "-c", _WRAPPER, *cli], capture_output=True, text=True)
        wall = time.perf_counter() - start
    shown = [a if not a.endswith("/run") else "TMP/run" for a in args]
    if res.returncode != 0:  # the CLI's own one-line error, e.g. an unknown preset
        reason = (res.stderr.strip().splitlines() or ["no message"])[-1]
        raise ValueError(f"uavsim {' '.join(shown)} failed: {reason}")
    peak_kb = int(res.stdout.strip().splitlines()[-1])  # kB on Linux
    return {
        "command": "uavsim " + " ".join(shown),
        "steps": steps,
        "peak_rss_mb": peak_kb / 1024,
        "wall_s": wall,
        "budget_mb": BUDGET_MB,
        "machine": f"{platform.machine()}, Python {platform.python_version()}",
    }


def main(argv: list[str] | None = None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=40960, help="training env steps")
    ap.add_argument("--preset", default=None, help="config preset (default: the defaults)")
    ap.add_argument("--json", type=Path, default=None, help="write the result here")
    args = ap.parse_args(argv)
    if args.steps < 1:
        ap.error(f"--steps must be at least 1 (got {args.steps})")
    try:
        out = measure(args.steps, args.preset)
    except ValueError as exc:
        ap.error(str(exc))
    verdict = "under" if out["peak_rss_mb"] < BUDGET_MB else "OVER"
    print(
        f"{out['command']}: peak RSS {out['peak_rss_mb']:.0f} MB ({verdict} the "
        f"{BUDGET_MB:.0f} MB budget), {out['wall_s']:.0f} s"
    )
    if args.json:
        atomic_write_text(args.json, json.dumps(out, indent=2) + "\n")
    return out


if __name__ == "__main__":
    main()
