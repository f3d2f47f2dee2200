"""Ctrl-C or SIGTERM during ``uavsim train`` saves a checkpoint and names the command that
continues the run; the resume says where it starts."""

from __future__ import annotations

import json
import shlex
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
from _helpers import TINY_TRAINING, set_args
from typer.testing import CliRunner

from uavsim.cli.main import app
from uavsim.runner.training import saved_checkpoints

runner = CliRunner()
# no periodic checkpoint: whatever checkpoint exists after the signal, the signal saved
ARGS = [
    "train", "--scheme", "proposed", "--preset", "smoke",
    *set_args({**TINY_TRAINING, "training.checkpoint_every": 10**6}), "--no-evaluate",
]  # fmt: skip
STEPS = 1500


def _interrupted_training(run: Path, sig: int) -> tuple[int, str]:
    proc = subprocess.Popen(
        [sys.executable, "-m", "uavsim.cli.main", *ARGS, "--steps", str(STEPS), "--out", str(run)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.time() + 120
    while not (run / "curve.csv").is_file():  # the first episode ended: inside learn()
        assert proc.poll() is None and time.time() < deadline, proc.stderr.read()
        time.sleep(0.05)
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=120)
    return proc.returncode, err


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_signal_saves_a_checkpoint_and_the_printed_command_resumes(
    tmp_path: Path, sig: int
) -> None:
    run = tmp_path / "run"
    code, err = _interrupted_training(run, sig)
    assert code == 128 + sig, err
    (_, steps), *older = saved_checkpoints(run)
    assert not older and 0 < steps < STEPS
    assert not (run / "model.zip").exists()  # not mistaken for a finished run
    assert f"interrupted at step {steps}" in err
    cmd = shlex.split(err.split("continue with: ")[1].strip())
    assert cmd[:2] == ["uavsim", "train"] and cmd[-1] == "--resume"
    assert cmd[cmd.index("--out") + 1] == str(run) and cmd[cmd.index("--steps") + 1] == str(STEPS)
    if sig == signal.SIGTERM:
        return  # one resume is enough
    again = runner.invoke(app, cmd[1:-1])  # the same command without --resume is refused
    assert again.exit_code == 2 and f"checkpoint at step {steps}); add --resume" in again.output
    before = pd.read_csv(run / "curve.csv")
    res = runner.invoke(app, cmd[1:])
    assert res.exit_code == 0, res.output
    assert f"resuming {run} from step {steps}" in res.output
    assert json.loads((run / "model.json").read_text())["steps"] >= STEPS
    after = pd.read_csv(run / "curve.csv")
    kept = before[before["env_steps"] <= steps]
    pd.testing.assert_frame_equal(after.iloc[: len(kept)], kept, check_dtype=False)  # kept
    assert after["episode"].tolist() == list(range(1, len(after) + 1))
    assert after["env_steps"].iloc[len(kept)] > steps


def test_resume_without_a_checkpoint_says_so(tmp_path: Path) -> None:
    fresh = tmp_path / "fresh"
    res = runner.invoke(app, [*ARGS, "--steps", "40", "--out", str(fresh), "--resume"])
    assert res.exit_code == 0, res.output
    assert f"nothing to resume in {fresh} (no checkpoint); training from step 0" in res.output
    stray = tmp_path / "stray"
    stray.mkdir()
    (stray / "notes.txt").write_text("not a run")
    res = runner.invoke(app, [*ARGS, "--steps", "40", "--out", str(stray), "--resume"])
    assert res.exit_code == 0, res.output
    assert f"no checkpoint in {stray / 'checkpoints'} to resume from; training from step 0" in (
        res.output
    )
