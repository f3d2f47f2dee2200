"""kill -9 in the middle of training leaves a resumable run folder."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
from _helpers import TINY_TRAINING, set_args

ARGS = [
    "train",
    "--scheme",
    "proposed",
    "--preset",
    "smoke",
    *set_args(TINY_TRAINING),
    "--no-evaluate",
]


def uavsim(*args: str) -> list[str]:
    return [sys.executable, "-m", "uavsim.cli.main", *args]


def test_kill_9_during_training_then_resume(tmp_path: Path) -> None:
    run = tmp_path / "run"
    proc = subprocess.Popen(
        uavsim(*ARGS, "--steps", "100000", "--out", str(run)),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    latest = run / "checkpoints" / "latest.json"
    deadline = time.time() + 120
    while time.time() < deadline and not (
        latest.is_file() and json.loads(latest.read_text())["steps"] >= 80
    ):
        time.sleep(0.2)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    steps = json.loads(latest.read_text())["steps"]
    assert steps >= 80
    curve = pd.read_csv(run / "curve.csv")  # readable, never half-written
    assert curve["env_steps"].is_monotonic_increasing
    res = subprocess.run(
        uavsim(*ARGS, "--steps", str(steps + 40), "--out", str(run), "--resume"),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 0, res.stderr
    curve = pd.read_csv(run / "curve.csv")
    assert curve["env_steps"].iloc[-1] == steps + 40
    assert curve["episode"].tolist() == list(range(1, len(curve) + 1))
    assert (run / "model.zip").is_file()
